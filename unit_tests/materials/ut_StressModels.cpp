// The stress models ("Thermo Elastic", "J2 Thermo Visco Plastic", "Newtonian Liquid", "Phase Aware") at one
// material point driven by a prescribed F(t), T(t) (support/Hotm_MaterialPointDriver.hpp), against analytic
// solutions: the stress is the stored energy's derivative, objectivity, thermal expansion (free, uniaxial-stress
// and fully constrained bars), the uniaxial J2 stress-strain curve (perfectly plastic and hardening), thermal
// softening, rate sensitivity, the Newtonian liquid in simple shear, the phase-aware model continuous through
// melting with its plastic state relaxed, the wave-speed ceiling, bad parameters, and the shipped property sets.
// Tolerances are argued beside each assertion (docs/mechanics_materials.md, "Tests"). Serial: every rank runs it.
// Set HOTM_TEST_REPORT=1 to print the measured errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Teuchos_Array.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "materials/Hotm_Material.hpp"
#include "materials/Hotm_StressModel.hpp"
#include "../support/Hotm_MaterialPointDriver.hpp"

namespace {

using hotm::StressModel;
using hotm::test::MaterialPointDriver;
using Mat3 = Eigen::Matrix3d;
using Teuchos::Array;

const hotm::InputContext kCtx{"stress.xml", {"HOTM", "Stress Models", "Ti"}};
constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 4430;

Array<double> arr(std::initializer_list<double> v) { return Array<double>(std::vector<double>(v)); }

void report(const char* what, double value) {
  if (std::getenv("HOTM_TEST_REPORT")) std::printf("[measured] %s: %.3e\n", what, value);
}

std::unique_ptr<StressModel> build(Teuchos::ParameterList p) {
  return hotm::Registry<StressModel>::instance().create(p, kCtx);
}
MaterialPointDriver driver(const Teuchos::ParameterList& p) { return MaterialPointDriver(build(p), kRho); }

std::string errorOf(Teuchos::ParameterList p) {
  try {
    build(p);
  } catch (const hotm::InputError& e) {
    return e.what();
  }
  return "";
}

const double K0 = 1.0e11, MU0 = 4.0e10;

Teuchos::ParameterList elasticList() {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Thermo Elastic"));
  p.set("Bulk Modulus", K0);
  p.set("Shear Modulus", MU0);
  p.set("Thermal Expansion Coefficient", 1e-5);
  p.set("Reference Temperature", 300.0);
  return p;
}
Teuchos::ParameterList j2List(double yield = 8e8) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("J2 Thermo Visco Plastic"));
  p.set("Bulk Modulus", K0);
  p.set("Shear Modulus", MU0);
  p.set("Reference Temperature", 300.0);
  p.set("Yield Stress", yield);
  return p;
}
Teuchos::ParameterList liquidList() {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Newtonian Liquid"));
  p.set("Bulk Modulus", 5e10);
  p.set("Thermal Expansion Coefficient", 1e-5);
  p.set("Reference Temperature", 300.0);
  p.set("Viscosity", 5e-3);
  return p;
}
Teuchos::ParameterList phaseAwareList() {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Phase Aware"));
  p.set("Bulk Modulus", K0);
  p.set("Shear Modulus Temperatures", arr({300, 1900}));
  p.set("Shear Modulus Values", arr({4.4e10, 2.0e10}));
  p.set("Thermal Expansion Coefficient", 1e-5);
  p.set("Reference Temperature", 300.0);
  p.set("Yield Stress", 8e8);
  p.set("Softening Exponent", 1.0);
  p.set("Softening Reference Temperature", 300.0);
  p.set("Softening Melting Temperature", 1933.0);
  p.set("Liquid Viscosity", 5e-3);
  return p;
}

Mat3 diag(double a, double b, double c) { return Eigen::Vector3d(a, b, c).asDiagonal(); }
Mat3 rotation(double angle, Eigen::Vector3d axis) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }
double vonMises(const Mat3& s) {
  const Mat3 d = s - s.trace() / 3 * Mat3::Identity();
  return std::sqrt(1.5 * d.squaredNorm());
}
// The root of an increasing function on [lo, hi] by bisection (to round-off).
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++i) {
    const double m = 0.5 * (lo + hi);
    (f(m) > 0 ? hi : lo) = m;
  }
  return 0.5 * (lo + hi);
}

// ---------------------------------------------------------------------------------------------------- elastic

