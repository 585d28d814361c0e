#pragma once
// The paper's discretization of a tetrahedral mesh (sec. 3.1, "the mesh is dropped"): each tetrahedron's
// barycentre becomes a material point carrying the tet's volume; each vertex becomes a node. The boundary
// triangles give the surface nodes, each with a tributary area (a third of the adjacent boundary triangles'
// areas) and an outward unit normal (area-weighted mean of those triangles' normals). Built on rank 0, then
// distributed (parallel/Hotm_Distribution.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/Hotm_TetMesh.hpp"

namespace hotm {

struct GlobalDiscretization {
  // Nodes (global id = index).
  std::vector<double> nodeX;   // 3 per node, reference position (m)
  std::vector<int> nodeBody;   // body id of each node
  std::vector<int> nodeRegion; // region of the lowest-numbered tetrahedron touching the node
  // Material points (global id = tetrahedron index).
  std::vector<double> mpX;          // 3 per point, barycentre (m)
  std::vector<double> mpVolume;     // tet volume (m^3)
  std::vector<double> mpSpacing;    // LME nodal spacing h at the point (m), see computeLmeSpacing
  std::vector<int> mpRegion;        // index into regionNames
  std::vector<int> mpBody;          // connected body id
  std::vector<std::int64_t> mpNodes;  // 4 per point: the tet's vertices (initial connectivity)
  // Surface nodes.
  std::vector<std::int64_t> surfaceNode;  // node global id
  std::vector<double> surfaceArea;        // tributary area (m^2)
  std::vector<double> surfaceNormal;      // 3 per surface node, unit outward normal
  std::vector<double> surfaceAreaVector;  // 3 per surface node, sum of (triangle area * normal) / 3 (m^2)
  // Boundary triangles: 3 node global ids each, counterclockwise seen from outside (the moving surface's
  // geometry is recomputed from them, boundary/Hotm_SurfaceTriangles).
  std::vector<std::int64_t> surfaceTriangles;
  // Node sets (Gmsh physical surfaces): surface node s is in the sets surfaceSetIds[e] (indices into
  // nodeSetNames), e in [surfaceSetOffsets[s], surfaceSetOffsets[s+1]), with the fraction surfaceSetFractions[e]
  // of its area that lies on the set's boundary triangles. All empty when the mesh has no node sets.
  std::vector<std::string> nodeSetNames;
  std::vector<std::int64_t> surfaceSetOffsets;
  std::vector<int> surfaceSetIds;
  std::vector<double> surfaceSetFractions;
  std::vector<std::string> regionNames;
  int numBodies = 0;

  std::int64_t numNodes() const { return static_cast<std::int64_t>(nodeX.size() / 3); }
  std::int64_t numMaterialPoints() const { return static_cast<std::int64_t>(mpVolume.size()); }
};

// mesh must have passed checkTetMesh (positive volumes). Nodes and material points are renumbered along a
// Z-order curve first (global ids = the new numbering), for memory locality.
GlobalDiscretization discretize(const TetMesh& mesh);

}  // namespace hotm
