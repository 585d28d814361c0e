#pragma once
// One rank's share of the discretization, as flat arrays. Nodes are indexed in the overlap (owned-plus-ghost)
// map, owned first: local node i < numOwnedNodes is owned, the rest are ghosts (nodes of this rank's material
// points that another rank owns). Material points are all owned. One Import plan (owned -> overlap) serves
// ghost updates and, in reverse, the sum of ghost contributions into their owners.
#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>

#include <string>
#include <vector>

#include "core/Hotm_Types.hpp"
#include "discretization/Hotm_GlobalDiscretization.hpp"

namespace hotm {

struct LocalDiscretization {
  Teuchos::RCP<const Teuchos::Comm<int>> comm;
  Teuchos::RCP<const map_t> ownedNodeMap, overlapNodeMap, ownedPointMap;
  Teuchos::RCP<const import_t> nodeImporter;  // owned -> overlap

  // Nodes (overlap-local indexing, owned first).
  LO numOwnedNodes = 0;
  std::vector<GO> nodeGid;
  // Owned nodes only (ghost values travel through the nodal fields).
  std::vector<double> nodeX0;  // 3 per owned node, reference position (m)
  std::vector<int> nodeBody, nodeRegion;

  // Material points (owned).
  std::vector<GO> mpGid;
  std::vector<double> mpX;        // 3 per point, current position (m)
  std::vector<double> mpVolume0;  // reference volume (m^3)
  std::vector<double> mpVolume;   // current volume (m^3)
  std::vector<double> mpSpacing;  // nodal spacing h of the LME locality beta = gamma/h^2 (m), updated h <- J^(1/3) h
  std::vector<double> mpF;        // 9 per point, deformation gradient, row-major
  std::vector<double> mpMass;     // kg, constant
  std::vector<double> mpDensity;  // kg/m^3
  std::vector<int> mpRegion, mpBody, mpMaterial;
  std::vector<LO> mpNodes;        // 4 per point, the tet's nodes, overlap-local (valid until the first ghost rebuild)

  // Owned surface nodes.
  std::vector<LO> surfaceNode;      // local (owned) node index
  std::vector<double> surfaceArea;  // m^2
  std::vector<double> surfaceNormal;  // 3 per node
  std::vector<double> surfaceAreaVector;  // 3 per node (m^2)
  // The boundary triangles with at least one owned vertex: 3 node global ids each (outward counterclockwise).
  std::vector<GO> surfaceTriangles;
  // Node sets, as in GlobalDiscretization, over the owned surface nodes (empty: the mesh has none).
  std::vector<std::int64_t> surfaceSetOffsets;
  std::vector<int> surfaceSetIds;
  std::vector<double> surfaceSetFractions;

  std::vector<std::string> nodeSetNames;  // Gmsh physical surfaces

  std::vector<std::string> regionNames;
  int numBodies = 0;
  GO numGlobalNodes = 0, numGlobalPoints = 0;

  LO numOverlapNodes() const { return static_cast<LO>(nodeGid.size()); }
  LO numPoints() const { return static_cast<LO>(mpGid.size()); }
};

// Collective. `global` and `nodePart` are significant on rank 0 only; they are broadcast, and each rank keeps
// its share. `pointPart` is derived (majority owner of the tet's nodes).
LocalDiscretization distribute(const Teuchos::RCP<const Teuchos::Comm<int>>& comm, GlobalDiscretization& global,
                               std::vector<int>& nodePart);

// Global counts: each node owned by exactly one rank etc. (for tests and the summary).
struct DistributionStats {
  GO ownedNodesMin = 0, ownedNodesMax = 0, pointsMin = 0, pointsMax = 0, ghostNodesTotal = 0;
};
DistributionStats distributionStats(const LocalDiscretization& d);

}  // namespace hotm