// tau = dW/dF F^T (Coleman), sigma = tau / J: central differences of the stored energy W(F) (per reference volume)
// against the model's stress. With h = 1e-6 the truncation error is h^2/6 |W'''| ~ 1e-12 K and the round-off
// eps |W| / h ~ 1e-10 K (|W| ~ 1e-1 K for these strains); 1e-8 K is two orders above both.
TEST(StressModels, ThermoElasticStressIsEnergyDerivative) {
  auto d = driver(elasticList());
  Mat3 F;
  F << 1.10, 0.20, -0.05, 0.03, 0.95, 0.10, 0.07, -0.12, 1.05;
  const double T = 800, h = 1e-6;
  const auto r = d.evaluate(F, T, 0, 1e-6);
  Mat3 P;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Mat3 Fp = F, Fm = F;
      Fp(i, j) += h;
      Fm(i, j) -= h;
      P(i, j) = (d.evaluate(Fp, T, 0, 1e-6).energy - d.evaluate(Fm, T, 0, 1e-6).energy) / (2 * h);
    }
  const Mat3 tau = P * F.transpose();
  const double err = (tau - F.determinant() * r.sigma).cwiseAbs().maxCoeff();
  report("Thermo Elastic |dW/dF F^T - J sigma|_max / K", err / K0);
  EXPECT_LT(err, 1e-8 * K0);
  EXPECT_GT(r.sigma.cwiseAbs().maxCoeff(), 1e-2 * K0);  // a strained state, not a trivial one
  EXPECT_NEAR((r.sigma - r.sigma.transpose()).norm(), 0.0, 1e-12 * K0);
  EXPECT_EQ(r.dissipation, 0.0);
  EXPECT_EQ(r.viscosity, 0.0);
}

// A free body heated by dT stretches by 1 + alpha dT without stress (exact by construction of Theta; round-off
// of K/2 (J - Theta/J) is a few eps K).
TEST(StressModels, FreeThermalExpansionGivesNoStress) {
  for (const auto& p : {elasticList(), liquidList(), phaseAwareList()}) {
    auto d = driver(p);
    const double T = 1100, x = 1e-5 * (T - 300);
    const auto r = d.evaluate((1 + x) * Mat3::Identity(), T, 0, 1e-6);
    report("free expansion |sigma|_max / K", r.sigma.cwiseAbs().maxCoeff() / K0);
    EXPECT_LT(r.sigma.cwiseAbs().maxCoeff(), 1e-14 * K0) << p.get<std::string>("Type");
  }
}

// Heated by dT with x = alpha dT = 1e-3. Fully constrained (F = I): sigma = K/2 (1 - (1 + x)^6) I exactly, which
// is -E alpha dT / (1 - 2 nu) = -3 K x times 1 + 5/2 x + O(x^2): |ratio - 1| <= 3x. Axially constrained, laterally
// free (F = diag(1, l, l), l from sigma_22 = 0): the linear theory gives sigma_11 = -E x; expanding the exact
// condition K/2 (l^4 - (1+x)^6) + 2 mu log(l)/3 = 0 to second order gives sigma_11 / (-E x) = 1 + c x with
// c = eta2/eta1 - 2 eta1 (computed below; -2.35 for nu = 0.3): |ratio - 1| <= 3x. The paper's 1 + 3 a dT in place of
// (1 + x)^6 would give ratios near 0.5 and fail both.
TEST(StressModels, ConstrainedBarsHeatedGiveThermalStress) {
  Teuchos::ParameterList p = elasticList();
  p.remove("Shear Modulus");
  p.set("Poisson's Ratio", 0.3);
  const double nu = 0.3, K = K0, mu = 1.5 * K * (1 - 2 * nu) / (1 + nu), E = 2 * mu * (1 + nu);
  auto d = driver(p);
  const double alpha = 1e-5, dT = 100, T = 300 + dT, x = alpha * dT;

  const auto full = d.evaluate(Mat3::Identity(), T, 0, 1e-6);
  EXPECT_NEAR(full.sigma(0, 0), 0.5 * K * (1 - std::pow(1 + x, 6)), 1e-12 * K);
  EXPECT_NEAR(full.sigma(0, 1), 0.0, 1e-12 * K);
  const double ratioFull = full.sigma(1, 1) / (-E * alpha * dT / (1 - 2 * nu));
  report("fully constrained sigma / (-E alpha dT/(1-2nu)) - 1", ratioFull - 1);
  EXPECT_LT(std::abs(ratioFull - 1), 3 * x);

  // Lateral stretch by Newton on sigma_22 (finite-difference slope), to |sigma_22| < 1e-9 |sigma_11|.
  double l = 1 + x, s22 = 0;
  MaterialPointDriver::Result r;
  for (int it = 0; it < 30; ++it) {
    r = d.evaluate(diag(1, l, l), T, 0, 1e-6);
    s22 = r.sigma(1, 1);
    if (std::abs(s22) < 1e-9 * std::abs(r.sigma(0, 0))) break;
    const double s22h = d.evaluate(diag(1, l + 1e-8, l + 1e-8), T, 0, 1e-6).sigma(1, 1);
    l -= s22 / ((s22h - s22) / 1e-8);
  }
  ASSERT_LT(std::abs(s22), 1e-9 * std::abs(r.sigma(0, 0)));
  // The exact finite-strain solution of the same model: eta = log l solves K/2 (e^{4 eta} - (1+x)^6) + 2 mu eta/3 = 0,
  // sigma_11 = -2 mu eta / l^2.
  const double eta = bisect([&](double e) { return 0.5 * K * (std::exp(4 * e) - std::pow(1 + x, 6)) + 2 * mu * e / 3; },
                            0.0, 10 * x);
  EXPECT_NEAR(r.sigma(0, 0), -2 * mu * eta / std::exp(2 * eta), 1e-8 * E * x);
  const double ratio = r.sigma(0, 0) / (-E * x);
  const double eta1 = 3 * K / (2 * K + 2 * mu / 3), eta2 = (7.5 * K - 4 * K * eta1 * eta1) / (2 * K + 2 * mu / 3);
  const double c = eta2 / eta1 - 2 * eta1;
  report("uniaxial-stress bar sigma_11 / (-E alpha dT) - 1", ratio - 1);
  report("  its second-order prediction c x", c * x);
  EXPECT_LT(std::abs(ratio - 1), 3 * x);
  EXPECT_NEAR(ratio - 1, c * x, 0.1 * std::abs(c) * x);  // the O(x^2) rest is x/c ~ 4e-4 of c x here
}

