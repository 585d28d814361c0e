#include "powder/Hotm_DemSystem.hpp"

#include <algorithm>
#include <cmath>

namespace hotm::powder {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLinTableStep = 1.0 / 128;  // omega0 dt between the entries of the damping-ratio table

inline void cross(const double* a, const double* b, double* c) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

// Body-frame vector b rotated by q into the world frame (q unit, w first).
inline void rotateInto(const double* q, const double* b, double* out) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double tx = 2 * (y * b[2] - z * b[1]), ty = 2 * (z * b[0] - x * b[2]), tz = 2 * (x * b[1] - y * b[0]);
  out[0] = b[0] + w * tx + (y * tz - z * ty);
  out[1] = b[1] + w * ty + (z * tx - x * tz);
  out[2] = b[2] + w * tz + (x * ty - y * tx);
}
// World vector into the body frame: rotation by the conjugate.
inline void rotateBack(const double* q, const double* v, double* out) {
  const double qc[4] = {q[0], -q[1], -q[2], -q[3]};
  rotateInto(qc, v, out);
}

}  // namespace

double hertzDampingCoefficient(double restitution) {
  if (restitution >= 1.0) return 0.0;
  // In units m* = 1, (4/3) E* sqrt(R*) = 1, v0 = 1 the contact is delta'' = -delta^1.5 - c sqrt(1.5 delta^0.5) delta'
  // (force clipped at 0), whose restitution depends on c only. RK4 through one contact, bisection on c.
  auto restitutionOf = [](double c) {
    double x = 0, v = 1;  // overlap and its rate
    const double h = 2e-3;
    auto acc = [c](double d, double dv) {
      if (d <= 0) return 0.0;
      return -std::max(std::pow(d, 1.5) + c * std::sqrt(1.5 * std::sqrt(d)) * dv, 0.0);
    };
    for (int i = 0; i < 1000000; ++i) {
      const double k1x = v, k1v = acc(x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
      const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
      const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
      x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      if (x <= 0 && v < 0) return -v;
      if (v >= 0 && x <= 1e-12 && i > 10) return 0.0;  // stuck (cannot happen with clipping, kept as a guard)
    }
    return 0.0;
  };
  double lo = 0, hi = 10;
  for (int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitutionOf(mid) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double effectiveModulus(const DemParameters& p) {
  return p.youngsModulus / (2.0 * (1.0 - p.poissonRatio * p.poissonRatio));
}

double hertzContactTime(double mStar, double rStar, double eStar, double v) {
  return 2.868 * std::pow(mStar * mStar / (rStar * eStar * eStar * v), 0.2);
}

double dampingRatio(double restitution) {
  const double l = std::log(restitution);
  return -l / std::sqrt(kPi * kPi + l * l);
}

double verletLinearRestitution(double zeta, double omegaDt) {
  // The head-on contact as DemSystem::step integrates it (the force averaged over the step's cell, the velocity
  // predicted to the full step), in units omega0 = m* = k = 1: delta'' = -F. The mean over four places of the
  // contact's start within a step (the rest of the dependence on it is below 1e-4, docs/powder_bed.md).
  const double dt = omegaDt, h = 0.5 * dt, c = 2 * zeta;
  auto force = [&](double x, double v) {  // v = d delta/dt = -v_n
    double lo = -h, hi = h;
    if (v > 0) lo = std::max(lo, -x / v);
    else if (v < 0) hi = std::min(hi, -x / v);
    else if (x <= 0) return 0.0;
    if (!(hi > lo)) return 0.0;
    return (hi - lo) / dt * (x + v * 0.5 * (lo + hi) + c * v);
  };
  double sum = 0;
  for (int k = 0; k < 4; ++k) {
    double x = -(0.5 + 0.25 * k + 0.125) * dt, v = 1, a = -force(x, v);
    for (int i = 0; i < 100000; ++i) {
      const double vh = v + h * a;
      x += dt * vh;
      a = -force(x, vh + h * a);
      v = vh + h * a;
      if (x < -dt && v < 0) break;  // apart, beyond the look-ahead: free flight
    }
    sum += -v;
  }
  return 0.25 * sum;
}

double verletDampingRatio(double restitution, double omegaDt) {
  if (restitution >= 1) return 0.0;
  const double z0 = dampingRatio(restitution);
  double lo = 0, hi = std::min(0.99, 4 * z0 + 0.1);  // below critical damping: the contact ends
  if (verletLinearRestitution(hi, omegaDt) > restitution) return -1.0;  // (cannot reach e below the limit)
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (verletLinearRestitution(mid, omegaDt) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double linearContactTime(double mStar, double k, double restitution) {
  const double z = dampingRatio(restitution);
  return kPi / (std::sqrt(k / mStar) * std::sqrt(1 - z * z));
}

DemSystem::DemSystem(const std::vector<ParticleShape>& shapes, const std::vector<Pose>& poses, const DemParameters& p)
    : p_(p) {
  const std::size_t nb = shapes.size();
  x_.resize(3 * nb), v_.assign(3 * nb, 0.0), f_.assign(3 * nb, 0.0), t_.assign(3 * nb, 0.0);
  L_.assign(3 * nb, 0.0), w_.assign(3 * nb, 0.0), q_.resize(4 * nb), mass_.resize(nb), invI_.resize(3 * nb);
  clump_.resize(nb), contacts_.assign(nb, 0), bodyReach_.resize(nb);
  rMin_ = 1e300;
  for (std::size_t b = 0; b < nb; ++b) {
    for (int k = 0; k < 3; ++k) x_[3 * b + k] = poses[b].position[k];
    for (int k = 0; k < 4; ++k) q_[4 * b + k] = poses[b].orientation[k];
    mass_[b] = p.density * shapes[b].solidVolume;
    for (int k = 0; k < 3; ++k) invI_[3 * b + k] = 1.0 / (p.density * shapes[b].inertia[k]);
    clump_[b] = shapes[b].isClump();
    bodyReach_[b] = shapes[b].boundingRadius;
    for (const Sphere& s : shapes[b].spheres) {
      sBody_.push_back(b);
      sOff_.insert(sOff_.end(), s.center.begin(), s.center.end());
      sRad_.push_back(s.radius);
      rMax_ = std::max(rMax_, s.radius);
      rMin_ = std::min(rMin_, s.radius);
    }
  }
  sx_.resize(sOff_.size());
  eStar_ = effectiveModulus(p);
  // Tsuji's form with its coefficient calibrated: 2 sqrt(5/6) |beta| restitutes ~0.55 for e = 0.5.
  if (p.model == ContactModel::Hertz) hertzDamp_ = hertzDampingCoefficient(p.restitution);
  // Velocity Verlet's own damping error (O(dt^2), nearly the same wherever a contact starts: -4.6e-3 for e = 0.5
  // at dt = 0.05 t_c) is removed by the damping ratio of the discrete contact, tabulated over omega0 dt up to 2
  // (the undamped scheme's stability limit) and filled when first needed.
  if (p.model == ContactModel::LinearSpringDashpot) linZeta_.assign(std::size_t(2.0 / kLinTableStep) + 1, -1.0);
  skin_ = 0.5 * rMin_;
  updateSpheres();
  buildList();
  computeForces();
}

void DemSystem::setVelocity(std::size_t b, const std::array<double, 3>& v) {
  for (int k = 0; k < 3; ++k) v_[3 * b + k] = v[k];
  computeForces();  // the damping depends on the velocities
}

void DemSystem::setAllVelocities(const std::array<double, 3>& v) {
  for (std::size_t b = 0; b < mass_.size(); ++b)
    for (int k = 0; k < 3; ++k) v_[3 * b + k] = v[k];
  computeForces();
}

inline void DemSystem::updateSpheres() {
  const std::size_t ns = sRad_.size();
  for (std::size_t s = 0; s < ns; ++s) {
    const std::size_t b = sBody_[s];
    if (!clump_[b]) {
      sx_[3 * s] = x_[3 * b], sx_[3 * s + 1] = x_[3 * b + 1], sx_[3 * s + 2] = x_[3 * b + 2];
      continue;
    }
    double r[3];
    rotateInto(&q_[4 * b], &sOff_[3 * s], r);
    for (int k = 0; k < 3; ++k) sx_[3 * s + k] = x_[3 * b + k] + r[k];
  }
}

void DemSystem::buildList() {
  ++builds_;
  const std::size_t ns = sRad_.size();
  const double L[2] = {p_.upper[0] - p_.lower[0], p_.upper[1] - p_.lower[1]};
  if (p_.periodic) {  // wrap the bodies into the box; the pairs' shifts are the minimum images from here on
    for (std::size_t b = 0; b < mass_.size(); ++b)
      for (int k = 0; k < 2; ++k) x_[3 * b + k] -= L[k] * std::floor((x_[3 * b + k] - p_.lower[k]) / L[k]);
    updateSpheres();
  }
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = 1e300, hi[k] = -1e300;
  for (std::size_t s = 0; s < ns; ++s)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], sx_[3 * s + k]), hi[k] = std::max(hi[k], sx_[3 * s + k]);
  if (p_.periodic)
    for (int k = 0; k < 2; ++k) lo[k] = p_.lower[k], hi[k] = p_.upper[k];
  const double cell = 2 * rMax_ + skin_;
  int nc[3];
  double cs[3];
  for (int k = 0; k < 3; ++k) {
    const double ext = std::max(hi[k] - lo[k], 0.0);
    nc[k] = std::max(1, int(std::floor(ext / cell)));
    if (!(p_.periodic && k < 2)) nc[k] = std::max(1, int(std::floor(ext / cell)) + 1);
    cs[k] = (p_.periodic && k < 2) ? ext / nc[k] : cell;
  }
  const std::size_t ncell = std::size_t(nc[0]) * nc[1] * nc[2];
  std::vector<int> head(ncell, -1), next(ns, -1), cellOf(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = std::min(nc[k] - 1, std::max(0, int((sx_[3 * s + k] - lo[k]) / cs[k])));
    const int id = (c[2] * nc[1] + c[1]) * nc[0] + c[0];
    cellOf[s] = id;
    next[s] = head[id];
    head[id] = int(s);
  }
  pairI_.clear(), pairJ_.clear(), pairShift_.clear(), pairMStar_.clear(), pairRStar_.clear();
  for (std::size_t s = 0; s < ns; ++s) {
    const int id = cellOf[s];
    const int c[3] = {id % nc[0], (id / nc[0]) % nc[1], id / (nc[0] * nc[1])};
    int visit[3][3], nv[3];
    for (int k = 0; k < 3; ++k) {
      const bool per = p_.periodic && k < 2;
      nv[k] = 0;
      if (per && nc[k] < 3) {
        for (int m = 0; m < nc[k]; ++m) visit[k][nv[k]++] = m;
        continue;
      }
      for (int d = -1; d <= 1; ++d) {
        int m = c[k] + d;
        if (m < 0 || m >= nc[k]) {
          if (!per) continue;
          m = (m + nc[k]) % nc[k];
        }
        visit[k][nv[k]++] = m;
      }
    }
    for (int iz = 0; iz < nv[2]; ++iz)
      for (int iy = 0; iy < nv[1]; ++iy)
        for (int ix = 0; ix < nv[0]; ++ix) {
          for (int o = head[(visit[2][iz] * nc[1] + visit[1][iy]) * nc[0] + visit[0][ix]]; o >= 0; o = next[o]) {
            if (std::size_t(o) <= s || sBody_[o] == sBody_[s]) continue;
            double d[3], sh[3] = {0, 0, 0};
            for (int k = 0; k < 3; ++k) d[k] = sx_[3 * o + k] - sx_[3 * s + k];
            if (p_.periodic)
              for (int k = 0; k < 2; ++k) sh[k] = -L[k] * std::round(d[k] / L[k]), d[k] += sh[k];
            const double reach = sRad_[s] + sRad_[o] + skin_;
            if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] >= reach * reach) continue;
            pairI_.push_back(std::uint32_t(s));
            pairJ_.push_back(std::uint32_t(o));
            const double mi = mass_[sBody_[s]], mj = mass_[sBody_[o]];
            pairMStar_.push_back(mi * mj / (mi + mj));
            pairRStar_.push_back(sRad_[s] * sRad_[o] / (sRad_[s] + sRad_[o]));
            pairShift_.push_back(sh[0]);
            pairShift_.push_back(sh[1]);
          }
        }
  }
  sRef_ = sx_;
}

inline double DemSystem::normalForce(double mStar, double rStar, double delta, double vn) const {
  if (p_.model == ContactModel::Hertz) {
    const double sq = std::sqrt(rStar * delta);
    const double f = (4.0 / 3.0) * eStar_ * sq * delta - hertzDamp_ * std::sqrt(2 * eStar_ * sq * mStar) * vn;
    return std::max(f, 0.0);  // no attraction
  }
  return linearForce(mStar, delta, vn);
}

inline double DemSystem::linearDampingRatio(double mStar) const {
  const double u = std::sqrt(p_.normalStiffness / mStar) * p_.timeStep / kLinTableStep;
  const std::size_t i = std::min(std::size_t(u), linZeta_.size() - 2);  // beyond the table: unstable anyway
  for (std::size_t j = i; j <= i + 1; ++j)
    if (linZeta_[j] < 0) {
      const double z = j == 0 ? -1.0 : verletDampingRatio(p_.restitution, double(j) * kLinTableStep);
      linZeta_[j] = z >= 0 ? z : dampingRatio(p_.restitution);  // none: the continuous one
    }
  const double f = std::min(u - double(i), 1.0);
  return (1 - f) * linZeta_[i] + f * linZeta_[i + 1];
}

inline double DemSystem::linearForce(double mStar, double delta, double vn) const {
  // Velocity Verlet applies the force sampled at t_n over the cell [t_n - dt/2, t_n + dt/2]. The dashpot force
  // jumps by c |v_n| when a contact starts and ends: sampled once, that jump lands up to dt/2 early or late (an
  // impulse error of order zeta omega0 dt). Instead the force is averaged over the part of the cell in contact,
  // with the overlap linear in time, delta(tau) = delta - v_n tau (so delta may be negative here): exact for the
  // linear law, and the same as sampling wherever the whole cell is in contact.
  const double h = 0.5 * p_.timeStep;
  double lo = -h, hi = h;
  if (vn < 0) lo = std::max(lo, delta / vn);       // approaching: in contact after tau = delta / v_n
  else if (vn > 0) hi = std::min(hi, delta / vn);  // separating: in contact before it
  else if (delta <= 0) return 0.0;
  if (!(hi > lo)) return 0.0;
  const double k = p_.normalStiffness;
  return (hi - lo) / p_.timeStep * (k * (delta - vn * 0.5 * (lo + hi)) - 2 * linearDampingRatio(mStar) * std::sqrt(mStar * k) * vn);
}

inline void DemSystem::addContact(std::size_t pair, std::size_t i, std::size_t j, const double n[3], double delta,
                                  const double cp[3], const double shift[3]) {
  const std::size_t bi = sBody_[i], bj = sBody_[j];
  // Two single spheres without friction: the force acts through both centres, so no torque, and the spins add
  // nothing to the normal velocity (omega x a is normal to n when a is along n).
  if (p_.friction == 0 && !clump_[bi] && !clump_[bj]) {
    const double vn = (v_[3 * bi] - v_[3 * bj]) * n[0] + (v_[3 * bi + 1] - v_[3 * bj + 1]) * n[1] +
                      (v_[3 * bi + 2] - v_[3 * bj + 2]) * n[2];
    const double fn = normalForce(pairMStar_[pair], pairRStar_[pair], delta, vn);
    if (fn == 0 && delta <= 0) return;  // the linear law's look-ahead: no contact within this step
    for (int k = 0; k < 3; ++k) f_[3 * bi + k] += fn * n[k], f_[3 * bj + k] -= fn * n[k];
    ++contacts_[bi], ++contacts_[bj];
    (void)cp, (void)shift;
    return;
  }
  // Lever arms from the centres of mass to the contact point, and the contact point's velocities.
  double ai[3], aj[3], vi[3], vj[3], tmp[3];
  for (int k = 0; k < 3; ++k) ai[k] = cp[k] - x_[3 * bi + k], aj[k] = cp[k] - (x_[3 * bj + k] + shift[k]);
  cross(&w_[3 * bi], ai, tmp);
  for (int k = 0; k < 3; ++k) vi[k] = v_[3 * bi + k] + tmp[k];
  cross(&w_[3 * bj], aj, tmp);
  for (int k = 0; k < 3; ++k) vj[k] = v_[3 * bj + k] + tmp[k];
  const double vr[3] = {vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]};
  const double vn = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];  // < 0 approaching (n points from j to i)
  const double mStar = pairMStar_[pair], rStar = pairRStar_[pair];
  double fn, kEff;
  if (p_.model == ContactModel::Hertz) {
    const double sq = std::sqrt(rStar * delta);
    kEff = 2 * eStar_ * sq;  // S_n
    fn = (4.0 / 3.0) * eStar_ * sq * delta - hertzDamp_ * std::sqrt(kEff * mStar) * vn;
    fn = std::max(fn, 0.0);  // no attraction
  } else {
    kEff = p_.normalStiffness;
    fn = linearForce(mStar, delta, vn);  // not clipped: the restitution formula's convention
    if (fn == 0 && delta <= 0) return;   // the look-ahead: no contact within this step
  }
  double F[3] = {fn * n[0], fn * n[1], fn * n[2]};
  if (p_.friction > 0) {
    const double vt[3] = {vr[0] - vn * n[0], vr[1] - vn * n[1], vr[2] - vn * n[2]};
    const double vtn = std::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
    if (vtn > 0) {
      const double ft = std::min(p_.friction * std::abs(fn), 2.0 * std::sqrt(mStar * kEff) * vtn);
      for (int k = 0; k < 3; ++k) F[k] -= ft * vt[k] / vtn;
    }
  }
  for (int k = 0; k < 3; ++k) f_[3 * bi + k] += F[k], f_[3 * bj + k] -= F[k];
  cross(ai, F, tmp);
  for (int k = 0; k < 3; ++k) t_[3 * bi + k] += tmp[k];
  cross(aj, F, tmp);
  for (int k = 0; k < 3; ++k) t_[3 * bj + k] -= tmp[k];
  ++contacts_[bi], ++contacts_[bj];
}

