// Stress Model Type "J2 Thermo Visco Plastic": finite-strain J2 thermo-visco-plasticity (paper eqs. 36-40,
// 49-53) with the return mapping of materials/Hotm_J2Plasticity.hpp on the elastic logarithmic strain:
//
//   tau = J p I + 2 mu dev e_e,  e_e = 1/2 log(Fe Fe^T),  Fe = F Fp^-1,  sigma = tau / J,
//   von Mises(dev tau) <= sigma_c(ep, T, dep/dt),
//
// the flow stress on the Kirchhoff stress. The plastic work is dissipated entirely (the stored plastic energy W^p
// of eq. 40 is not kept as stored energy): dissipated power per current volume sigma_c dep/dt / J.
#include <cmath>

#include "materials/Hotm_FiniteStrain.hpp"
#include "materials/Hotm_J2Plasticity.hpp"
#include "materials/Hotm_J2StateFields.hpp"
#include "materials/Hotm_StressModel.hpp"
#include "materials/Hotm_ThermoElasticity.hpp"

namespace hotm {
namespace {

class J2ThermoViscoPlasticModel : public StressModel {
 public:
  static ParameterSchema schema() {
    ParameterSchema s(
        "Finite-strain J2 (von Mises) thermo-visco-plasticity, F = Fe Fp (paper eqs. 36-40, 49-53). Elastic "
        "response as 'Thermo Elastic' in the elastic logarithmic strain e_e = 1/2 log(Fe Fe^T). Flow stress on the "
        "Kirchhoff stress tau = J sigma: sigma_c = sigma_0 (1 + ep/ep_0)^(1/n) (1 - theta)^l (1 + dep/dt / "
        "edot_0)^(1/m), theta = (T - T_0)/(T_m - T_0) in [0, 1] (each factor 1 when its parameters are absent). "
        "Return mapping by the exponential map: radial return of the trial Hencky strain's deviator with the "
        "plastic increment from q - 3 mu dep = sigma_c, Fp_n+1 = Fp_n F^-1 exp(dep N) F. Point fields "
        "plastic_deformation_gradient (9, initial identity) and equivalent_plastic_strain. The plastic work is "
        "dissipated: sigma_c dep/dt / J per current volume. No viscosity; cannot carry a melted point.");
    ThermoElasticity::addSchema(s, true);
    FlowStress::addSchema(s, false);
    return s;
  }
  J2ThermoViscoPlasticModel(const Teuchos::ParameterList& p, const InputContext& ctx)
      : elastic_(p, ctx, true), flow_(p, ctx, false) {}

  std::vector<PointFieldSpec> stateFields() const override { return j2StateFields(); }

  void update(const StressUpdateInput& in, const StressModelState& state,
              const StressUpdateOutput& out) const override {
    using strain::Mat3;
    const double* FpOld = state.old[0];
    const double* epOld = state.old[1];
    double* FpNow = state.now[0];
    double* epNow = state.now[1];
    for (std::size_t i = 0; i < in.count; ++i) {
      const double T = in.temperature[i];
      double K = elastic_.bulkModulus(T), mu = elastic_.shearModulus(T);
      scaleModuliToCeiling(K, mu, in.density[i], in.solidWaveSpeedCeiling);
      const Mat3 F = strain::load(in.F + 9 * i);
      const double J = F.determinant(), theta = elastic_.theta(T);
      const J2Result r = j2ReturnMapping(flow_, F, strain::load(FpOld + 9 * i), epOld[i], T, in.dt, mu);
      const Mat3 sigma = volumetricPressure(K, J, theta) * Mat3::Identity() + r.tauDev / J;
      strain::store(sigma, out.stress + 9 * i);
      strain::store(r.Fp, FpNow + 9 * i);
      epNow[i] = r.ep;
      if (out.waveSpeed) out.waveSpeed[i] = std::sqrt((K + 4.0 / 3.0 * mu) / in.density[i]);
      if (out.viscosity) out.viscosity[i] = 0.0;
      if (out.dissipation) out.dissipation[i] = r.flowStress * r.dep / in.dt / J;
      if (out.energy) out.energy[i] = volumetricEnergy(K, J, theta) + mu * r.devE.squaredNorm();
    }
  }
  double waveSpeed(double rho, double T, double) const override {
    return std::sqrt((elastic_.bulkModulus(T) + 4.0 / 3.0 * elastic_.shearModulus(T)) / rho);
  }

 private:
  ThermoElasticity elastic_;
  FlowStress flow_;
};

}  // namespace

HOTM_REGISTER(StressModel, J2ThermoViscoPlasticModel, "J2 Thermo Visco Plastic")

}  // namespace hotm
