#include "boundary/Hotm_SurfaceNeighbourhood.hpp"

#include <algorithm>
#include <cmath>

#include "core/Hotm_Error.hpp"

namespace hotm {

namespace {
constexpr double kMinFacing = 1e-6;  // the smallest n_a . n_b of a neighbour (perpendicular normals: left out)
}  // namespace

namespace {

// Cells of size d over the cloud, keyed by their integer coordinates packed in 21 bits each; visit(b) is called
// for every cloud entry b in the 27 cells around position x.
class CloudGrid {
 public:
  CloudGrid(const SurfaceState& s, double d) : d_(d) {
    const std::size_t nc = s.cloudCount;
    for (std::size_t j = 0; j < nc; ++j)
      for (int c = 0; c < 3; ++c) lo_[c] = std::min(lo_[c], s.cloudPosition[3 * j + c]);
    cells_.resize(nc);
    for (std::size_t j = 0; j < nc; ++j) {
      const double* x = s.cloudPosition + 3 * j;
      cells_[j] = {key(cell(x, 0), cell(x, 1), cell(x, 2)), static_cast<std::int64_t>(j)};
    }
    std::sort(cells_.begin(), cells_.end());
  }
  template <class F>
  void around(const double* x, F&& visit) const {
    const std::int64_t ci = cell(x, 0), cj = cell(x, 1), ck = cell(x, 2);
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj)
        for (std::int64_t dk = -1; dk <= 1; ++dk) {
          if (ci + di < 0 || cj + dj < 0 || ck + dk < 0) continue;
          const std::int64_t k = key(ci + di, cj + dj, ck + dk);
          auto it = std::lower_bound(cells_.begin(), cells_.end(), std::make_pair(k, std::int64_t(-1)));
          for (; it != cells_.end() && it->first == k; ++it) visit(it->second);
        }
  }

 private:
  std::int64_t cell(const double* x, int c) const { return static_cast<std::int64_t>(std::floor((x[c] - lo_[c]) / d_)); }
  static std::int64_t key(std::int64_t i, std::int64_t j, std::int64_t k) { return (i << 42) | (j << 21) | k; }
  double d_;
  double lo_[3] = {1e300, 1e300, 1e300};
  std::vector<std::pair<std::int64_t, std::int64_t>> cells_;
};

void requireCloud(const SurfaceState& s) {
  if (!s.cloudPosition || !s.cloudNormal || !s.cloudBody || !s.cloudIndex)
    throw Error(ExitCode::Internal, "a surface neighbourhood was asked for without the surface cloud");
}

}  // namespace

SurfaceNeighbourhood findSurfaceNeighbourhood(const SurfaceState& s, double d, const char* excluded) {
  SurfaceNeighbourhood nb;
  nb.offsets.assign(s.count + 1, 0);
  if (s.count == 0) return nb;
  requireCloud(s);
  const int* group = s.cloudGroup ? s.cloudGroup : s.cloudBody;
  const CloudGrid grid(s, d);
  const double d2 = d * d;
  for (std::size_t i = 0; i < s.count; ++i) {
    const std::int64_t a = s.cloudIndex[i];
    const double* xa = s.cloudPosition + 3 * a;
    const double* na = s.cloudNormal + 3 * a;
    grid.around(xa, [&](std::int64_t b) {
      if (b == a || group[b] != group[a] || (excluded && excluded[b])) return;
      const double* xb = s.cloudPosition + 3 * b;
      const double* nb2 = s.cloudNormal + 3 * b;
      double r2 = 0, dot = 0;
      for (int c = 0; c < 3; ++c) {
        r2 += (xb[c] - xa[c]) * (xb[c] - xa[c]);
        dot += na[c] * nb2[c];
      }
      // Not dot > 0: on a box the faces around a corner are exactly perpendicular (dot = +-1e-17 by
      // rounding), which made the neighbourhood depend on the rank count (droplet case e).
      if (r2 <= d2 && dot > kMinFacing) nb.cloud.push_back(b);
    });
    nb.offsets[i + 1] = static_cast<std::int64_t>(nb.cloud.size());
  }
  return nb;
}

std::vector<char> surfaceInterior(const SurfaceState& s, double d) {
  std::vector<char> inside(s.cloudCount, 0);
  if (!s.cloudGroup || s.cloudCount == 0) return inside;
  requireCloud(s);
  const CloudGrid grid(s, d);
  const double d2 = d * d;
  for (std::size_t j = 0; j < s.cloudCount; ++j) {
    const double* xj = s.cloudPosition + 3 * j;
    const double* nj = s.cloudNormal + 3 * j;
    grid.around(xj, [&](std::int64_t k) {
      if (inside[j] || s.cloudBody[k] == s.cloudBody[j] || s.cloudGroup[k] != s.cloudGroup[j]) return;
      const double* xk = s.cloudPosition + 3 * k;
      const double* nk = s.cloudNormal + 3 * k;
      double r2 = 0, dot = 0, front = 0, back = 0;
      for (int c = 0; c < 3; ++c) {
        const double dx = xk[c] - xj[c];
        r2 += dx * dx;
        dot += nj[c] * nk[c];
        front += dx * nj[c];
        back -= dx * nk[c];
      }
      if (r2 <= d2 && dot <= -kMinFacing && front > 0 && back > 0) inside[j] = 1;
    });
  }
  return inside;
}

std::vector<std::int64_t> nearestOfOtherBody(const SurfaceState& s, const std::vector<std::int64_t>& entries,
                                             double reach, const char* excluded) {
  std::vector<std::int64_t> nearest(entries.size(), -1);
  if (!s.cloudGroup || entries.empty()) return nearest;
  requireCloud(s);
  const CloudGrid grid(s, reach);
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const std::int64_t j = entries[e];
    const double* xj = s.cloudPosition + 3 * j;
    double best = reach * reach;
    grid.around(xj, [&](std::int64_t k) {
      if (s.cloudBody[k] == s.cloudBody[j] || s.cloudGroup[k] != s.cloudGroup[j] || (excluded && excluded[k])) return;
      const double* xk = s.cloudPosition + 3 * k;
      double r2 = 0;
      for (int c = 0; c < 3; ++c) r2 += (xk[c] - xj[c]) * (xk[c] - xj[c]);
      // Ties (equal distances, a symmetric mesh) go to the smaller position, whatever the rank's numbering.
      if (r2 < best || (r2 == best && nearest[e] >= 0 &&
                        std::lexicographical_compare(xk, xk + 3, s.cloudPosition + 3 * nearest[e],
                                                     s.cloudPosition + 3 * nearest[e] + 3))) {
        best = r2;
        nearest[e] = k;
      }
    });
  }
  return nearest;
}

}  // namespace hotm
