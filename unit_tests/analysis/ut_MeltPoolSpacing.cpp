// A node's line spacing h (the reach and step of a surface node's isotherm lines) is the largest spacing of all
// its tets, whichever ranks hold them: on the ranks of the test run (1 or 2) every owned node's spacing equals the
// value of the whole mesh on one rank. On 2 ranks some nodes' tets lie on both (checked, so that the test is not
// vacuous): the owner's own tets alone gave a shorter reach there, and the per-step extents differed between rank
// counts (docs/analysis.md, Parallel).
#include <gtest/gtest.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultSerialComm.hpp>
#include <Tpetra_Core.hpp>

#include <algorithm>

#include "analysis/Hotm_MeltPool.hpp"
#include "discretization/Hotm_GlobalDiscretization.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "parallel/Hotm_Partitioner.hpp"
#include "../support/Hotm_TestMeshes.hpp"

namespace {

const hotm::InputContext kCtx{"test.xml", {"HOTM", "Melt Pool"}};

// The node spacings of a distribution, by node global id (0 where this rank does not own the node).
std::vector<double> spacingByGid(hotm::LocalDiscretization d, const Teuchos::Comm<int>& comm, long long nn) {
  d.regionNames = {"Substrate"};
  d.nodeRegion.assign(static_cast<std::size_t>(d.numOverlapNodes()), 0);
  Teuchos::ParameterList p;
  p.set("Isotherm Temperature", 1000.0);
  hotm::MeltPoolAnalysis::schema()->validate(p, kCtx);
  hotm::MeltPoolAnalysis m(p, kCtx);
  m.setup(d, d.nodeX0.data(), {}, comm);
  std::vector<double> h(static_cast<std::size_t>(nn), 0.0);
  EXPECT_EQ(m.nodeSpacing().size(), static_cast<std::size_t>(d.numOwnedNodes));
  for (hotm::LO a = 0; a < d.numOwnedNodes && static_cast<std::size_t>(a) < m.nodeSpacing().size(); ++a)
    h[static_cast<std::size_t>(d.nodeGid[a])] = m.nodeSpacing()[a];
  return h;
}

TEST(MeltPoolSpacing, SharedNodesGetTheOneRankSpacing) {
  Teuchos::RCP<const Teuchos::Comm<int>> comm = Tpetra::getDefaultComm();
  // Jittered: the tets' spacings differ, so a node's largest depends on which of its tets are counted.
  hotm::GlobalDiscretization g = hotm::discretize(hotm::test::kuhnCube(6, 1e-5, 0.2));
  const long long nn = g.numNodes();
  std::vector<int> part = hotm::partitionNodes(nn, g.mpNodes, comm->getSize());
  const hotm::LocalDiscretization d = hotm::distribute(comm, g, part);
  const Teuchos::SerialComm<int> serial;
  hotm::GlobalDiscretization g1 = hotm::discretize(hotm::test::kuhnCube(6, 1e-5, 0.2));
  std::vector<int> zeros(static_cast<std::size_t>(nn), 0);
  const hotm::LocalDiscretization alone = hotm::distribute(Teuchos::rcp(new Teuchos::SerialComm<int>()), g1, zeros);
  const std::vector<double> one = spacingByGid(alone, serial, nn);
  const std::vector<double> mine = spacingByGid(d, *comm, nn);

  int shared = 0;  // owned nodes with a tet on another rank that has the largest spacing
  std::vector<double> ownTets(static_cast<std::size_t>(d.numOverlapNodes()), 0.0);
  for (hotm::LO p = 0; p < d.numPoints(); ++p)
    for (int v = 0; v < 4; ++v) {
      double& x = ownTets[static_cast<std::size_t>(d.mpNodes[4 * p + v])];
      x = std::max(x, d.mpSpacing[p]);
    }
  for (hotm::LO a = 0; a < d.numOwnedNodes; ++a) {
    const std::size_t gid = static_cast<std::size_t>(d.nodeGid[a]);
    ASSERT_GT(one[gid], 0.0) << "node " << gid;
    EXPECT_EQ(mine[gid], one[gid]) << "node " << gid << " on rank " << comm->getRank();
    if (ownTets[a] < one[gid]) ++shared;
  }
  int sharedAll = 0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, shared, Teuchos::outArg(sharedAll));
  if (comm->getSize() > 1) EXPECT_GT(sharedAll, 0) << "no node's largest tet lies on another rank: the test is vacuous";
}

}  // namespace
