#pragma once
// Meshes shared by the unit tests.
#include <cstdint>
#include <random>
#include <utility>

#include "mesh/Hotm_TetMesh.hpp"

namespace hotm::test {

// n^3 cubes of edge h, each split into 6 positively oriented tets (Kuhn triangulation), one region "Block". With
// jitter > 0 the interior coordinates move by up to jitter h (seeded: the same mesh every run); coordinates on the
// cube's faces stay there.
inline hotm::TetMesh kuhnCube(int n, double h, double jitter = 0.0) {
  hotm::TetMesh m;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(-1, 1);
  auto id = [n](int i, int j, int k) { return static_cast<std::int64_t>((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const int c[3] = {i, j, k};
        for (int d = 0; d < 3; ++d) {  // interior coordinates jittered, boundary ones kept on the faces
          const bool face = c[d] == 0 || c[d] == n;
          m.coords.push_back(h * (c[d] + (face ? 0.0 : jitter * U(rng))));
        }
      }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          std::int64_t v[4];
          v[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            c[p[s]] += 1;
            v[s + 1] = id(c[0], c[1], c[2]);
          }
          if (hotm::signedTetVolume(&m.coords[3 * v[0]], &m.coords[3 * v[1]], &m.coords[3 * v[2]], &m.coords[3 * v[3]]) < 0)
            std::swap(v[2], v[3]);
          m.tets.insert(m.tets.end(), v, v + 4);
          m.tetRegion.push_back(0);
        }
  m.regionNames = {"Block"};
  return m;
}

}  // namespace hotm::test
