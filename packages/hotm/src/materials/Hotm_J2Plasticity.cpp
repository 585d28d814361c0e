#include "materials/Hotm_J2Plasticity.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hotm {
namespace {

std::string fmt(double v) { return numberText(v); }

// Both of a pair, or neither.
void requirePair(const Teuchos::ParameterList& p, const InputContext& ctx, const std::string& a,
                 const std::string& b, const std::string& what) {
  if (p.isParameter(a) == p.isParameter(b)) return;
  const std::string& missing = p.isParameter(a) ? b : a;
  throw InputError(ctx, missing, "missing: '" + (p.isParameter(a) ? a : b) + "' is given, and " + what +
                                     " needs both",
                   "both '" + a + "' and '" + b + "', or neither");
}

}  // namespace

void FlowStress::addSchema(ParameterSchema& s, bool softeningRequired) {
  s.addDouble("Yield Stress",
              "Initial yield stress sigma_0 of eq. 53 at T <= T_0, zero plastic strain and a vanishing plastic "
              "strain rate (Kirchhoff von Mises stress; 0 gives a material that cannot carry shear).",
              "Pa")
      .isRequired()
      .nonNegative();
  s.addDouble("Hardening Exponent",
              "Hardening exponent n of eq. 53: sigma_c grows as (1 + ep/ep_0)^(1/n) (the paper takes n > 1). "
              "Absent: no hardening (perfectly plastic). Needs 'Reference Plastic Strain'.",
              "-")
      .positive();
  s.addDouble("Reference Plastic Strain",
              "Reference effective plastic strain ep_0 of eq. 53. Needs 'Hardening Exponent'.", "-")
      .positive();
  const std::string need = softeningRequired ? " Required: the flow stress must vanish on melting." : "";
  auto& l = s.addDouble("Softening Exponent",
                        "Thermal softening exponent l of eq. 53: sigma_c scales with (1 - theta)^l, theta = (T - "
                        "T_0)/(T_m - T_0) clamped to [0, 1]. Absent: no softening. Needs 'Softening Reference "
                        "Temperature' and 'Softening Melting Temperature'." + need,
                        "-");
  l.positive();
  auto& t0 = s.addDouble("Softening Reference Temperature",
                         "T_0 of eq. 53: no softening at or below it. Must be below 'Softening Melting "
                         "Temperature'." + need,
                         "K");
  t0.nonNegative();
  auto& tm = s.addDouble("Softening Melting Temperature",
                         "T_m of eq. 53: the flow stress is 0 at and above it (normally the melting temperature, "
                         "at most the liquidus)." + need,
                         "K");
  tm.positive();
  if (softeningRequired) {
    l.isRequired();
    t0.isRequired();
    tm.isRequired();
  }
  s.addDouble("Reference Strain Rate",
              "Reference plastic strain rate edot_0 of the rate factor (1 + dep/dt / edot_0)^(1/m) on sigma_c. "
              "Absent: rate independent. Needs 'Rate Sensitivity Exponent'.",
              "1/s")
      .positive();
  s.addDouble("Rate Sensitivity Exponent",
              "Exponent m of the rate factor (1 + dep/dt / edot_0)^(1/m) (large m: weak rate sensitivity). Needs "
              "'Reference Strain Rate'.",
              "-")
      .positive();
}