// ---------------------------------------------------------------------------------------------------- objectivity

// A rotation Q_k superposed at every step (F -> Q_k F, so dF -> Q_k+1 dF Q_k^T) rotates the stress, sigma ->
// Q sigma Q^T, and leaves the internal variables alone. Round-off of the spectral decompositions: 1e-9 of the
// largest stress is far above it and far below any error of a non-objective rate (O(angle) = 0.3).
TEST(StressModels, ObjectiveUnderSuperposedRotation) {
  for (const auto& p : {elasticList(), j2List(), liquidList(), phaseAwareList()}) {
    SCOPED_TRACE(p.get<std::string>("Type"));
    auto a = driver(p), b = driver(p);
    Mat3 G;
    G << 0.004, 0.003, -0.001, 0.002, -0.003, 0.001, 0.0, 0.002, 0.001;
    double worst = 0;
    for (int k = 1; k <= 12; ++k) {
      const Mat3 F = Mat3::Identity() + k * G, Q = rotation(0.3 * k, Eigen::Vector3d(1, 2, 3));
      const double T = 900, fl = 0.4;
      const auto ra = a.step(F, T, fl, 1e-6), rb = b.step(Q * F, T, fl, 1e-6);
      const double scale = ra.sigma.cwiseAbs().maxCoeff();
      ASSERT_GT(scale, 0);
      const double err = (rb.sigma - Q * ra.sigma * Q.transpose()).cwiseAbs().maxCoeff();
      worst = std::max(worst, err / scale);
      EXPECT_LT(err, 1e-9 * scale) << "step " << k;
      EXPECT_NEAR(rb.dissipation, ra.dissipation, 1e-9 * std::max(1.0, std::abs(ra.dissipation)));
      EXPECT_NEAR(rb.energy, ra.energy, 1e-9 * std::max(1.0, std::abs(ra.energy)));
      for (std::size_t s = 0; s < a.model().stateFields().size(); ++s)
        for (std::size_t c = 0; c < a.state(s).size(); ++c)
          EXPECT_NEAR(b.state(s)[c], a.state(s)[c], 1e-10) << "state " << s << " component " << c;
    }
    report("objectivity max |sigma' - Q sigma Q^T| / |sigma|", worst);
  }
}

// ---------------------------------------------------------------------------------------------------- J2

// Uniaxial stress: the axial stretch is prescribed, the lateral one found by Newton so that sigma_22 = 0. With
// coaxial, proportional flow the Kirchhoff stress tau = J sigma_11 and the plastic strain satisfy exactly
//   log(l_1) = ep + tau/(3 mu) + log(1 + 2 tau/(3 K)) / 6,   tau = sigma_c(ep) once yielded,
// (elastic deviatoric + volumetric Hencky strain, plus the plastic log strain), whatever the step size. The only
// errors are the two iterations' tolerances (lateral 1e-9 sigma_0, return mapping 1e-13 q): asserted 1e-8 sigma_0
// on tau and 1e-8 on ep.
struct UniaxialResult {
  double tauError = 0, epError = 0, finalTau = 0, finalEp = 0;
};
UniaxialResult runUniaxial(const Teuchos::ParameterList& p, const std::function<double(double)>& sigmaC,
                           double strainMax, int steps) {
  auto d = driver(p);
  const double sigma0 = sigmaC(0);
  double lateral = 1;
  UniaxialResult out;
  for (int k = 1; k <= steps; ++k) {
    const double eps = strainMax * k / steps, l1 = std::exp(eps);
    MaterialPointDriver::Result r;
    for (int it = 0; it < 50; ++it) {
      r = d.evaluate(diag(l1, lateral, lateral), 300, 0, 1e-3);
      if (std::abs(r.sigma(1, 1)) < 1e-9 * sigma0) break;
      const double h = 1e-9;
      const double s2 = d.evaluate(diag(l1, lateral + h, lateral + h), 300, 0, 1e-3).sigma(1, 1);
      lateral -= r.sigma(1, 1) / ((s2 - r.sigma(1, 1)) / h);
    }
    EXPECT_LT(std::abs(r.sigma(1, 1)), 1e-9 * sigma0);
    r = d.step(diag(l1, lateral, lateral), 300, 0, 1e-3);
    const double J = l1 * lateral * lateral, tau = J * r.sigma(0, 0), ep = d.state(1)[0];
    // The analytic curve at this strain.
    auto elasticStrain = [&](double t) { return t / (3 * MU0) + std::log(1 + 2 * t / (3 * K0)) / 6; };
    double tauA = bisect([&](double t) { return elasticStrain(t) - eps; }, 0, 3 * MU0 * eps * 2), epA = 0;
    if (tauA > sigma0) {
      epA = bisect([&](double e) { return e + elasticStrain(sigmaC(e)) - eps; }, 0, eps);
      tauA = sigmaC(epA);
    }
    out.tauError = std::max(out.tauError, std::abs(tau - tauA) / sigma0);
    out.epError = std::max(out.epError, std::abs(ep - epA));
    out.finalTau = tau;
    out.finalEp = ep;
  }
  return out;
}