inline void DemSystem::addWall(std::size_t s, const double n[3], double delta) {
  // A wall of the particles' own material, fixed: m* = m, R* = r.
  const std::size_t b = sBody_[s];
  const double r = sRad_[s];
  double a[3], vc[3], tmp[3];
  for (int k = 0; k < 3; ++k) a[k] = sx_[3 * s + k] - (r - delta) * n[k] - x_[3 * b + k];
  cross(&w_[3 * b], a, tmp);
  for (int k = 0; k < 3; ++k) vc[k] = v_[3 * b + k] + tmp[k];
  const double vn = vc[0] * n[0] + vc[1] * n[1] + vc[2] * n[2];
  const double m = mass_[b];
  double fn, kEff;
  if (p_.model == ContactModel::Hertz) {
    const double sq = std::sqrt(r * delta);
    kEff = 2 * eStar_ * sq;
    fn = std::max((4.0 / 3.0) * eStar_ * sq * delta - hertzDamp_ * std::sqrt(kEff * m) * vn, 0.0);
  } else {
    kEff = p_.normalStiffness;
    fn = linearForce(m, delta, vn);
    if (fn == 0 && delta <= 0) return;
  }
  double F[3] = {fn * n[0], fn * n[1], fn * n[2]};
  if (p_.friction > 0) {
    const double vt[3] = {vc[0] - vn * n[0], vc[1] - vn * n[1], vc[2] - vn * n[2]};
    const double vtn = std::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
    if (vtn > 0) {
      const double ft = std::min(p_.friction * std::abs(fn), 2.0 * std::sqrt(m * kEff) * vtn);
      for (int k = 0; k < 3; ++k) F[k] -= ft * vt[k] / vtn;
    }
  }
  for (int k = 0; k < 3; ++k) f_[3 * b + k] += F[k];
  cross(a, F, tmp);
  for (int k = 0; k < 3; ++k) t_[3 * b + k] += tmp[k];
  ++contacts_[b];
}

