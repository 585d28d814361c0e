// Distribution on the ranks of the test run (1 or 2): every node is owned by exactly one rank, the overlap map is
// owned-first, ghost import brings owners' values, the reverse export sums ghost contributions into owners, and
// the lumped mass is conserved.
#include <gtest/gtest.h>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>

#include "discretization/Hotm_GlobalDiscretization.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "parallel/Hotm_NodalFields.hpp"
#include "parallel/Hotm_Partitioner.hpp"
#include "../support/Hotm_TestMeshes.hpp"

namespace {

struct Fixture {
  Teuchos::RCP<const Teuchos::Comm<int>> comm = Tpetra::getDefaultComm();
  hotm::GlobalDiscretization global;
  hotm::LocalDiscretization local;
  explicit Fixture(int n = 6) {
    std::vector<int> part;
    if (comm->getRank() == 0) {
      global = hotm::discretize(hotm::test::kuhnCube(n, 1e-3));
      part = hotm::partitionNodes(global.numNodes(), global.mpNodes, comm->getSize());
    }
    local = hotm::distribute(comm, global, part);  // broadcasts global to every rank
  }
};

TEST(Distribution, EachNodeOwnedByExactlyOneRank) {
  Fixture f;
  const long long nn = f.global.numNodes();
  std::vector<int> count(static_cast<std::size_t>(nn), 0), total(static_cast<std::size_t>(nn), 0);
  for (hotm::LO i = 0; i < f.local.numOwnedNodes; ++i) count[f.local.nodeGid[i]] += 1;
  Teuchos::reduceAll(*f.comm, Teuchos::REDUCE_SUM, static_cast<int>(nn), count.data(), total.data());
  for (long long i = 0; i < nn; ++i) ASSERT_EQ(total[i], 1) << "node " << i;
  EXPECT_EQ(static_cast<long long>(f.local.ownedNodeMap->getGlobalNumElements()), nn);
  // Material points too.
  const long long np = f.global.numMaterialPoints();
  std::vector<int> pc(static_cast<std::size_t>(np), 0), pt(static_cast<std::size_t>(np), 0);
  for (hotm::GO g : f.local.mpGid) pc[g] += 1;
  Teuchos::reduceAll(*f.comm, Teuchos::REDUCE_SUM, static_cast<int>(np), pc.data(), pt.data());
  for (long long p = 0; p < np; ++p) ASSERT_EQ(pt[p], 1) << "point " << p;
  if (f.comm->getSize() > 1) {
    EXPECT_GT(f.local.numOwnedNodes, 0);
    EXPECT_LT(f.local.numOwnedNodes, nn);
  }
}

TEST(Distribution, OverlapMapIsOwnedFirstAndCoversPointNodes) {
  Fixture f;
  for (hotm::LO i = 0; i < f.local.numOwnedNodes; ++i)
    EXPECT_EQ(f.local.overlapNodeMap->getGlobalElement(i), f.local.ownedNodeMap->getGlobalElement(i));
  for (hotm::LO n : f.local.mpNodes) {
    ASSERT_GE(n, 0);
    ASSERT_LT(n, f.local.numOverlapNodes());
  }
  // The local copy of a point's connectivity is the global one.
  for (hotm::LO p = 0; p < f.local.numPoints(); ++p)
    for (int a = 0; a < 4; ++a)
      EXPECT_EQ(f.local.nodeGid[f.local.mpNodes[4 * p + a]], f.global.mpNodes[4 * f.local.mpGid[p] + a]);
}

TEST(Distribution, GhostImportAndReverseExport) {
  Fixture f;
  hotm::NodalFields fields(f.local);
  fields.add("gid", 1);
  fields.add("touch", 1);
  {
    auto v = fields.owned("gid").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (hotm::LO i = 0; i < f.local.numOwnedNodes; ++i) v(i, 0) = 2.0 * f.local.nodeGid[i] + 1.0;
  }
  fields.updateGhosts("gid");
  {
    auto v = fields.overlap("gid").getLocalViewHost(Tpetra::Access::ReadOnly);
    for (hotm::LO i = 0; i < f.local.numOverlapNodes(); ++i) EXPECT_EQ(v(i, 0), 2.0 * f.local.nodeGid[i] + 1.0);
  }
  // Each material point adds 1 to each of its nodes: owners end with the node's global tet count.
  {
    auto t = fields.overlap("touch").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (hotm::LO i = 0; i < f.local.numOverlapNodes(); ++i) t(i, 0) = 0;
    for (hotm::LO n : f.local.mpNodes) t(n, 0) += 1.0;
  }
  fields.sumIntoOwners("touch");
  std::vector<int> expected(static_cast<std::size_t>(f.global.numNodes()), 0);
  for (auto n : f.global.mpNodes) expected[n] += 1;
  auto t = fields.owned("touch").getLocalViewHost(Tpetra::Access::ReadOnly);
  for (hotm::LO i = 0; i < f.local.numOwnedNodes; ++i) EXPECT_EQ(t(i, 0), expected[f.local.nodeGid[i]]);
}

TEST(Distribution, VolumeSurfaceAndBodies) {
  Fixture f(4);
  double v = 0, a = 0, nx = 0;
  for (double x : f.local.mpVolume0) v += x;
  for (std::size_t k = 0; k < f.local.surfaceArea.size(); ++k) {
    a += f.local.surfaceArea[k];
    nx += f.local.surfaceArea[k] * f.local.surfaceNormal[3 * k];
  }
  double gv, ga, gnx;
  Teuchos::reduceAll(*f.comm, Teuchos::REDUCE_SUM, v, Teuchos::outArg(gv));
  Teuchos::reduceAll(*f.comm, Teuchos::REDUCE_SUM, a, Teuchos::outArg(ga));
  Teuchos::reduceAll(*f.comm, Teuchos::REDUCE_SUM, nx, Teuchos::outArg(gnx));
  const double L = 4e-3;
  EXPECT_NEAR(gv, L * L * L, 1e-12 * L * L * L);
  EXPECT_NEAR(ga, 6 * L * L, 1e-12 * L * L);
  EXPECT_NEAR(gnx, 0.0, 1e-12 * L * L);  // closed surface: normals balance
  EXPECT_EQ(f.local.numBodies, 1);
}

TEST(Partitioner, DeterministicAndBalanced) {
  const hotm::TetMesh m = hotm::test::kuhnCube(5, 1.0);
  const auto p1 = hotm::partitionNodes(m.numNodes(), m.tets, 2);
  const auto p2 = hotm::partitionNodes(m.numNodes(), m.tets, 2);
  EXPECT_EQ(p1, p2);
  const long long ones = std::count(p1.begin(), p1.end(), 1);
  EXPECT_GT(ones, m.numNodes() / 3);
  EXPECT_LT(ones, 2 * m.numNodes() / 3);
  const auto tp = hotm::assignTets(m.tets, p1);
  EXPECT_EQ(tp.size(), static_cast<std::size_t>(m.numTets()));
}

}  // namespace
