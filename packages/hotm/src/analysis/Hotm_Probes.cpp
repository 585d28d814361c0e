#include "analysis/Hotm_Probes.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "parallel/Hotm_Distribution.hpp"

namespace hotm {

ProbeValues evaluateProbes(const Teuchos::Comm<int>& comm, const LocalDiscretization& d, const LmeParameters& lme,
                           const std::vector<double>& points, const std::vector<double>& overlapX,
                           const std::vector<const double*>& fields) {
  const std::size_t np = points.size() / 3, nf = fields.size();
  const LO nPts = d.numPoints(), nNodes = d.numOverlapNodes();
  // 1. The nearest material point of each probe: squared distance, then global id, minimised over the ranks.
  std::vector<double> dist(np, std::numeric_limits<double>::infinity()), gdist(np);
  std::vector<long long> gid(np, std::numeric_limits<long long>::max()), ggid(np);
  std::vector<LO> local(np, -1);
  for (std::size_t k = 0; k < np; ++k) {
    const double* x = &points[3 * k];
    for (LO p = 0; p < nPts; ++p) {
      const double* y = &d.mpX[3 * p];
      const double r2 = (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]);
      if (r2 < dist[k] || (r2 == dist[k] && d.mpGid[p] < gid[k])) {
        dist[k] = r2;
        gid[k] = d.mpGid[p];
        local[k] = p;
      }
    }
  }
  if (np > 0) {
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, static_cast<int>(np), dist.data(), gdist.data());
    for (std::size_t k = 0; k < np; ++k)
      if (dist[k] != gdist[k]) gid[k] = std::numeric_limits<long long>::max();
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, static_cast<int>(np), gid.data(), ggid.data());
  }
  // 2. The winner evaluates: nodes within the cut-off of the probe, in global-id order.
  std::vector<double> mine(np * nf, 0.0), ok(np, 0.0);
  std::vector<LO> support;
  std::vector<double> coords, shape;
  for (std::size_t k = 0; k < np; ++k) {
    if (local[k] < 0 || gid[k] != ggid[k] || dist[k] != gdist[k]) continue;
    const double h = d.mpSpacing[local[k]], rc = cutoffRadius(h, lme);
    const double* x = &points[3 * k];
    support.clear();
    for (LO a = 0; a < nNodes; ++a) {
      const double* y = &overlapX[3 * a];
      const double r2 = (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]);
      if (r2 <= rc * rc) support.push_back(a);
    }
    std::sort(support.begin(), support.end(), [&](LO a, LO b) { return d.nodeGid[a] < d.nodeGid[b]; });
    coords.resize(3 * support.size());
    shape.resize(support.size());
    for (std::size_t j = 0; j < support.size(); ++j)
      for (int c = 0; c < 3; ++c) coords[3 * j + c] = overlapX[3 * support[j] + c];
    double lambda[3] = {0, 0, 0};
    const LmeResult r = evaluateLme(x, h, coords.data(), static_cast<int>(support.size()), lme, lambda, shape.data());
    if (r.status != LmeStatus::Converged) continue;
    ok[k] = 1.0;
    for (std::size_t f = 0; f < nf; ++f) {
      double v = 0;
      for (std::size_t j = 0; j < support.size(); ++j) v += shape[j] * fields[f][support[j]];
      mine[k * nf + f] = v;
    }
  }
  // 3. To rank 0 (exactly one rank contributes to each probe; the others add zeros).
  ProbeValues out;
  std::vector<double> all(np * nf), allOk(np);
  if (np > 0) {
    Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(np * nf), mine.data(), all.data());
    Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(np), ok.data(), allOk.data());
  }
  if (comm.getRank() == 0) {
    out.values = all;
    for (std::size_t k = 0; k < np; ++k)
      if (allOk[k] != 1.0) {
        ++out.failed;
        for (std::size_t f = 0; f < nf; ++f) out.values[k * nf + f] = std::numeric_limits<double>::quiet_NaN();
      }
  }
  return out;
}

}  // namespace hotm