void DemSystem::computeForces() {
  const std::size_t nb = mass_.size(), ns = sRad_.size();
  for (std::size_t b = 0; b < nb; ++b) {
    for (int k = 0; k < 3; ++k) {
      f_[3 * b + k] = mass_[b] * (p_.gravity[k] - p_.backgroundDamping * v_[3 * b + k]);
      t_[3 * b + k] = 0;
    }
    contacts_[b] = 0;
  }
  // The linear law's force is averaged over the step's cell (linearForce), so a pair still apart by less than its
  // approach over half a step already feels it: look that far ahead (bounded by the fastest contact point).
  double reach = 0;
  if (p_.model == ContactModel::LinearSpringDashpot) {
    double vMax = 0;
    for (std::size_t b = 0; b < nb; ++b) {
      const double* v = &v_[3 * b];
      const double* w = &w_[3 * b];
      vMax = std::max(vMax, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) +
                                std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) * bodyReach_[b]);
    }
    reach = vMax * p_.timeStep;  // two bodies approaching, each at most vMax, over dt / 2
  }
  const std::size_t np = pairI_.size();
  checks_ += std::int64_t(np);
  for (std::size_t c = 0; c < np; ++c) {
    const std::size_t i = pairI_[c], j = pairJ_[c];
    const double sh[3] = {pairShift_[2 * c], pairShift_[2 * c + 1], 0.0};
    const double d[3] = {sx_[3 * i] - sx_[3 * j] - sh[0], sx_[3 * i + 1] - sx_[3 * j + 1] - sh[1],
                         sx_[3 * i + 2] - sx_[3 * j + 2]};
    const double ri = sRad_[i], rj = sRad_[j], sum = ri + rj;
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (d2 >= (sum + reach) * (sum + reach)) continue;
    const double dist = std::sqrt(d2), inv = 1.0 / dist;
    const double n[3] = {d[0] * inv, d[1] * inv, d[2] * inv};
    const double delta = sum - dist;  // < 0 only for the linear law's look-ahead
    const double cp[3] = {sx_[3 * i] - (ri - 0.5 * delta) * n[0], sx_[3 * i + 1] - (ri - 0.5 * delta) * n[1],
                          sx_[3 * i + 2] - (ri - 0.5 * delta) * n[2]};
    addContact(c, i, j, n, delta, cp, sh);
  }
  checks_ += std::int64_t(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    const double r = sRad_[s];
    const double* x = &sx_[3 * s];
    const double wr = 0.5 * reach;  // a wall does not move: half the pairs' look-ahead
    if (p_.floor && x[2] - r < p_.lower[2] + wr) {
      const double n[3] = {0, 0, 1};
      addWall(s, n, p_.lower[2] - (x[2] - r));
    }
    if (p_.periodic || !p_.sideWalls) continue;
    for (int k = 0; k < 2; ++k) {
      if (x[k] - r < p_.lower[k] + wr) {
        double n[3] = {0, 0, 0};
        n[k] = 1;
        addWall(s, n, p_.lower[k] - (x[k] - r));
      }
      if (x[k] + r > p_.upper[k] - wr) {
        double n[3] = {0, 0, 0};
        n[k] = -1;
        addWall(s, n, x[k] + r - p_.upper[k]);
      }
    }
  }
}