TEST(StressModels, J2UniaxialStressPerfectlyPlastic) {
  const double s0 = 8e8;
  const auto r = runUniaxial(j2List(s0), [&](double) { return s0; }, 0.05, 50);
  report("J2 perfectly plastic uniaxial max |tau - analytic| / sigma_0", r.tauError);
  report("J2 perfectly plastic uniaxial max |ep - analytic|", r.epError);
  EXPECT_LT(r.tauError, 1e-8);
  EXPECT_LT(r.epError, 1e-8);
  EXPECT_GT(r.finalEp, 0.04);  // yielded: ep = 0.05 - (elastic strain ~ 0.007)
}

TEST(StressModels, J2UniaxialStressHardening) {
  const double s0 = 8e8, n = 4, ep0 = 0.01;
  Teuchos::ParameterList p = j2List(s0);
  p.set("Hardening Exponent", n);
  p.set("Reference Plastic Strain", ep0);
  const auto r = runUniaxial(p, [&](double e) { return s0 * std::pow(1 + e / ep0, 1 / n); }, 0.1, 40);
  report("J2 hardening uniaxial max |tau - analytic| / sigma_0", r.tauError);
  report("J2 hardening uniaxial max |ep - analytic|", r.epError);
  EXPECT_LT(r.tauError, 1e-8);
  EXPECT_LT(r.epError, 1e-8);
  EXPECT_GT(r.finalTau, 1.5 * s0);  // hardened: (1 + 9)^(1/4) = 1.78 at ep ~ 0.09
}

// Isochoric extension F = diag(l, l^-1/2, l^-1/2) (J = 1) at a constant log strain rate edot: once the elastic
// strain has stopped growing, dep/dt = edot and the von Mises Kirchhoff stress is sigma_c(T, edot) exactly (the
// backward-Euler increment is the exact one at steady flow). The dissipated power then equals the stress power
// sigma : d = (sigma_11 - sigma_22) edot. Asserted to 1e-8 relative (iteration tolerance 1e-13, 200 steps of
// settling: the elastic transient decays by (m-fold) geometric factors per step).
double steadyFlowStress(const Teuchos::ParameterList& p, double T, double rate, double* dissipationError) {
  auto d = driver(p);
  const double dt = 1e-4 / rate;  // log strain increment 1e-4 per step
  MaterialPointDriver::Result r;
  double eps = 0;
  for (int k = 1; k <= 400; ++k) {
    eps += rate * dt;
    const double l = std::exp(eps);
    r = d.step(diag(l, 1 / std::sqrt(l), 1 / std::sqrt(l)), T, 0, dt);
  }
  const double power = (r.sigma(0, 0) - r.sigma(1, 1)) * rate;
  if (dissipationError) *dissipationError = std::abs(r.dissipation - power) / power;
  return vonMises(r.sigma);
}

TEST(StressModels, J2ThermalSofteningOfFlowStress) {
  const double s0 = 8e8, T0 = 300, Tm = 1900, l = 0.7;
  Teuchos::ParameterList p = j2List(s0);
  p.set("Softening Exponent", l);
  p.set("Softening Reference Temperature", T0);
  p.set("Softening Melting Temperature", Tm);
  for (double T : {300.0, 1100.0, 1700.0}) {
    double dissErr = 0;
    const double s = steadyFlowStress(p, T, 1e3, &dissErr);
    const double expected = s0 * std::pow(1 - (T - T0) / (Tm - T0), l);
    report("J2 softening |sigma_vM / sigma_c(T) - 1|", std::abs(s / expected - 1));
    EXPECT_NEAR(s / expected, 1.0, 1e-8) << "T = " << T;
    EXPECT_LT(dissErr, 1e-8) << "T = " << T;
  }
  // At and above T_m the flow stress is 0: no deviatoric stress is carried.
  EXPECT_LT(steadyFlowStress(p, 1950, 1e3, nullptr), 1e-6 * s0);
}

