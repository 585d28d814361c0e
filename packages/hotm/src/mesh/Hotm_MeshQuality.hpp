#pragma once
// Element quality of a tetrahedral mesh: the radius ratio q = 3 r_in / R_circ (1 for the regular tetrahedron,
// 0 for a flat one), independent of Gmsh's own measures so that any mesh source can be reported the same way.
#include <cstdint>
#include <string>

#include "mesh/Hotm_TetMesh.hpp"

namespace hotm {

// Radius ratio of the tetrahedron (a, b, c, d).
double tetRadiusRatio(const double* a, const double* b, const double* c, const double* d);

struct MeshQualityStats {
  double worst = 1.0, mean = 0.0;  // radius ratio
  std::int64_t worstTet = -1;
  std::int64_t below01 = 0;        // tets with q < 0.1
};

MeshQualityStats meshQuality(const TetMesh& mesh);

// "N tets, M nodes (= material points, nodes), worst radius ratio q (tet t), mean q, n below 0.1": one log line.
std::string meshSummary(const TetMesh& mesh, const MeshQualityStats& q);

}  // namespace hotm