inline void DemSystem::angularVelocity(std::size_t b, const double* L, double* w) const {
  // w = R I^-1 R^T L with the body-frame principal inverse inertia (a sphere's inertia is isotropic).
  if (!clump_[b]) {
    for (int k = 0; k < 3; ++k) w[k] = L[k] * invI_[3 * b];
    return;
  }
  double lb[3];
  rotateBack(&q_[4 * b], L, lb);
  for (int k = 0; k < 3; ++k) lb[k] *= invI_[3 * b + k];
  rotateInto(&q_[4 * b], lb, w);
}

void DemSystem::step() {
  const double dt = p_.timeStep, h = 0.5 * dt;
  const std::size_t nb = mass_.size(), ns = sRad_.size();
  vHalf_.resize(3 * nb), lHalf_.resize(3 * nb);
  // Velocity Verlet: half kick and drift; the forces at the new positions see velocities predicted to the full
  // step (v(n+1/2) + a(n) dt/2), which the damping and friction need; the second half kick then uses a(n+1).
  for (std::size_t b = 0; b < nb; ++b) {
    const double im = 1.0 / mass_[b];
    for (int k = 0; k < 3; ++k) {
      const double a = f_[3 * b + k] * im;
      vHalf_[3 * b + k] = v_[3 * b + k] + h * a;
      x_[3 * b + k] += dt * vHalf_[3 * b + k];
      v_[3 * b + k] = vHalf_[3 * b + k] + h * a;
      lHalf_[3 * b + k] = L_[3 * b + k] + h * t_[3 * b + k];
    }
    double* w = &w_[3 * b];
    if (clump_[b]) {  // rotate q by the angle |w| dt about w(n+1/2)
      angularVelocity(b, &lHalf_[3 * b], w);
      double* q = &q_[4 * b];
      const double wn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      if (wn > 0) {
        const double half = 0.5 * wn * dt, s = std::sin(half) / wn;
        const double dq[4] = {std::cos(half), w[0] * s, w[1] * s, w[2] * s};
        const double nq[4] = {dq[0] * q[0] - dq[1] * q[1] - dq[2] * q[2] - dq[3] * q[3],
                              dq[0] * q[1] + dq[1] * q[0] + dq[2] * q[3] - dq[3] * q[2],
                              dq[0] * q[2] - dq[1] * q[3] + dq[2] * q[0] + dq[3] * q[1],
                              dq[0] * q[3] + dq[1] * q[2] - dq[2] * q[1] + dq[3] * q[0]};
        const double norm = 1.0 / std::sqrt(nq[0] * nq[0] + nq[1] * nq[1] + nq[2] * nq[2] + nq[3] * nq[3]);
        for (int k = 0; k < 4; ++k) q[k] = nq[k] * norm;
      }
    }
    double lp[3];
    for (int k = 0; k < 3; ++k) L_[3 * b + k] = lHalf_[3 * b + k] + h * t_[3 * b + k], lp[k] = L_[3 * b + k];
    angularVelocity(b, lp, w);
  }
  updateSpheres();
  double maxMove2 = 0;
  for (std::size_t s = 0; s < ns; ++s) {
    const double dx = sx_[3 * s] - sRef_[3 * s], dy = sx_[3 * s + 1] - sRef_[3 * s + 1], dz = sx_[3 * s + 2] - sRef_[3 * s + 2];
    maxMove2 = std::max(maxMove2, dx * dx + dy * dy + dz * dz);
  }
  if (4 * maxMove2 > skin_ * skin_) buildList();
  computeForces();
  for (std::size_t b = 0; b < nb; ++b) {
    const double im = 1.0 / mass_[b];
    for (int k = 0; k < 3; ++k) {
      v_[3 * b + k] = vHalf_[3 * b + k] + h * f_[3 * b + k] * im;
      L_[3 * b + k] = lHalf_[3 * b + k] + h * t_[3 * b + k];
    }
    angularVelocity(b, &L_[3 * b], &w_[3 * b]);
  }
  time_ += dt;
  ++steps_;
}