TEST(StressModels, J2RateSensitivityFollowsPowerLaw) {
  const double s0 = 8e8, rate0 = 1e3, m = 10;
  Teuchos::ParameterList p = j2List(s0);
  p.set("Reference Strain Rate", rate0);
  p.set("Rate Sensitivity Exponent", m);
  for (double rate : {1e3, 1e5}) {
    double dissErr = 0;
    const double s = steadyFlowStress(p, 300, rate, &dissErr);
    const double expected = s0 * std::pow(1 + rate / rate0, 1 / m);
    report("J2 rate |sigma_vM / sigma_c(rate) - 1|", std::abs(s / expected - 1));
    report("J2 rate |dissipation / stress power - 1|", dissErr);
    EXPECT_NEAR(s / expected, 1.0, 1e-8) << "rate = " << rate;
    EXPECT_LT(dissErr, 1e-8) << "rate = " << rate;
  }
  // The two rates' flow stresses differ by the law's factor (101/2)^(1/10) = 1.48: the rate term acts.
  EXPECT_GT(steadyFlowStress(p, 300, 1e5, nullptr) / steadyFlowStress(p, 300, 1e3, nullptr), 1.4);
}

// ---------------------------------------------------------------------------------------------------- liquid

// Simple shear F = I + gammadot t e1 (x) e2: d = log(dF dF^T)/(2 dt) is sym(grad v) to relative O((gammadot dt)^2)
// = 1e-8, so sigma_12 = nu gammadot and the dissipation nu gammadot^2 to 1e-6; J = 1, T = T_ref: no pressure.
// The normal components of d are those of the step's spatial log strain, +-(gamma/2) sin(gamma/2) / dt with
// gamma = gammadot dt (its principal axes turn by gamma/4 over the step): |sigma_11| + |sigma_22| <= nu gammadot
// gamma, first order in the step and vanishing with it.
TEST(StressModels, NewtonianLiquidSimpleShear) {
  auto d = driver(liquidList());
  const double nu = 5e-3, rate = 1e4, dt = 1e-8;
  Mat3 F = Mat3::Identity();
  for (int k = 1; k <= 5; ++k) {
    F(0, 1) = rate * dt * k;
    const auto r = d.step(F, 300, 1, dt);
    report("Newtonian simple shear |sigma_12 / (nu gammadot) - 1|", std::abs(r.sigma(0, 1) / (nu * rate) - 1));
    EXPECT_NEAR(r.sigma(0, 1) / (nu * rate), 1.0, 1e-6);
    EXPECT_NEAR(r.sigma(1, 0), r.sigma(0, 1), 1e-12 * nu * rate);
    EXPECT_NEAR(r.dissipation / (nu * rate * rate), 1.0, 1e-6);
    EXPECT_LE(std::abs(r.sigma(0, 0)) + std::abs(r.sigma(1, 1)), nu * rate * (rate * dt));
    // sigma_33 = -2 nu tr(d)/3 is round-off: eps / dt in d, eps / (gammadot dt) = 2e-12 relative.
    EXPECT_LT(std::abs(r.sigma(2, 2)), 1e-10 * nu * rate);
    EXPECT_DOUBLE_EQ(r.viscosity, nu);
  }
  EXPECT_TRUE(d.model().supportsLiquid());
}

// ---------------------------------------------------------------------------------------------------- phase aware

std::unique_ptr<hotm::Material> meltingMaterial() {
  Teuchos::ParameterList m;
  m.set("Type", std::string("Temperature Dependent"));
  m.set("Density", kRho);
  m.set("Specific Heat", 600.0);
  m.set("Thermal Conductivity", 7.0);
  m.set("Latent Heat", 3.6e5);
  m.set("Melting Temperature", 1883.0);
  m.set("Melting Smoothing Width", 12.5);
  return hotm::Registry<hotm::Material>::instance().create(m, {"m.xml", {"HOTM", "Materials", "Ti"}});
}

// Below the solidus the phase-aware model is the J2 model, above the liquidus the Newtonian liquid (same
// parameters): equal to round-off along a loading path (f_l < 1e-15 at 1000 K, 1 - f_l < 1e-20 at 2000 K).
TEST(StressModels, PhaseAwareIsJ2BelowSolidusAndLiquidAboveLiquidus) {
  auto mat = meltingMaterial();
  Teuchos::ParameterList pa = phaseAwareList(), j2 = j2List();
  j2.remove("Shear Modulus");
  for (const char* k : {"Shear Modulus Temperatures", "Shear Modulus Values", "Thermal Expansion Coefficient",
                        "Softening Exponent", "Softening Reference Temperature", "Softening Melting Temperature"})
    j2.setEntry(k, pa.getEntry(k));
  Teuchos::ParameterList liq = liquidList();
  liq.set("Bulk Modulus", K0);
  auto a = driver(pa), b = driver(j2), c = driver(pa), e = driver(liq);
  Mat3 G;
  G << 0.004, 0.003, -0.001, 0.002, -0.003, 0.001, 0.0, 0.002, 0.001;
  for (int k = 1; k <= 8; ++k) {
    const Mat3 F = Mat3::Identity() + k * G;
    const double Ts = 1000, Tl = 2000;
    const auto ra = a.step(F, Ts, mat->liquidFraction(Ts), 1e-6), rb = b.step(F, Ts, 0, 1e-6);
    EXPECT_LT((ra.sigma - rb.sigma).cwiseAbs().maxCoeff(), 1e-12 * rb.sigma.cwiseAbs().maxCoeff()) << k;
    EXPECT_NEAR(ra.dissipation, rb.dissipation, 1e-12 * std::max(1.0, rb.dissipation));
    const auto rc = c.step(F, Tl, mat->liquidFraction(Tl), 1e-6), re = e.step(F, Tl, 1, 1e-6);
    EXPECT_LT((rc.sigma - re.sigma).cwiseAbs().maxCoeff(), 1e-12 * re.sigma.cwiseAbs().maxCoeff()) << k;
    EXPECT_NEAR(rc.dissipation, re.dissipation, 1e-12 * re.dissipation);
    EXPECT_NEAR(rc.viscosity, 5e-3, 1e-15);
  }
  EXPECT_GT(b.state(1)[0], 0.01);  // the J2 path yielded
}

