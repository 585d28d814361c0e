#include "boundary/Hotm_SurfaceTriangles.hpp"

#include <cmath>
#include <unordered_map>

namespace hotm {

long long updateSurfaceFromTriangles(LocalDiscretization& d, const double* overlapX) {
  std::unordered_map<GO, LO> local;
  local.reserve(d.nodeGid.size());
  for (LO i = 0; i < d.numOverlapNodes(); ++i) local.emplace(d.nodeGid[i], i);
  std::vector<long long> surf(static_cast<std::size_t>(d.numOwnedNodes), -1);
  for (std::size_t k = 0; k < d.surfaceNode.size(); ++k) surf[d.surfaceNode[k]] = static_cast<long long>(k);
  const std::size_t ns = d.surfaceNode.size();
  std::vector<double> b(3 * ns, 0.0), A(ns, 0.0);
  std::vector<char> incomplete(ns, 0);
  for (std::size_t t = 0; 3 * t < d.surfaceTriangles.size(); ++t) {
    LO v[3];
    bool have = true;
    for (int k = 0; k < 3; ++k) {
      auto it = local.find(d.surfaceTriangles[3 * t + k]);
      have = have && it != local.end();
      v[k] = have ? it->second : -1;
    }
    if (!have) {
      for (int k = 0; k < 3; ++k) {
        auto it = local.find(d.surfaceTriangles[3 * t + k]);
        if (it != local.end() && it->second < d.numOwnedNodes && surf[it->second] >= 0) incomplete[surf[it->second]] = 1;
      }
      continue;
    }
    const double* a = overlapX + 3 * v[0];
    const double* p = overlapX + 3 * v[1];
    const double* c = overlapX + 3 * v[2];
    const double u[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n2[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};  // 2 A n
    const double area = 0.5 * std::sqrt(n2[0] * n2[0] + n2[1] * n2[1] + n2[2] * n2[2]);
    for (int k = 0; k < 3; ++k) {
      if (v[k] >= d.numOwnedNodes || surf[v[k]] < 0) continue;
      const std::size_t s = static_cast<std::size_t>(surf[v[k]]);
      A[s] += area / 3.0;
      for (int q = 0; q < 3; ++q) b[3 * s + q] += n2[q] / 6.0;
    }
  }
  long long left = 0;
  for (std::size_t s = 0; s < ns; ++s) {
    const double len = std::sqrt(b[3 * s] * b[3 * s] + b[3 * s + 1] * b[3 * s + 1] + b[3 * s + 2] * b[3 * s + 2]);
    if (incomplete[s] || !(A[s] > 0)) {
      ++left;
      continue;
    }
    d.surfaceArea[s] = A[s];
    for (int q = 0; q < 3; ++q) {
      d.surfaceAreaVector[3 * s + q] = b[3 * s + q];
      if (len > 0) d.surfaceNormal[3 * s + q] = b[3 * s + q] / len;
    }
  }
  return left;
}

}  // namespace hotm
