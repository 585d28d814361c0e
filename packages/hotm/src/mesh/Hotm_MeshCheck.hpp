#pragma once
// Validation of a tetrahedral mesh before it is used: array sizes, node indices, repeated nodes, finite
// coordinates, orientation and degeneracy. An inverted tetrahedron is an error, never silently reordered: a
// wrong node order usually means a broken exporter, and flipping it would hide that.
#include <cstdint>
#include <functional>
#include <string>

#include "core/Hotm_Error.hpp"
#include "mesh/Hotm_TetMesh.hpp"

namespace hotm {

// A tetrahedron counts as degenerate when |V| < kDegenerateVolumeRatio * L^3, L its longest edge
// (a regular tetrahedron has |V| = 0.118 L^3).
constexpr double kDegenerateVolumeRatio = 1e-10;

// Optional names of tets and nodes in the source, added to messages: e.g. "Gmsh element 17".
struct MeshEntityNames {
  std::function<std::string(std::int64_t tet)> tet;
  std::function<std::string(std::int64_t node)> node;
};

// Throws Error(ExitCode::Mesh, formatFileError("mesh", source, ...)) on the first kind of problem found; the
// message counts the tets (or nodes) with that problem and names the first. source: file path or description.
void checkTetMesh(const TetMesh& mesh, const std::string& source);
void checkTetMesh(const TetMesh& mesh, const std::string& source, const MeshEntityNames& names);

}  // namespace hotm

namespace hotm {

// Throws Error(ExitCode::Mesh) when some tet's radius ratio (mesh/Hotm_MeshQuality.hpp) is below minQuality, naming the worst one and the count.
void checkMeshQuality(const TetMesh& mesh, const std::string& source, double minQuality, const InputContext& ctx,
                      const std::string& parameter);

// Two bodies overlap when a tetrahedron centroid or a node of one lies strictly inside the other (a bounding-box
// test first, then point-in-tetrahedron for the candidates; touching bodies, sharing surface points, do not
// overlap). Returns "" or what overlaps: "N of M tetrahedra of 'B' (about V m^3) reach into 'A' (a node or the centroid inside it)".
std::string bodiesOverlap(const TetMesh& a, const std::string& nameA, const TetMesh& b, const std::string& nameB);

// The same between the bodies of one mesh (its sets of tetrahedra connected through shared nodes: a Gmsh file with
// two volumes meshed apart, a generated bed of particles). Bounding boxes are swept along x, so only pairs whose
// boxes intersect are tested. Returns "" or "its body 1 of 2 (region 'a') and body 2 of 2 (region 'b'): <as
// bodiesOverlap>": bodies numbered from 1 in order of their first tetrahedron, named with that tetrahedron's region.
std::string bodiesOverlapWithin(const TetMesh& mesh);

}  // namespace hotm