// Heat a yielded point through the melting interval in steps dT = 0.1 K at fixed F. The stress is Lipschitz in T
// with constant L = sqrt(3) |dp/dT| + sqrt(2/3) (s max|df_l/dT| + |dsigma_c/dT| + s |dmu/dT| / mu_min), s the largest
// flow stress of the sweep (at its start):
// the pressure's expansion term, the fading solid deviator (|dev tau| <= sqrt(2/3) sigma_c), the softening, and
// an elastic deviator 2 mu dev e with |dev e| <= sqrt(2/3) sigma_0 / (2 mu). Each step's change must stay below
// 1.5 L dT (the 1.5 covers the O(dT^2) rest: dT f_l''/f_l' < 1e-2). A jump in the blend (a switch at any f_l)
// at f_l = 1/2 would be ~ sigma_c(1883 K) / 2 = 1.2e7 Pa against 1.5 L dT ~ 1.2e6 Pa. Above the liquidus the plastic state is relaxed;
// cooled back, the point is stress-free in shear in its melted shape.
TEST(StressModels, PhaseAwareContinuousThroughMeltingAndRelaxed) {
  auto mat = meltingMaterial();
  auto d = driver(phaseAwareList());
  const double s0 = 8e8, K = K0, alpha = 1e-5, T0 = 300, Tm = 1933, sigmaW = 12.5, dt = 1e-6;
  const double lam = 1.012;
  const Mat3 F = diag(lam, 1 / std::sqrt(lam), 1 / std::sqrt(lam)) *
                 (Mat3::Identity() + 0.004 * (Eigen::Vector3d::UnitX() * Eigen::Vector3d::UnitY().transpose()));
  d.step(F, 300, 0, dt);
  ASSERT_GT(d.state(1)[0], 1e-3);  // yielded at room temperature

  const double dT = 0.1;
  const double dpdT = 0.5 * K * 6 * alpha * std::pow(1 + alpha * (2000 - 300), 5);
  const double dmudT = (4.4e10 - 2.0e10) / 1600, muMin = 2.0e10;
  const double scMax = s0 * (Tm - 1780) / (Tm - T0);  // sigma_c decreases with T: its largest is at 1780 K
  const double L = std::sqrt(3.0) * dpdT +
                   std::sqrt(2.0 / 3.0) * (scMax / (std::sqrt(2 * kPi) * sigmaW) + s0 / (Tm - T0) + scMax * dmudT / muMin);
  const double bound = 1.5 * L * dT;
  Mat3 previous = d.step(F, 1780, mat->liquidFraction(1780), dt).sigma;
  const double startShear = vonMises(previous);
  double worst = 0;
  for (double T = 1780 + dT; T <= 2000 + 1e-9; T += dT) {
    const auto r = d.step(F, T, mat->liquidFraction(T), dt);
    const double jump = (r.sigma - previous).norm();
    worst = std::max(worst, jump);
    ASSERT_LT(jump, bound) << "T = " << T << " f_l = " << mat->liquidFraction(T);
    previous = r.sigma;
  }
  report("phase aware largest stress change per 0.1 K step (Pa)", worst);
  report("  its bound 1.5 L dT (Pa)", bound);
  EXPECT_GT(startShear, 20 * bound);       // the sweep removes a shear stress far above the per-step bound
  EXPECT_LT(vonMises(previous), 1e-6 * s0);  // molten: no shear at rest
  EXPECT_EQ(d.state(1)[0], 0.0);            // plastic strain relaxed
  const Mat3 Fp = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d.state(0).data());
  const Mat3 Fe = F * Fp.inverse();
  Eigen::SelfAdjointEigenSolver<Mat3> es(Fe * Fe.transpose());
  const Eigen::Vector3d e = 0.5 * es.eigenvalues().array().log().matrix();
  EXPECT_LT((e - Eigen::Vector3d::Constant(e.mean())).norm(), 1e-12);  // no elastic shear strain left
  EXPECT_NEAR(Fp.determinant(), 1.0, 1e-12);
  // Solidify back to room temperature at the same F: no shear stress, no pressure (J = 1, T = T_ref).
  for (double T = 2000; T >= 300; T -= 50) previous = d.step(F, T, mat->liquidFraction(T), dt).sigma;
  report("phase aware after re-solidification |sigma|_max (Pa)", previous.cwiseAbs().maxCoeff());
  EXPECT_LT(previous.cwiseAbs().maxCoeff(), 1.0);  // Pa: round-off, 1e-16 strains times 1e11 Pa is 1e-5 Pa
}

