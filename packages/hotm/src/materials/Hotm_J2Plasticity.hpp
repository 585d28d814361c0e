#pragma once
// J2 (von Mises) thermo-visco-plasticity at finite strain (paper eqs. 36-39, 51-53), shared by "J2 Thermo Visco
// Plastic" and "Phase Aware".
//
// Flow stress (Kirchhoff, Pa): power-law hardening (eq. 53), thermal softening (eq. 53) and a power-law rate
// factor (an overstress law; without the rate parameters it is 1):
//
//   sigma_c = sigma_0 (1 + ep/ep_0)^(1/n) (1 - theta)^l (1 + dep/dt / edot_0)^(1/m),
//   theta = (T - T_0) / (T_m - T_0) clamped to [0, 1]
//
// Return mapping (exponential map; Weber-Anand / Eterovic-Bathe): the trial elastic deformation Fe = F Fp_n^-1,
// its Hencky strain e = 1/2 log(Fe Fe^T), the trial Kirchhoff deviator 2 mu dev e and its von Mises value
// q = sqrt(3/2) |2 mu dev e|. If q > sigma_c(ep_n, T, 0), the increment dep solves the scalar equation
//
//   q - 3 mu dep = sigma_c(ep_n + dep, T, dep / dt)
//
// (safeguarded Newton), the elastic strain returns radially, dev e -= dep N, N = sqrt(3/2) dev e / |dev e|, and
// Fp_n+1 = Fp_n F^-1 exp(dep N) F (det 1: N is traceless; renormalised against round-off drift).
#include <Teuchos_ParameterList.hpp>

#include "core/Hotm_Error.hpp"
#include "core/Hotm_ParameterSchema.hpp"
#include "materials/Hotm_FiniteStrain.hpp"

namespace hotm {

class FlowStress {
 public:
  // `softeningRequired`: the phase-aware model needs the softening law (its flow stress must vanish by melting).
  static void addSchema(ParameterSchema& s, bool softeningRequired);
  FlowStress(const Teuchos::ParameterList& p, const InputContext& ctx, bool softeningRequired);
  // sigma_c (Pa) at plastic strain ep, temperature T (K) and plastic strain rate (1/s).
  double value(double ep, double T, double rate) const {
    return sigma0_ * hardening(ep) * softening(T) * rateFactor(rate);
  }
  // d sigma_c / d dep at ep = ep_n + dep, rate = dep / dt.
  double slope(double ep, double T, double rate, double dt) const;
  double softening(double T) const;
  double yieldStress() const { return sigma0_; }

 private:
  double hardening(double ep) const { return invN_ > 0 ? std::pow(1.0 + ep / ep0_, invN_) : 1.0; }
  double rateFactor(double rate) const { return invM_ > 0 ? std::pow(1.0 + rate / rate0_, invM_) : 1.0; }
  double sigma0_ = 0, ep0_ = 1, invN_ = 0, T0_ = 0, Tm_ = 0, l_ = 0, rate0_ = 1, invM_ = 0;
  bool softens_ = false;
};

// One point's return mapping. In: F (n+1), Fp_n, ep_n, T, dt, mu (> 0). Out: the Kirchhoff deviator tauDev, the
// elastic Hencky strain's deviator devE (for the stored energy), Fp_n+1, ep_n+1 and the flow stress reached
// (sigma_c at the end of the step, 0 if the step is elastic).
struct J2Result {
  strain::Mat3 tauDev, devE, Fp;
  double ep = 0, dep = 0, flowStress = 0;
};
J2Result j2ReturnMapping(const FlowStress& law, const strain::Mat3& F, const strain::Mat3& FpOld, double epOld,
                         double T, double dt, double mu);

}  // namespace hotm
