#include "boundary/Hotm_SurfaceNeighbourhood.hpp"

#include <algorithm>
#include <cmath>

#include "core/Hotm_Error.hpp"

namespace hotm {

namespace {
constexpr double kMinFacing = 1e-6;  // the smallest n_a . n_b of a neighbour (perpendicular normals: left out)
}  // namespace

SurfaceNeighbourhood findSurfaceNeighbourhood(const SurfaceState& s, double d) {
  SurfaceNeighbourhood nb;
  nb.offsets.assign(s.count + 1, 0);
  if (s.count == 0) return nb;
  if (!s.cloudPosition || !s.cloudNormal || !s.cloudBody || !s.cloudIndex)
    throw Error(ExitCode::Internal, "a surface neighbourhood was asked for without the surface cloud");
  const std::size_t nc = s.cloudCount;
  double lo[3] = {1e300, 1e300, 1e300};
  for (std::size_t j = 0; j < nc; ++j)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], s.cloudPosition[3 * j + c]);
  // Cells of size d keyed by their integer coordinates packed in 21 bits each; sorted cloud entries per key.
  auto cellOf = [&](const double* x, int c) { return static_cast<std::int64_t>(std::floor((x[c] - lo[c]) / d)); };
  auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) { return (i << 42) | (j << 21) | k; };
  std::vector<std::pair<std::int64_t, std::int64_t>> cells(nc);
  for (std::size_t j = 0; j < nc; ++j) {
    const double* x = s.cloudPosition + 3 * j;
    cells[j] = {key(cellOf(x, 0), cellOf(x, 1), cellOf(x, 2)), static_cast<std::int64_t>(j)};
  }
  std::sort(cells.begin(), cells.end());
  const double d2 = d * d;
  for (std::size_t i = 0; i < s.count; ++i) {
    const std::int64_t a = s.cloudIndex[i];
    const double* xa = s.cloudPosition + 3 * a;
    const double* na = s.cloudNormal + 3 * a;
    const std::int64_t ci = cellOf(xa, 0), cj = cellOf(xa, 1), ck = cellOf(xa, 2);
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj)
        for (std::int64_t dk = -1; dk <= 1; ++dk) {
          if (ci + di < 0 || cj + dj < 0 || ck + dk < 0) continue;
          const std::int64_t k = key(ci + di, cj + dj, ck + dk);
          auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(k, std::int64_t(-1)));
          for (; it != cells.end() && it->first == k; ++it) {
            const std::int64_t b = it->second;
            if (b == a || s.cloudBody[b] != s.cloudBody[a]) continue;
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
          }
        }
    nb.offsets[i + 1] = static_cast<std::int64_t>(nb.cloud.size());
  }
  return nb;
}

}  // namespace hotm