// ---------------------------------------------------------------------------------------------------- ceiling

// With a ceiling below the wave speed, K and mu scale by s = rho c_max^2 / (K + 4/3 mu): the wave speed equals
// the ceiling and the elastic stress (linear in K and mu at fixed F) scales by s, both to round-off. A ceiling
// above it changes nothing. waveSpeed() gives the uncapped speed.
TEST(StressModels, WaveSpeedCeilingScalesModuli) {
  Mat3 F;
  F << 1.001, 0.0004, 0.0, 0.0002, 0.9995, 0.0001, 0.0, -0.0003, 1.0002;  // elastic: below the yield stress
  for (const auto& p : {elasticList(), liquidList(), phaseAwareList()}) {
    SCOPED_TRACE(p.get<std::string>("Type"));
    auto d = driver(p);
    const double T = 300, fl = 0.0;
    const auto free = d.evaluate(F, T, fl, 1e-6);
    const double rho = kRho / F.determinant();
    EXPECT_NEAR(free.waveSpeed, d.model().waveSpeed(rho, T, fl), 1e-12 * free.waveSpeed);
    const double ceiling = free.waveSpeed / 3;
    const auto capped = d.evaluate(F, T, fl, 1e-6, ceiling);
    EXPECT_NEAR(capped.waveSpeed, ceiling, 1e-12 * ceiling);
    if (p.get<std::string>("Type") != "Newtonian Liquid") {  // (the liquid's viscous stress is not scaled)
      const double err = (capped.sigma - free.sigma / 9).cwiseAbs().maxCoeff();
      EXPECT_LT(err, 1e-12 * free.sigma.cwiseAbs().maxCoeff());
    }
    const auto high = d.evaluate(F, T, fl, 1e-6, 2 * free.waveSpeed);
    EXPECT_EQ(high.waveSpeed, free.waveSpeed);
    EXPECT_EQ((high.sigma - free.sigma).cwiseAbs().maxCoeff(), 0.0);
  }
}

// Separate ceilings for the two phases: a solid-only model takes the solid's, the phase-aware model the solid's
// at f_l = 0, the liquid's at f_l = 1 and the linear blend between.
TEST(StressModels, SolidAndLiquidCeilingsBlendByLiquidFraction) {
  Mat3 F;
  F << 1.001, 0.0004, 0.0, 0.0002, 0.9995, 0.0001, 0.0, -0.0003, 1.0002;
  {
    auto d = driver(elasticList());
    const double c = d.evaluate(F, 300, 0.0, 1e-6).waveSpeed;
    EXPECT_NEAR(d.evaluate(F, 300, 0.0, 1e-6, c / 5, c / 2).waveSpeed, c / 2, 1e-12 * c);
  }
  auto d = driver(phaseAwareList());
  for (double fl : {0.0, 0.5, 1.0}) {
    SCOPED_TRACE(fl);
    const double c = d.evaluate(F, 300, fl, 1e-6).waveSpeed;  // uncapped: above both ceilings below
    const double liquid = 50.0, solid = 200.0;
    ASSERT_GT(c, solid);
    const double expected = fl * liquid + (1 - fl) * solid;
    EXPECT_NEAR(d.evaluate(F, 300, fl, 1e-6, liquid, solid).waveSpeed, expected, 1e-12 * expected);
  }
  // A partly molten point with one phase uncapped (0) keeps its physical moduli.
  const double c = d.evaluate(F, 300, 0.5, 1e-6).waveSpeed;
  EXPECT_EQ(d.evaluate(F, 300, 0.5, 1e-6, 50.0, 0.0).waveSpeed, c);
}

// ---------------------------------------------------------------------------------------------------- bad input

void expectRejected(Teuchos::ParameterList p, const std::string& parameter, const std::string& text = "") {
  const std::string m = errorOf(p);
  EXPECT_NE(m.find("parameter: " + parameter), std::string::npos) << "expected '" << parameter << "' named:\n" << m;
  if (!text.empty()) {
    EXPECT_NE(m.find(text), std::string::npos) << m;
  }
  EXPECT_NE(m.find("HOTM -> Stress Models -> Ti"), std::string::npos) << m;
}

