// Overlap between the bodies of one mesh (mesh/Hotm_MeshCheck: bodiesOverlapWithin): bodies are its sets of
// tetrahedra connected through nodes; two of them overlapping is refused, touching ones are not.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mesh/Hotm_MeshCheck.hpp"
#include "mesh/Hotm_TetMesh.hpp"

namespace {

// Appends the corner tetrahedron (0,0,0), (s,0,0), (0,s,0), (0,0,s) shifted by o, with nodes of its own.
void addTet(hotm::TetMesh& m, double s, double ox, double oy, double oz, int region = 0) {
  const std::int64_t n = m.numNodes();
  const double x[4][3] = {{0, 0, 0}, {s, 0, 0}, {0, s, 0}, {0, 0, s}};
  for (const auto& p : x) m.coords.insert(m.coords.end(), {p[0] + ox, p[1] + oy, p[2] + oz});
  m.tets.insert(m.tets.end(), {n, n + 1, n + 2, n + 3});
  m.tetRegion.push_back(region);
}

hotm::TetMesh mesh() {
  hotm::TetMesh m;
  m.regionNames = {"a", "b"};
  return m;
}

}  // namespace

TEST(MeshOverlap, TwoBodiesOfOneMeshOverlapping) {
  hotm::TetMesh m = mesh();
  addTet(m, 1e-4, 0, 0, 0, 0);
  addTet(m, 1e-4, 5e-6, 5e-6, 5e-6, 1);  // its centroid (3e-5, 3e-5, 3e-5) is inside the first
  EXPECT_EQ(hotm::bodiesOverlapWithin(m),
            "its body 1 of 2 (region 'a') and body 2 of 2 (region 'b'): 1 of 1 tetrahedra of 'body 2' (about "
            "1.66667e-13 m^3) reach into 'body 1'");
}

TEST(MeshOverlap, TouchingOrApartBodiesDoNotOverlap) {
  hotm::TetMesh apart = mesh();
  addTet(apart, 1e-4, 0, 0, 0);
  addTet(apart, 1e-4, 2e-4, 0, 0);
  EXPECT_EQ(hotm::bodiesOverlapWithin(apart), "");
  // Mirrored through the plane x = 0: the two share the face x = 0 with nodes of their own (touching bodies).
  hotm::TetMesh touching = mesh();
  addTet(touching, 1e-4, 0, 0, 0);
  touching.coords.insert(touching.coords.end(), {0, 0, 0, -1e-4, 0, 0, 0, 0, 1e-4, 0, 1e-4, 0});
  touching.tets.insert(touching.tets.end(), {4, 5, 6, 7});
  touching.tetRegion.push_back(0);
  EXPECT_EQ(hotm::bodiesOverlapWithin(touching), "");
  // One body (the tetrahedra share nodes) is never tested against itself.
  hotm::TetMesh one = mesh();
  addTet(one, 1e-4, 0, 0, 0);
  one.coords.insert(one.coords.end(), {1e-4, 1e-4, 1e-4});
  one.tets.insert(one.tets.end(), {1, 2, 3, 4});
  one.tetRegion.push_back(0);
  EXPECT_EQ(hotm::bodiesOverlapWithin(one), "");
}

TEST(MeshOverlap, FoundBehindABodyInBetween) {
  // Three bodies sorted along x: the first and the third overlap, the second lies between them in x but apart in y.
  hotm::TetMesh m = mesh();
  addTet(m, 1e-4, 0, 0, 0);
  addTet(m, 1e-5, 2e-5, 5e-4, 0);
  addTet(m, 1e-4, 3e-5, 5e-6, 5e-6);
  const std::string o = hotm::bodiesOverlapWithin(m);
  EXPECT_NE(o.find("its body 1 of 3 (region 'a') and body 3 of 3 (region 'a')"), std::string::npos) << o;
}