std::vector<Pose> DemSystem::poses() const {
  std::vector<Pose> out(mass_.size());
  for (std::size_t b = 0; b < mass_.size(); ++b) {
    for (int k = 0; k < 3; ++k) out[b].position[k] = x_[3 * b + k];
    if (p_.periodic)
      for (int k = 0; k < 2; ++k) {
        const double L = p_.upper[k] - p_.lower[k];
        out[b].position[k] -= L * std::floor((out[b].position[k] - p_.lower[k]) / L);
      }
    for (int k = 0; k < 4; ++k) out[b].orientation[k] = q_[4 * b + k];
  }
  return out;
}

double DemSystem::kineticEnergy() const {
  double e = 0;
  for (std::size_t b = 0; b < mass_.size(); ++b) {
    for (int k = 0; k < 3; ++k) e += 0.5 * mass_[b] * v_[3 * b + k] * v_[3 * b + k] + 0.5 * L_[3 * b + k] * w_[3 * b + k];
  }
  return e;
}

double DemSystem::rmsSpeed() const {
  double e = 0, m = 0;
  for (std::size_t b = 0; b < mass_.size(); ++b) {
    m += mass_[b];
    for (int k = 0; k < 3; ++k) e += mass_[b] * v_[3 * b + k] * v_[3 * b + k];
  }
  return m > 0 ? std::sqrt(e / m) : 0.0;
}

