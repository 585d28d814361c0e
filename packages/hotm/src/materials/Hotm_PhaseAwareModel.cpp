// Stress Model Type "Phase Aware": one model that carries a material point from solid to liquid and back (paper
// sec. 3.4, eqs. 41, 49, 54). With f_l the point's liquid fraction (from its thermal material):
//
//   tau = J p(K(T), J, T) I + (1 - f_l) tau_dev^J2(mu_s(T), sigma_c(T)) ,  sigma = tau / J + 2 f_l nu_l(T) dev d
//
// i.e. the effective shear modulus and flow stress are (1 - f_l) mu_s and (1 - f_l) sigma_c (scaling both by one
// factor leaves the return mapping's plastic strain unchanged, so the J2 update runs with mu_s, sigma_c), and the
// viscosity is f_l nu_l. K(T) and alpha(T) are single tables over both phases. Every term is C0 in T when f_l,
// the tables and the softening factor are: the shear stress fades as the point melts (eq. 41) and the liquid's
// viscous stress grows in. Where f_l >= 'Relaxation Liquid Fraction' the point counts as liquid and its plastic
// state is relaxed: ep = 0 and Fp = J^-1/3 U (F = R U), so that Fe = J^1/3 R carries no shear strain and the
// point re-solidifies stress-free in shear in its current shape. The stress changes there by at most
// (1 - f_l) |tau_dev^J2| <= (1 - threshold) sqrt(2/3) sigma_c.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "materials/Hotm_FiniteStrain.hpp"
#include "materials/Hotm_J2Plasticity.hpp"
#include "materials/Hotm_J2StateFields.hpp"
#include "materials/Hotm_PropertyForms.hpp"
#include "materials/Hotm_StressModel.hpp"
#include "materials/Hotm_ThermoElasticity.hpp"

namespace hotm {
namespace {

class PhaseAwareModel : public StressModel {
 public:
  static ParameterSchema schema() {
    ParameterSchema s(
        "Phase-aware thermo-mechanics (paper sec. 3.4): the 'J2 Thermo Visco Plastic' solid below the solidus, "
        "the 'Newtonian Liquid' above the liquidus, blended by the point's liquid fraction f_l (from its thermal "
        "material): sigma = p I + (1 - f_l) dev tau_J2 / J + 2 f_l nu_l dev d. The shear modulus and the flow "
        "stress fade with (1 - f_l) (eq. 41), the viscosity grows with f_l; K(T) and alpha(T) are one table each "
        "over both phases, so the stress is C0 in T. Where f_l >= 'Relaxation Liquid Fraction' the plastic state "
        "is relaxed (ep = 0, Fp = J^-1/3 U): a re-solidified point is stress-free in shear in its current shape. "
        "The thermal softening law is required (the flow stress must vanish by melting). Point fields "
        "plastic_deformation_gradient and equivalent_plastic_strain. Dissipation: (1 - f_l) sigma_c dep/dt / J + "
        "2 f_l nu_l dev d : dev d. Wave speed sqrt((K + 4/3 (1 - f_l) mu)/rho).");
    ThermoElasticity::addSchema(s, true);
    FlowStress::addSchema(s, true);
    addPropertyForms(s, "Liquid Viscosity",
                     "dynamic shear viscosity nu_l(T) of the liquid (eq. 45), weighted by the liquid fraction",
                     "Pa s", true);
    s.addDouble("Relaxation Liquid Fraction", 0.9999,
                "Liquid fraction from which a point counts as liquid and its plastic state is relaxed (ep = 0, "
                "elastic shear strain 0). The stress changes there by at most (1 - this) sqrt(2/3) sigma_c.",
                "-")
        .greaterThan(0.0)
        .atMost(1.0);
    return s;
  }
  PhaseAwareModel(const Teuchos::ParameterList& p, const InputContext& ctx)
      : elastic_(p, ctx, true), flow_(p, ctx, true), relax_(p.get<double>("Relaxation Liquid Fraction")) {
    try {
      viscosity_ = *readProperty(p, "Liquid Viscosity", true, ctx);
    } catch (const std::invalid_argument& e) {
      throw InputError(ctx, "Liquid Viscosity", std::string(e.what()) + " (a melting material needs it)",
                       "exactly one of 'Liquid Viscosity' (a constant), 'Liquid Viscosity Temperatures' with "
                       "'Liquid Viscosity Values' (a table), or 'Liquid Viscosity File' (a CSV file), > 0");
    }
  }

