#include "mesh/Hotm_TetMesh.hpp"

#include <algorithm>

namespace hotm {

void TetMesh::append(const TetMesh& other) {
  const std::int64_t shift = numNodes();
  coords.insert(coords.end(), other.coords.begin(), other.coords.end());
  for (std::int64_t v : other.tets) tets.push_back(v + shift);
  std::vector<int> regionMap(other.regionNames.size());
  for (std::size_t r = 0; r < other.regionNames.size(); ++r) {
    auto it = std::find(regionNames.begin(), regionNames.end(), other.regionNames[r]);
    if (it == regionNames.end()) {
      regionNames.push_back(other.regionNames[r]);
      regionMap[r] = static_cast<int>(regionNames.size() - 1);
    } else {
      regionMap[r] = static_cast<int>(it - regionNames.begin());
    }
  }
  for (int r : other.tetRegion) tetRegion.push_back(regionMap[r]);
  report.insert(report.end(), other.report.begin(), other.report.end());
  for (std::size_t k = 0; k < other.nodeSetNames.size(); ++k) {
    auto it = std::find(nodeSetNames.begin(), nodeSetNames.end(), other.nodeSetNames[k]);
    if (it == nodeSetNames.end()) {
      nodeSetNames.push_back(other.nodeSetNames[k]);
      nodeSetTriangles.emplace_back();
      it = nodeSetNames.end() - 1;
    }
    auto& set = nodeSetTriangles[static_cast<std::size_t>(it - nodeSetNames.begin())];
    for (std::int64_t v : other.nodeSetTriangles[k]) set.push_back(v + shift);
  }
}

double totalVolume(const TetMesh& m) {
  double v = 0;
  const double* c = m.coords.data();
  for (std::int64_t t = 0; t < m.numTets(); ++t) {
    const std::int64_t* n = &m.tets[4 * t];
    v += signedTetVolume(c + 3 * n[0], c + 3 * n[1], c + 3 * n[2], c + 3 * n[3]);
  }
  return v;
}

double signedTetVolume(const double* a, const double* b, const double* c, const double* d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0;
}

}  // namespace hotm