double DemSystem::supportedFraction(double gap) const {
  // Every pair closer than gap is in the Verlet list when gap <= skin / 2 (no sphere moved more than that since the
  // list was built).
  std::vector<char> near(mass_.size(), 0);
  for (std::size_t b = 0; b < mass_.size(); ++b) near[b] = contacts_[b] > 0;
  for (std::size_t c = 0; c < pairI_.size(); ++c) {
    const std::size_t i = pairI_[c], j = pairJ_[c];
    const double d[3] = {sx_[3 * i] - sx_[3 * j] - pairShift_[2 * c], sx_[3 * i + 1] - sx_[3 * j + 1] - pairShift_[2 * c + 1],
                         sx_[3 * i + 2] - sx_[3 * j + 2]};
    const double reach = sRad_[i] + sRad_[j] + gap;
    if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < reach * reach) near[sBody_[i]] = near[sBody_[j]] = 1;
  }
  for (std::size_t s = 0; s < sRad_.size(); ++s) {
    const double* x = &sx_[3 * s];
    const double r = sRad_[s] + gap;
    bool n = p_.floor && x[2] - r < p_.lower[2];
    if (!p_.periodic && p_.sideWalls)
      for (int k = 0; k < 2; ++k) n = n || x[k] - r < p_.lower[k] || x[k] + r > p_.upper[k];
    if (n) near[sBody_[s]] = 1;
  }
  std::size_t count = 0;
  for (const char c : near) count += c;
  return near.empty() ? 1.0 : double(count) / double(near.size());
}

double DemSystem::maxSpeed() const {
  double m = 0;
  for (std::size_t b = 0; b < mass_.size(); ++b)
    m = std::max(m, v_[3 * b] * v_[3 * b] + v_[3 * b + 1] * v_[3 * b + 1] + v_[3 * b + 2] * v_[3 * b + 2]);
  return std::sqrt(m);
}

}  // namespace hotm::powder
