#pragma once
// Discretizations for unit tests that run serially on every rank.
#include <Teuchos_DefaultSerialComm.hpp>

#include <vector>

#include "discretization/Hotm_GlobalDiscretization.hpp"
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

}  // namespace hotm::test
