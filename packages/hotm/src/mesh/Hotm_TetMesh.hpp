#pragma once
// A tetrahedral mesh as read from a file or generated: the input to the discretization.
// Plain arrays (structure of arrays) so that it can be broadcast and partitioned cheaply.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hotm {

struct TetMesh {
  // Node coordinates, x0 y0 z0 x1 y1 z1 ... (m).
  std::vector<double> coords;
  // Tetrahedra, four 0-based node indices each, positively oriented (det > 0) after validation.
  std::vector<std::int64_t> tets;
  // Region index of each tetrahedron (index into regionNames).
  std::vector<int> tetRegion;
  // Region names: physical-group names of a Gmsh file, or the geometry sublist name of a generator.
  std::vector<std::string> regionNames;
  // Named node sets, for the surface loads' "Node Set" criterion: the triangles of each physical surface of a
  // Gmsh file, three node indices each (the discretization gives their nodes the area on these triangles).
  // Generated geometries have none.
  std::vector<std::string> nodeSetNames;
  std::vector<std::vector<std::int64_t>> nodeSetTriangles;
  // Lines for the run log from the source that made the mesh (generated meshes: counts, quality, volumes).
  std::vector<std::string> report;

  std::int64_t numNodes() const { return static_cast<std::int64_t>(coords.size() / 3); }
  std::int64_t numTets() const { return static_cast<std::int64_t>(tets.size() / 4); }

  // Appends another mesh (node indices shifted, region and node-set names merged by name).
  void append(const TetMesh& other);
};

// Sum of the tetrahedra's signed volumes (m^3).
double totalVolume(const TetMesh& mesh);

// Signed volume of the tetrahedron (a,b,c,d): det[b-a, c-a, d-a] / 6 (m^3).
double signedTetVolume(const double* a, const double* b, const double* c, const double* d);

}  // namespace hotm
