#pragma once
// Discretizations for unit tests that run serially on every rank.
#include <Teuchos_DefaultSerialComm.hpp>

#include <vector>

#include "discretization/Hotm_GlobalDiscretization.hpp"
#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "Hotm_TestMeshes.hpp"

namespace hotm::test {

// A perturbed Kuhn-triangulated cube of n^3 cells (spacing 10 um, jitter 0.2), discretized and held by this rank
// alone (a serial communicator: no ghosts).
inline hotm::LocalDiscretization kuhnCubeAlone(int n) {
  Teuchos::RCP<const Teuchos::Comm<int>> comm = Teuchos::rcp(new Teuchos::SerialComm<int>());
  hotm::GlobalDiscretization g = hotm::discretize(kuhnCube(n, 1e-5, 0.2));
  std::vector<int> part(static_cast<std::size_t>(g.numNodes()), 0);
  return hotm::distribute(comm, g, part);
}

// kuhnCubeAlone(n) with its LME connectivity on the reference positions (default meshfree parameters).
struct KuhnCubeConnectivity {
  hotm::LocalDiscretization d;
  hotm::MeshfreeParameters mp;
  hotm::MeshfreeConnectivity c;
  hotm::ConnectivityDiagnostics diag;
  explicit KuhnCubeConnectivity(int n)
      : d(kuhnCubeAlone(n)), c(mp),
        diag(c.rebuild(d.mpX.data(), d.mpSpacing.data(), d.mpGid.data(), static_cast<std::size_t>(d.numPoints()),
                       d.nodeX0.data(), d.nodeGid.data(), static_cast<std::size_t>(d.numOverlapNodes()))) {}
};

}  // namespace hotm::test
