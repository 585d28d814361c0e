// The explicit mechanics' stages on a serial cube: the mechanical patch test of the internal force, the stable
// step, and the artificial viscosity of eqs. 32-34.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/Hotm_PointFields.hpp"
#include "materials/Hotm_StressModel.hpp"
#include "mechanics/Hotm_ExplicitMechanics.hpp"
#include "thermal/Hotm_SymmetricCorrection.hpp"
#include "../support/Hotm_TestDiscretizations.hpp"

namespace {

// A uniform stress sigma0 at every point. With gradients G that satisfy the discrete divergence theorem
// sum_p V_p G_a(x_p) = b_a (b_a: the node's outward area vector, 0 inside), f_a = -sigma0 b_a exactly: interior
// nodes are unloaded. Returns max_a |f_a + sigma0 b_a| over interior nodes and over surface nodes, relative to
// |sigma0| times the mean boundary-node area.
struct PatchResult {
  double interior = 0, surface = 0;
};
PatchResult patch(const hotm::LocalDiscretization& d, const hotm::MeshfreeConnectivity& c, const double* grad) {
  const double s0[9] = {2.0, 0.5, -0.3, 0.5, -1.0, 0.7, -0.3, 0.7, 0.4};  // Pa
  hotm::PointFields pf;
  pf.resize(static_cast<std::size_t>(d.numPoints()));
  pf.add({"stress", 9, {0.0}, hotm::kPointOutput, "Pa", ""});
  double* s = pf.data("stress");
  for (hotm::LO p = 0; p < d.numPoints(); ++p)
    for (int k = 0; k < 9; ++k) s[9 * p + k] = s0[k];
  hotm::ExplicitMechanics m(hotm::MechanicsSettings{});
  std::vector<double> f(3 * static_cast<std::size_t>(d.numOverlapNodes()), 0.0), b(f.size(), 0.0);
  m.addInternalForces(d, pf, c.offsets().data(), c.nodes().data(), grad, f.data());
  std::vector<bool> onSurface(static_cast<std::size_t>(d.numOverlapNodes()), false);
  double area = 0;
  for (std::size_t k = 0; k < d.surfaceNode.size(); ++k) {
    onSurface[d.surfaceNode[k]] = true;
    for (int i = 0; i < 3; ++i) b[3 * d.surfaceNode[k] + i] = d.surfaceAreaVector[3 * k + i];
    area += d.surfaceArea[k] / double(d.surfaceNode.size());
  }
  PatchResult r;
  for (hotm::LO a = 0; a < d.numOverlapNodes(); ++a) {
    double e = 0;
    for (int i = 0; i < 3; ++i) {
      double sb = 0;
      for (int j = 0; j < 3; ++j) sb += s0[3 * i + j] * b[3 * a + j];
      e = std::max(e, std::abs(f[3 * a + i] + sb));
    }
    e /= 2.0 * area;  // |sigma0| ~ 2 Pa
    (onSurface[a] ? r.surface : r.interior) = std::max(onSurface[a] ? r.surface : r.interior, e);
  }
  return r;
}

}  // namespace

TEST(ExplicitMechanics, CorrectedGradientsPassTheMechanicalPatchTest) {
  hotm::test::KuhnCubeConnectivity k(6);
  hotm::SymmetricCorrection corr(1e-10, 5000);
  const auto st = corr.compute(k.d, k.c);
  ASSERT_TRUE(st.converged);
  const PatchResult fixed = patch(k.d, k.c, corr.gradients().data());
  const PatchResult plain = patch(k.d, k.c, k.c.gradient().data());
  // The correction solves the divergence theorem to a relative 1e-10: the force residual is of that order
  // times the number of support entries; 1e-6 leaves four orders for the sum.
  EXPECT_LT(fixed.interior, 1e-6);
  EXPECT_LT(fixed.surface, 1e-6);
  // The flaw the correction removes: with the plain LME gradients a uniform stress pushes nodes (percent-level).
  EXPECT_GT(plain.interior + plain.surface, 1e-3);
  std::printf("patch test: corrected %.2e / %.2e, plain %.2e / %.2e (interior / surface)\n", fixed.interior,
              fixed.surface, plain.interior, plain.surface);
}