TEST(StressModels, BadParametersRejectedNamingTheParameter) {
  Teuchos::ParameterList p = elasticList();
  p.set("Bulk Modulus", -1.0);
  expectRejected(p, "Bulk Modulus", "out of range");
  p = elasticList();
  p.set("Bulk Modulus", 0.0);
  expectRejected(p, "Bulk Modulus");
  p = elasticList();
  p.remove("Bulk Modulus");
  expectRejected(p, "Bulk Modulus", "missing");
  p = elasticList();
  p.remove("Shear Modulus");
  p.set("Poisson's Ratio", 0.5);
  expectRejected(p, "Poisson's Ratio", "out of range");
  p.set("Poisson's Ratio", -1.0);
  expectRejected(p, "Poisson's Ratio", "out of range");
  p = elasticList();
  p.set("Poisson's Ratio", 0.3);
  expectRejected(p, "Poisson's Ratio", "together");
  p = elasticList();
  p.remove("Shear Modulus");
  expectRejected(p, "Shear Modulus", "missing");
  p = elasticList();
  p.set("Shear Modulus", 0.0);
  expectRejected(p, "Shear Modulus");
  p = elasticList();
  p.set("Thermal Expansion Coefficient", -1e-5);
  expectRejected(p, "Thermal Expansion Coefficient");
  p = elasticList();
  p.set("Shear Modulus Temperatures", arr({300, 1000}));
  p.set("Shear Modulus Values", arr({4e10, 3e10}));
  expectRejected(p, "Shear Modulus", "more than one form");
  p = elasticList();
  p.set("Bulk Modulus Value", 1e11);
  expectRejected(p, "Bulk Modulus Value");  // unknown parameter

  p = j2List();
  p.set("Yield Stress", -1.0);
  expectRejected(p, "Yield Stress", "out of range");
  p = j2List();
  p.remove("Yield Stress");
  expectRejected(p, "Yield Stress", "missing");
  p = j2List();
  p.set("Hardening Exponent", 4.0);
  expectRejected(p, "Reference Plastic Strain", "missing");
  p = j2List();
  p.set("Rate Sensitivity Exponent", 10.0);
  expectRejected(p, "Reference Strain Rate", "missing");
  p = j2List();
  p.set("Softening Exponent", 1.0);
  p.set("Softening Reference Temperature", 1000.0);
  p.set("Softening Melting Temperature", 900.0);
  expectRejected(p, "Softening Melting Temperature", "not above");

  p = liquidList();
  p.remove("Viscosity");
  expectRejected(p, "Viscosity", "missing");
  p = liquidList();
  p.set("Viscosity", 0.0);
  expectRejected(p, "Viscosity");
  p = liquidList();
  p.set("Shear Modulus", 1e10);
  expectRejected(p, "Shear Modulus");  // a liquid has none: unknown parameter

  p = phaseAwareList();
  p.remove("Liquid Viscosity");
  expectRejected(p, "Liquid Viscosity", "missing");
  p = phaseAwareList();
  p.remove("Softening Exponent");
  expectRejected(p, "Softening Exponent", "missing");
  p = phaseAwareList();
  p.set("Relaxation Liquid Fraction", 0.0);
  expectRejected(p, "Relaxation Liquid Fraction", "out of range");

  // A good list of each builds, and only the liquid-capable ones say so.
  EXPECT_FALSE(build(elasticList())->supportsLiquid());
  EXPECT_FALSE(build(j2List())->supportsLiquid());
  EXPECT_TRUE(build(liquidList())->supportsLiquid());
  EXPECT_TRUE(build(phaseAwareList())->supportsLiquid());
}

// ---------------------------------------------------------------------------------------------------- shipped sets

// The shipped Phase Aware sets build, and their wave speed sqrt((K + 4/3 mu)/rho) at room temperature is a metal's
// longitudinal sound speed (5-7 km/s: a units slip of 10^3 in a modulus would give a factor 30); mu fades to 0 and
// the yield stress vanishes when molten; K and the viscosity stay positive at every temperature.
void checkShippedMechanics(const std::string& file, double rho) {
  SCOPED_TRACE(file);
  Teuchos::RCP<Teuchos::ParameterList> list = Teuchos::getParametersFromXmlFile(file);
  ASSERT_EQ(list->get<std::string>("Type"), "Phase Aware");
  auto m = hotm::Registry<StressModel>::instance().create(*list, {file, {"HOTM", "Stress Models", "shipped"}});
  const double c = m->waveSpeed(rho, 293.15, 0);
  report("shipped set wave speed at 293 K (m/s)", c);
  EXPECT_GT(c, 5000);
  EXPECT_LT(c, 7000);
  EXPECT_TRUE(m->supportsLiquid());
  MaterialPointDriver d(std::move(m), rho);
  for (double T = 300; T <= 3000; T += 100) {
    const auto r = d.evaluate(Mat3::Identity(), T, T > 2500 ? 1.0 : 0.0, 1e-6);
    EXPECT_GT(r.waveSpeed, 1000) << T;
    EXPECT_TRUE(std::isfinite(r.sigma.norm())) << T;
  }
}

TEST(StressModels, ShippedMechanicsSetsBuild) {
  checkShippedMechanics(HOTM_TEST_DATA_DIR "/../../xml_inputs/materials/Ti-6Al-4V_mechanics.xml", 4430);
  checkShippedMechanics(HOTM_TEST_DATA_DIR "/../../xml_inputs/materials/Al6061_mechanics.xml", 2700);
}

}  // namespace
