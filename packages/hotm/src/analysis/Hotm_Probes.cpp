#include "analysis/Hotm_Probes.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/Hotm_FieldSampler.hpp"
#include "parallel/Hotm_Distribution.hpp"

namespace hotm {

ProbeValues evaluateProbes(const Teuchos::Comm<int>& comm, const LocalDiscretization& d, const LmeParameters& lme,
                           const std::vector<double>& points, const std::vector<double>& overlapX,
                           const std::vector<const double*>& fields) {
  const std::size_t np = points.size() / 3, nf = fields.size();
  const LO nPts = d.numPoints();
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
  // 2. The winner evaluates, clamping the probe onto the body where it has no LME weights.
  double rcMax = 0;
  for (LO p = 0; p < nPts; ++p) rcMax = std::max(rcMax, cutoffRadius(d.mpSpacing[p], lme));
  FieldSampler sampler;
  sampler.build(overlapX.data(), d.nodeGid.data(), overlapX.size() / 3, rcMax, lme);
  std::vector<double> ones(overlapX.size() / 3, 1.0);
  // mine: per probe nf values, then ok, offset, spacing
  const std::size_t stride = nf + 3;
  std::vector<double> mine(np * stride, 0.0), all(np * stride, 0.0);
  for (std::size_t k = 0; k < np; ++k) {
    if (local[k] < 0 || gid[k] != ggid[k] || dist[k] != gdist[k]) continue;
    const LO p = local[k];
    const double h = d.mpSpacing[p];
    const double* x = &points[3 * k];
    const double* y = &d.mpX[3 * p];
    double* out = &mine[k * stride];
    out[nf + 2] = h;
    double dummy;
    double xc[3] = {x[0], x[1], x[2]};
    sampler.resetWarmStart();
    bool ok = sampler.sample(xc, h, ones.data(), &dummy);
    if (!ok) {
      // Bisection between the material point (t = 0, inside) and the probe (t = 1) on "has LME weights".
      double ta = 0, tb = 1;
      sampler.resetWarmStart();
      if (sampler.sample(y, h, ones.data(), &dummy)) {
        for (int it = 0; it < 30; ++it) {
          const double tm = 0.5 * (ta + tb);
          const double xm[3] = {y[0] + tm * (x[0] - y[0]), y[1] + tm * (x[1] - y[1]), y[2] + tm * (x[2] - y[2])};
          sampler.resetWarmStart();
          if (sampler.sample(xm, h, ones.data(), &dummy)) ta = tm;
          else tb = tm;
        }
        for (int c = 0; c < 3; ++c) xc[c] = y[c] + ta * (x[c] - y[c]);
        ok = true;
        out[nf + 1] = (1 - ta) * std::sqrt(gdist[k]);
      }
    }
    if (!ok) continue;
    out[nf] = 1.0;
    for (std::size_t f = 0; f < nf; ++f) {
      sampler.resetWarmStart();
      double v = 0;
      if (!sampler.sample(xc, h, fields[f], &v)) {
        out[nf] = 0.0;
        break;
      }
      out[f] = v;
    }
  }
  // 3. To every rank (exactly one rank contributes to each probe; the others add zeros).
  if (np > 0) Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(np * stride), mine.data(), all.data());
  ProbeValues out;
  out.offset.resize(np);
  out.spacing.resize(np);
  if (comm.getRank() == 0) out.values.assign(np * nf, 0.0);
  for (std::size_t k = 0; k < np; ++k) {
    const double* a = &all[k * stride];
    out.offset[k] = a[nf] == 1.0 ? a[nf + 1] : std::numeric_limits<double>::infinity();
    out.spacing[k] = a[nf + 2];
    if (a[nf] != 1.0) ++out.failed;
    if (comm.getRank() != 0) continue;
    for (std::size_t f = 0; f < nf; ++f)
      out.values[k * nf + f] = a[nf] == 1.0 ? a[f] : std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

}  // namespace hotm
