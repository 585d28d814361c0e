#include "thermal/Hotm_EnthalpyTransfer.hpp"

#include <algorithm>
#include <cmath>

#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "materials/Hotm_Material.hpp"
#include "parallel/Hotm_Distribution.hpp"

namespace hotm {

EnthalpyTransfer::EnthalpyTransfer(const std::vector<const Material*>& pointMaterial) {
  matOf_.resize(pointMaterial.size());
  for (std::size_t p = 0; p < pointMaterial.size(); ++p) {
    auto it = std::find(mats_.begin(), mats_.end(), pointMaterial[p]);
    if (it == mats_.end()) it = mats_.insert(mats_.end(), pointMaterial[p]);
    matOf_[p] = static_cast<int>(it - mats_.begin());
  }
}

std::unique_ptr<mv_t> EnthalpyTransfer::lump(const LocalDiscretization& d, const MeshfreeConnectivity& c) const {
  const std::size_t nm = mats_.size();
  mv_t overlap(d.overlapNodeMap, 1 + nm);
  {
    auto v = overlap.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < d.numOverlapNodes(); ++i)
      for (std::size_t k = 0; k <= nm; ++k) v(i, k) = 0.0;
    const auto& off = c.offsets();
    const auto& nodes = c.nodes();
    const auto& N = c.shape();
    for (LO p = 0; p < d.numPoints(); ++p) {
      const double mp = d.mpMass[p], hp = pointEnthalpy_[p];
      const int col = 1 + matOf_[p];
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
        v(nodes[e], 0) += N[e] * hp;
        v(nodes[e], col) += N[e] * mp;
      }
    }
  }
  auto owned = std::make_unique<mv_t>(d.ownedNodeMap, 1 + nm);
  owned->putScalar(0.0);
  owned->doExport(overlap, *d.nodeImporter, Tpetra::ADD);
  return owned;
}

void EnthalpyTransfer::before(const LocalDiscretization& d, const MeshfreeConnectivity& c, const double* overlapT) {
  const auto& off = c.offsets();
  const auto& nodes = c.nodes();
  const auto& N = c.shape();
  pointEnthalpy_.assign(static_cast<std::size_t>(d.numPoints()), 0.0);
  for (LO p = 0; p < d.numPoints(); ++p) {
    double Tp = 0;
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) Tp += N[e] * overlapT[nodes[e]];
    pointEnthalpy_[p] = d.mpMass[p] * mats_[matOf_[p]]->enthalpy(Tp);
  }
  old_ = lump(d, c);
}

long long EnthalpyTransfer::after(const LocalDiscretization& d, const MeshfreeConnectivity& c, mv_t& ownedT) {
  if (!old_) return 0;
  const std::unique_ptr<mv_t> now = lump(d, c);
  const std::size_t nm = mats_.size();
  auto o = old_->getLocalViewHost(Tpetra::Access::ReadOnly);
  auto n = now->getLocalViewHost(Tpetra::Access::ReadOnly);
  auto T = ownedT.getLocalViewHost(Tpetra::Access::ReadWrite);
  long long massless = 0;
  for (LO a = 0; a < d.numOwnedNodes; ++a) {
    const double Ta = T(a, 0);
    double target = n(a, 0) - o(a, 0), massNew = 0, scale = 0;
    for (std::size_t m = 0; m < nm; ++m) {
      target += o(a, 1 + m) * mats_[m]->enthalpy(Ta);
      massNew += n(a, 1 + m);
      scale += std::abs(o(a, 1 + m));
    }
    if (massNew <= 1e-12 * scale || massNew <= 0) {
      ++massless;
      continue;
    }
    auto H = [&](double t) {
      double h = 0;
      for (std::size_t m = 0; m < nm; ++m)
        if (n(a, 1 + m) != 0) h += n(a, 1 + m) * mats_[m]->enthalpy(t);
      return h;
    };
    auto C = [&](double t) {
      double h = 0;
      for (std::size_t m = 0; m < nm; ++m)
        if (n(a, 1 + m) != 0) h += n(a, 1 + m) * mats_[m]->apparentHeatCapacity(t);
      return h;
    };
    // Newton from T_a on the monotone H; a bracket keeps it safe through the latent-heat kink.
    double t = Ta, lo = -1, hi = -1;
    const double tol = 1e-13 * std::max(std::abs(target), 1e-300);
    for (int it = 0; it < 60; ++it) {
      const double r = H(t) - target;
      if (std::abs(r) <= tol) break;
      if (r < 0) lo = (lo < 0 || t > lo) ? t : lo;
      else hi = (hi < 0 || t < hi) ? t : hi;
      const double c0 = C(t);
      double next = c0 > 0 ? t - r / c0 : t;
      const bool bracketed = lo >= 0 && hi >= 0;
      if (!(next > 0) || (bracketed && (next <= lo || next >= hi))) {
        if (bracketed) next = 0.5 * (lo + hi);
        else next = r < 0 ? t * 1.1 + 1.0 : 0.9 * t;
      }
      if (next == t) break;
      t = next;
    }
    T(a, 0) = t;
  }
  old_.reset();
  return massless;
}

}  // namespace hotm