namespace {
// Small-strain isotropic elasticity on the Hencky strain of F (enough for the stage tests; the real models are
// in materials/).
class TestElastic : public hotm::StressModel {
 public:
  TestElastic(double K, double mu, double nu) : K_(K), mu_(mu), nu_(nu) {}
  void update(const hotm::StressUpdateInput& in, const hotm::StressModelState&,
              const hotm::StressUpdateOutput& out) const override {
    for (std::size_t p = 0; p < in.count; ++p) {
      const double* F = in.F + 9 * p;
      double eps[9];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) eps[3 * i + j] = 0.5 * (F[3 * i + j] + F[3 * j + i]) - (i == j ? 1.0 : 0.0);
      const double tr = eps[0] + eps[4] + eps[8];
      for (int k = 0; k < 9; ++k) out.stress[9 * p + k] = 2 * mu_ * eps[k] + ((k % 4 == 0) ? (K_ - 2 * mu_ / 3) * tr : 0.0);
      out.waveSpeed[p] = std::sqrt((K_ + 4 * mu_ / 3) / in.density[p]);
      out.viscosity[p] = nu_;
      out.dissipation[p] = 0;
      if (out.energy) out.energy[p] = 0;
    }
  }
  double waveSpeed(double rho, double, double) const override { return std::sqrt((K_ + 4 * mu_ / 3) / rho); }
  double K_, mu_, nu_;
};
}  // namespace

TEST(ExplicitMechanics, StableStepAndArtificialViscosity) {
  hotm::LocalDiscretization d = hotm::test::kuhnCubeAlone(3);
  const std::size_t np = static_cast<std::size_t>(d.numPoints());
  for (std::size_t p = 0; p < np; ++p) d.mpDensity[p] = 1000.0;
  TestElastic model(1e9, 0.5e9, 2.0);
  hotm::PointFields pf;
  pf.resize(np);
  pf.add({"temperature", 1, {300.0}, 0u, "K", ""});
  pf.add({"liquid_fraction", 1, {0.0}, 0u, "-", ""});
  hotm::MechanicsSettings s;
  s.safety = 0.5;
  hotm::ExplicitMechanics m(s);
  m.setup(d, pf, std::vector<const hotm::StressModel*>(np, &model));
  // Uniform compression by 1% in one step of 1 ns: Delta u = h log(J) / dt < 0 switches eq. 33 on.
  std::vector<double> dF(9 * np, 0.0);
  const double dt = 1e-9, a = 0.99;
  for (std::size_t p = 0; p < np; ++p) {
    for (int k = 0; k < 3; ++k) dF[9 * p + 4 * k] = a;
    for (int k = 0; k < 9; ++k) d.mpF[9 * p + k] = dF[9 * p + k];
  }
  Teuchos::SerialComm<int> comm;
  ASSERT_LT(m.updateStress(d, pf, dF.data(), dt).badPoint, 0);
  const double c = std::sqrt((1e9 + 4 * 0.5e9 / 3) / 1000.0);
  double worst = 0, dtMin = 1e300;
  for (std::size_t p = 0; p < np; ++p) {
    const double h = d.mpSpacing[p];
    const double du = h * 3 * std::log(a) / dt;
    const double dnu = std::max(0.0, 0.75 * h * 1000.0 * (0.1 * c - 1.0 * du) - 2.0);
    worst = std::max(worst, std::abs(pf.data("viscosity")[p] - (2.0 + dnu)) / (2.0 + dnu));
    // sigma = elastic + 2 dnu d, d = log(a) / dt I.
    // eps = (a - 1) I gives 3 K (a - 1); the viscous part 2 dnu d with d = log(a) / dt I.
    const double expect = 1e9 * 3 * (a - 1) + 2 * dnu * std::log(a) / dt;
    worst = std::max(worst, std::abs(pf.data("stress")[9 * p] - expect) / std::abs(expect));
    EXPECT_NEAR(pf.data("stress")[9 * p + 1], 0.0, 1e-6 * std::abs(expect));
    dtMin = std::min(dtMin, h / (c + 2 * (2.0 + dnu) / (1000.0 * h)));
  }
  EXPECT_LT(worst, 1e-10);
  double bound = 0;
  const double step = m.stableStep(d, pf, comm, &bound);
  EXPECT_NEAR(bound, dtMin, 1e-12 * dtMin);
  EXPECT_NEAR(step, 0.5 * dtMin, 1e-12 * dtMin);
  // In tension the artificial viscosity is off: only the physical one.
  for (std::size_t p = 0; p < np; ++p)
    for (int k = 0; k < 3; ++k) dF[9 * p + 4 * k] = d.mpF[9 * p + 4 * k] = 1.01;
  m.updateStress(d, pf, dF.data(), dt);
  for (std::size_t p = 0; p < np; ++p) EXPECT_DOUBLE_EQ(pf.data("viscosity")[p], 2.0);
}