FlowStress::FlowStress(const Teuchos::ParameterList& p, const InputContext& ctx, bool softeningRequired)
    : sigma0_(p.get<double>("Yield Stress")) {
  requirePair(p, ctx, "Hardening Exponent", "Reference Plastic Strain", "the hardening law");
  requirePair(p, ctx, "Reference Strain Rate", "Rate Sensitivity Exponent", "the rate factor");
  requirePair(p, ctx, "Softening Exponent", "Softening Melting Temperature", "the softening law");
  requirePair(p, ctx, "Softening Exponent", "Softening Reference Temperature", "the softening law");
  if (p.isParameter("Hardening Exponent")) {
    invN_ = 1.0 / p.get<double>("Hardening Exponent");
    ep0_ = p.get<double>("Reference Plastic Strain");
  }
  if (p.isParameter("Reference Strain Rate")) {
    rate0_ = p.get<double>("Reference Strain Rate");
    invM_ = 1.0 / p.get<double>("Rate Sensitivity Exponent");
  }
  softens_ = p.isParameter("Softening Exponent");
  if (softens_) {
    l_ = p.get<double>("Softening Exponent");
    T0_ = p.get<double>("Softening Reference Temperature");
    Tm_ = p.get<double>("Softening Melting Temperature");
    if (!(Tm_ > T0_))
      throw InputError(ctx, "Softening Melting Temperature",
                       "is " + fmt(Tm_) + " K, not above 'Softening Reference Temperature' (" + fmt(T0_) + " K)",
                       "a temperature above 'Softening Reference Temperature'");
  }
  (void)softeningRequired;  // the schema makes the three softening parameters required
}

double FlowStress::softening(double T) const {
  if (!softens_) return 1.0;
  const double theta = std::clamp((T - T0_) / (Tm_ - T0_), 0.0, 1.0);
  return std::pow(1.0 - theta, l_);
}

double FlowStress::slope(double ep, double T, double rate, double dt) const {
  const double h = hardening(ep), r = rateFactor(rate);
  const double dh = invN_ > 0 ? invN_ * h / (1.0 + ep / ep0_) / ep0_ : 0.0;
  const double dr = invM_ > 0 ? invM_ * r / (1.0 + rate / rate0_) / (rate0_ * dt) : 0.0;
  return sigma0_ * softening(T) * (dh * r + h * dr);
}

J2Result j2ReturnMapping(const FlowStress& law, const strain::Mat3& F, const strain::Mat3& FpOld, double epOld,
                         double T, double dt, double mu) {
  using strain::Mat3;
  using strain::Vec3;
  J2Result r;
  const Mat3 Fe = F * FpOld.inverse();
  const strain::Spectral s = strain::spectral(Fe * Fe.transpose());
  const Vec3 e = 0.5 * s.values.array().log().matrix();
  const Vec3 dev = e - Vec3::Constant(e.sum() / 3.0);
  const double norm = dev.norm();
  const double q = std::sqrt(1.5) * 2.0 * mu * norm;  // trial von Mises Kirchhoff stress
  double dep = 0;
  if (norm > 0 && q > law.value(epOld, T, 0.0)) {
    // g(dep) = q - 3 mu dep - sigma_c(ep_n + dep, dep/dt) decreases from g(0) > 0 to g(q/(3 mu)) <= 0.
    double lo = 0, hi = q / (3.0 * mu);
    dep = 0.5 * hi;
    for (int it = 0; it < 100; ++it) {
      const double g = q - 3.0 * mu * dep - law.value(epOld + dep, T, dep / dt);
      if (std::abs(g) <= 1e-13 * q) break;
      (g > 0 ? lo : hi) = dep;
      const double dg = -3.0 * mu - law.slope(epOld + dep, T, dep / dt, dt);
      double next = dep - g / dg;
      if (!(next >= lo && next <= hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
      if (hi - lo <= 1e-16 * hi) break;
      dep = next;
    }
    r.flowStress = law.value(epOld + dep, T, dep / dt);
  }
  const double factor = norm > 0 ? 1.0 - 3.0 * mu * dep / q : 1.0;  // radial return of dev e
  const Vec3 devE = factor * dev;
  r.devE = strain::compose(s, devE);
  r.tauDev = 2.0 * mu * r.devE;
  r.dep = dep;
  r.ep = epOld + dep;
  if (dep > 0) {
    const Vec3 expN = (dep * std::sqrt(1.5) / norm * dev).array().exp().matrix();
    Mat3 Fp = FpOld * F.inverse() * strain::compose(s, expN) * F;
    Fp /= std::cbrt(Fp.determinant());  // isochoric to round-off
    r.Fp = Fp;
  } else {
    r.Fp = FpOld;
  }
  return r;
}

}  // namespace hotm
