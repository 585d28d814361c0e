// Stress Model Type "Thermo Elastic": isotropic thermo-elasticity in the logarithmic strain (paper eqs. 35, 40,
// 49, 50; materials/Hotm_ThermoElasticity.hpp for the thermal-expansion factor):
//
//   e = 1/2 log(F F^T),  W = K/4 [J^2 - 1 - 2 Theta log J] + mu |dev e|^2,
//   tau = J p I + 2 mu dev e  (= dW/dF F^T),  sigma = tau / J,  p = K/2 (J - Theta/J).
//
// The paper's eq. 49 writes 2 mu eps_dev for the Cauchy deviator; the Cauchy stress of its own energy (the Coleman
// relation in the first line of eq. 49) has the 1/J, kept here so that the stress is exactly the energy's.
#include <cmath>

#include "materials/Hotm_FiniteStrain.hpp"
#include "materials/Hotm_StressModel.hpp"
#include "materials/Hotm_ThermoElasticity.hpp"

namespace hotm {
namespace {

class ThermoElasticModel : public StressModel {
 public:
  static ParameterSchema schema() {
    ParameterSchema s(
        "Isotropic thermo-elasticity in the logarithmic (Hencky) strain e = 1/2 log(F F^T) (paper eqs. 35, 40, 49, "
        "50): W = K/4 [J^2 - 1 - 2 Theta log J] + mu |dev e|^2, Cauchy stress sigma = p I + 2 mu dev e / J with "
        "the mean stress p = K/2 (J - Theta/J) (positive in tension), Theta = (1 + alpha (T - T_ref))^6, so that a "
        "free body expands by 1 + alpha (T - T_ref) without stress. No viscosity, no dissipation; the wave speed "
        "is sqrt((K + 4/3 mu)/rho) (K and mu scaled down together where it exceeds the Solid Wave Speed Ceiling).");
    ThermoElasticity::addSchema(s, true);
    return s;
  }
  ThermoElasticModel(const Teuchos::ParameterList& p, const InputContext& ctx) : elastic_(p, ctx, true) {}

  void update(const StressUpdateInput& in, const StressModelState&, const StressUpdateOutput& out) const override {
    using strain::Mat3;
    for (std::size_t i = 0; i < in.count; ++i) {
      const double T = in.temperature[i];
      double K = elastic_.bulkModulus(T), mu = elastic_.shearModulus(T);
      scaleModuliToCeiling(K, mu, in.density[i], in.solidWaveSpeedCeiling);
      const Mat3 F = strain::load(in.F + 9 * i);
      const double J = F.determinant(), theta = elastic_.theta(T);
      const Mat3 devE = strain::deviator(strain::henckyStrain(F));
      const Mat3 sigma = volumetricPressure(K, J, theta) * Mat3::Identity() + (2.0 * mu / J) * devE;
      strain::store(sigma, out.stress + 9 * i);
      if (out.waveSpeed) out.waveSpeed[i] = std::sqrt((K + 4.0 / 3.0 * mu) / in.density[i]);
      if (out.viscosity) out.viscosity[i] = 0.0;
      if (out.dissipation) out.dissipation[i] = 0.0;
      if (out.energy) out.energy[i] = volumetricEnergy(K, J, theta) + mu * devE.squaredNorm();
    }
  }
  double waveSpeed(double rho, double T, double) const override {
    return std::sqrt((elastic_.bulkModulus(T) + 4.0 / 3.0 * elastic_.shearModulus(T)) / rho);
  }

 private:
  ThermoElasticity elastic_;
};

}  // namespace

HOTM_REGISTER(StressModel, ThermoElasticModel, "Thermo Elastic")

}  // namespace hotm
