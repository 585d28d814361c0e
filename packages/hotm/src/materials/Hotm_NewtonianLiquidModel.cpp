// Stress Model Type "Newtonian Liquid": a nearly incompressible Newtonian liquid (paper eqs. 45, 50, 54):
//
//   sigma = p I + 2 nu(T) dev d,  p = K/2 (J - Theta/J),  d = log(dF dF^T) / (2 dt)  (eq. 34's measure),
//   dev d = d - tr(d)/3 I  (eq. 45 prints 1/2: a typo), dissipated power 2 nu dev d : dev d.
//
// d is the logarithmic rate of the step's incremental deformation: objective for rotations superposed at either
// end of the step, and equal to sym(grad v) to first order in the step's strain increment.
#include <cmath>
#include <stdexcept>

#include "materials/Hotm_FiniteStrain.hpp"
#include "materials/Hotm_PropertyForms.hpp"
#include "materials/Hotm_StressModel.hpp"
#include "materials/Hotm_ThermoElasticity.hpp"

namespace hotm {
namespace {

class NewtonianLiquidModel : public StressModel {
 public:
  static ParameterSchema schema() {
    ParameterSchema s(
        "Nearly incompressible Newtonian liquid (paper eqs. 45, 50, 54): sigma = p I + 2 nu dev d, with the mean "
        "stress p = K/2 (J - Theta/J) (positive in tension; Theta = (1 + alpha (T - T_ref))^6), the rate of "
        "deformation d = log(dF dF^T)/(2 dt) from the step's incremental deformation gradient dF (eq. 34) and "
        "dev d = d - tr(d)/3 I. Dissipated power 2 nu dev d : dev d; wave speed sqrt(K/rho) (K scaled down where "
        "it exceeds the Wave Speed Ceiling; the viscosity is not scaled). Take a large K for a nearly "
        "incompressible liquid.");
    ThermoElasticity::addSchema(s, false);
    addPropertyForms(s, "Viscosity", "dynamic shear viscosity nu(T) of eq. 45", "Pa s", true);
    return s;
  }
  NewtonianLiquidModel(const Teuchos::ParameterList& p, const InputContext& ctx) : elastic_(p, ctx, false) {
    try {
      viscosity_ = *readProperty(p, "Viscosity", true, ctx);
    } catch (const std::invalid_argument& e) {
      throw InputError(ctx, "Viscosity", e.what(),
                       "exactly one of 'Viscosity' (a constant), 'Viscosity Temperatures' with 'Viscosity Values' "
                       "(a table), or 'Viscosity File' (a CSV file), > 0");
    }
  }

  void update(const StressUpdateInput& in, const StressModelState&, const StressUpdateOutput& out) const override {
    using strain::Mat3;
    for (std::size_t i = 0; i < in.count; ++i) {
      const double T = in.temperature[i];
      double K = elastic_.bulkModulus(T), mu = 0.0;
      scaleModuliToCeiling(K, mu, in.density[i], in.waveSpeedCeiling);
      const double nu = viscosity_.value(T);
      const double J = strain::load(in.F + 9 * i).determinant(), theta = elastic_.theta(T);
      const Mat3 devD = strain::deviator(strain::rateOfDeformation(strain::load(in.dF + 9 * i), in.dt));
      const Mat3 sigma = volumetricPressure(K, J, theta) * Mat3::Identity() + 2.0 * nu * devD;
      strain::store(sigma, out.stress + 9 * i);
      if (out.waveSpeed) out.waveSpeed[i] = std::sqrt(K / in.density[i]);
      if (out.viscosity) out.viscosity[i] = nu;
      if (out.dissipation) out.dissipation[i] = 2.0 * nu * devD.squaredNorm();
      if (out.energy) out.energy[i] = volumetricEnergy(K, J, theta);
    }
  }
  double waveSpeed(double rho, double T, double) const override {
    return std::sqrt(elastic_.bulkModulus(T) / rho);
  }
  bool supportsLiquid() const override { return true; }

 private:
  ThermoElasticity elastic_;
  PropertyTable viscosity_ = PropertyTable::constant(0.0);
};

}  // namespace

HOTM_REGISTER(StressModel, NewtonianLiquidModel, "Newtonian Liquid")

}  // namespace hotm
