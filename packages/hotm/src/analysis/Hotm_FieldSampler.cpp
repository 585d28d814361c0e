#include "analysis/Hotm_FieldSampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hotm {

void FieldSampler::build(const double* nodeX, const GO* gid, std::size_t numNodes, double cell, const LmeParameters& lme) {
  x_ = nodeX;
  gid_ = gid;
  n_ = numNodes;
  lme_ = lme;
  if (n_ == 0) return;
  double hi[3];
  for (int c = 0; c < 3; ++c) lo_[c] = hi[c] = nodeX[c];
  for (std::size_t a = 0; a < n_; ++a)
    for (int c = 0; c < 3; ++c) {
      lo_[c] = std::min(lo_[c], nodeX[3 * a + c]);
      hi[c] = std::max(hi[c], nodeX[3 * a + c]);
    }
  // At most ~n cells: a coarse grid for a wide, sparse node set.
  cell_ = cell > 0 ? cell : 1.0;
  for (;;) {
    long long total = 1;
    for (int c = 0; c < 3; ++c) {
      dims_[c] = static_cast<long long>(std::floor((hi[c] - lo_[c]) / cell_)) + 1;
      total *= dims_[c];
    }
    if (total <= 4 * static_cast<long long>(n_) + 64) break;
    cell_ *= 1.5;
  }
  const auto cellOf = [&](std::size_t a) {
    long long k[3];
    for (int c = 0; c < 3; ++c)
      k[c] = std::clamp<long long>(static_cast<long long>(std::floor((x_[3 * a + c] - lo_[c]) / cell_)), 0, dims_[c] - 1);
    return (k[2] * dims_[1] + k[1]) * dims_[0] + k[0];
  };
  start_.assign(static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]) + 1, 0);
  for (std::size_t a = 0; a < n_; ++a) ++start_[static_cast<std::size_t>(cellOf(a)) + 1];
  for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
  order_.resize(n_);
  std::vector<std::int64_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t a = 0; a < n_; ++a) order_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cellOf(a))]++)] = static_cast<std::int32_t>(a);
}

bool FieldSampler::sample(const double* x, double h, const double* field, double* value) {
  if (n_ == 0 || !(h > 0)) return false;
  const double rc = cutoffRadius(h, lme_);
  if (!std::isfinite(rc)) return false;
  support_.clear();
  long long k0[3], k1[3];
  for (int c = 0; c < 3; ++c) {
    k0[c] = std::max<long long>(0, static_cast<long long>(std::floor((x[c] - rc - lo_[c]) / cell_)));
    k1[c] = std::min<long long>(dims_[c] - 1, static_cast<long long>(std::floor((x[c] + rc - lo_[c]) / cell_)));
    if (k0[c] > k1[c]) return false;
  }
  const double rc2 = rc * rc;
  for (long long k = k0[2]; k <= k1[2]; ++k)
    for (long long j = k0[1]; j <= k1[1]; ++j)
      for (long long i = k0[0]; i <= k1[0]; ++i) {
        const std::size_t cidx = static_cast<std::size_t>((k * dims_[1] + j) * dims_[0] + i);
        for (std::int64_t q = start_[cidx]; q < start_[cidx + 1]; ++q) {
          const std::int32_t a = order_[static_cast<std::size_t>(q)];
          const double* y = &x_[3 * static_cast<std::size_t>(a)];
          const double r2 = (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]);
          if (r2 < rc2) support_.push_back(a);
        }
      }
  if (support_.size() < 4) return false;
  std::sort(support_.begin(), support_.end(), [&](std::int32_t a, std::int32_t b) { return gid_[a] < gid_[b]; });
  coords_.resize(3 * support_.size());
  shape_.resize(support_.size());
  for (std::size_t j = 0; j < support_.size(); ++j)
    for (int c = 0; c < 3; ++c) coords_[3 * j + c] = x_[3 * static_cast<std::size_t>(support_[j]) + c];
  double lambda[3] = {lambda_[0], lambda_[1], lambda_[2]};
  const LmeResult r = evaluateLme(x, h, coords_.data(), static_cast<int>(support_.size()), lme_, lambda, shape_.data(),
                                  nullptr, ws_);
  if (r.status != LmeStatus::Converged) return false;
  for (int c = 0; c < 3; ++c) lambda_[c] = lambda[c];
  double v = 0;
  for (std::size_t j = 0; j < support_.size(); ++j) v += shape_[j] * field[support_[j]];
  *value = v;
  return true;
}

}  // namespace hotm