  std::vector<PointFieldSpec> stateFields() const override { return j2StateFields(); }
  bool supportsLiquid() const override { return true; }

  void update(const StressUpdateInput& in, const StressModelState& state,
              const StressUpdateOutput& out) const override {
    using strain::Mat3;
    const double* FpOld = state.old[0];
    const double* epOld = state.old[1];
    double* FpNow = state.now[0];
    double* epNow = state.now[1];
    for (std::size_t i = 0; i < in.count; ++i) {
      const double T = in.temperature[i];
      const double fl = std::clamp(in.liquidFraction[i], 0.0, 1.0), fs = 1.0 - fl;
      double K = elastic_.bulkModulus(T), muS = elastic_.shearModulus(T);
      double muEff = fs * muS;
      const double scale = scaleModuliToCeiling(K, muEff, in.density[i], in.ceilingFor(fl));
      muS *= scale;
      const Mat3 F = strain::load(in.F + 9 * i);
      const double J = F.determinant(), theta = elastic_.theta(T);
      const double nu = fl * viscosity_.value(T);
      const Mat3 devD = strain::deviator(strain::rateOfDeformation(strain::load(in.dF + 9 * i), in.dt));
      Mat3 sigma = volumetricPressure(K, J, theta) * Mat3::Identity() + 2.0 * nu * devD;
      double plastic = 0.0, shearEnergy = 0.0;
      if (fl >= relax_) {
        // Fp = J^-1/3 U: U = sqrt(F^T F)
        const strain::Spectral c = strain::spectral(F.transpose() * F);
        const Mat3 Fp = strain::compose(c, c.values.array().sqrt().matrix()) / std::cbrt(J);
        strain::store(Fp, FpNow + 9 * i);
        epNow[i] = 0.0;
      } else {
        const J2Result r = j2ReturnMapping(flow_, F, strain::load(FpOld + 9 * i), epOld[i], T, in.dt, muS);
        sigma += (fs / J) * r.tauDev;
        strain::store(r.Fp, FpNow + 9 * i);
        epNow[i] = r.ep;
        plastic = fs * r.flowStress * r.dep / in.dt / J;
        shearEnergy = fs * muS * r.devE.squaredNorm();
      }
      strain::store(sigma, out.stress + 9 * i);
      if (out.waveSpeed) out.waveSpeed[i] = std::sqrt((K + 4.0 / 3.0 * muEff) / in.density[i]);
      if (out.viscosity) out.viscosity[i] = nu;
      if (out.dissipation) out.dissipation[i] = plastic + 2.0 * nu * devD.squaredNorm();
      if (out.energy) out.energy[i] = volumetricEnergy(K, J, theta) + shearEnergy;
    }
  }
  double waveSpeed(double rho, double T, double liquidFraction) const override {
    const double fs = 1.0 - std::clamp(liquidFraction, 0.0, 1.0);
    return std::sqrt((elastic_.bulkModulus(T) + 4.0 / 3.0 * fs * elastic_.shearModulus(T)) / rho);
  }

 private:
  ThermoElasticity elastic_;
  FlowStress flow_;
  double relax_;
  PropertyTable viscosity_ = PropertyTable::constant(0.0);
};

}  // namespace

HOTM_REGISTER(StressModel, PhaseAwareModel, "Phase Aware")

}  // namespace hotm
