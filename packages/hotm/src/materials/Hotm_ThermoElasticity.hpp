#pragma once
// The thermo-elastic part every stress model shares (paper eqs. 40, 49, 50), with the thermal-expansion factor
// corrected (docs/mechanics_materials.md, "Thermal expansion"):
//
//   W_vol(J, T) = K(T)/4 [J^2 - 1 - 2 Theta(T) log J],   W_dev = mu(T) |dev e|^2,   e = 1/2 log(Fe Fe^T)
//   p = dW_vol/dJ = K(T)/2 [J - Theta(T)/J]   (mean Cauchy stress, positive in tension)
//   Theta(T) = J_th(T)^2,  J_th = (1 + alpha(T) (T - T_ref))^3
//
// so a free body heated by dT takes the isotropic stretch 1 + alpha dT with no stress (alpha is the mean, secant,
// linear expansion coefficient from T_ref). The paper's 1 + 3 a dT in place of Theta expands a free body by
// J = sqrt(1 + 3 a dT), half the volume change of a linear coefficient a.
//
// Parameters (addSchema/constructor): "Bulk Modulus" (K), the shear modulus as "Shear Modulus" (mu) or
// "Poisson's Ratio" (constant nu, mu = 3K (1 - 2 nu) / (2 (1 + nu))), "Thermal Expansion Coefficient" (alpha) and
// "Reference Temperature" (T_ref). K, mu and alpha are constants, tables or CSV files (materials/Hotm_PropertyForms).
#include <Teuchos_ParameterList.hpp>

#include <cmath>
#include <optional>

#include "core/Hotm_Error.hpp"
#include "core/Hotm_ParameterSchema.hpp"
#include "materials/Hotm_PropertyTable.hpp"

namespace hotm {

class ThermoElasticity {
 public:
  // `shear`: whether the model has a shear modulus (a liquid has none).
  static void addSchema(ParameterSchema& s, bool shear);
  ThermoElasticity(const Teuchos::ParameterList& p, const InputContext& ctx, bool shear);

  double bulkModulus(double T) const { return bulk_.value(T); }
  double shearModulus(double T) const {
    if (shear_) return shear_->value(T);
    if (hasPoisson_) return 1.5 * bulk_.value(T) * (1 - 2 * poisson_) / (1 + poisson_);
    return 0.0;
  }
  double expansion(double T) const { return expansion_ ? expansion_->value(T) : 0.0; }
  double referenceTemperature() const { return reference_; }
  // Theta(T) = (1 + alpha (T - T_ref))^6; the linear stretch is kept >= 1e-3 so that Theta stays positive even
  // for data that would shrink a body to nothing (not a physical state).
  double theta(double T) const {
    const double stretch = std::max(1.0 + expansion(T) * (T - reference_), 1e-3);
    const double s3 = stretch * stretch * stretch;
    return s3 * s3;
  }

 private:
  PropertyTable bulk_;
  std::optional<PropertyTable> shear_, expansion_;
  bool hasPoisson_ = false;
  double poisson_ = 0, reference_ = 293.15;
};

// Mean Cauchy stress of eq. 50 (with Theta) and the volumetric energy per reference volume.
inline double volumetricPressure(double K, double J, double theta) { return 0.5 * K * (J - theta / J); }
inline double volumetricEnergy(double K, double J, double theta) {
  return 0.25 * K * (J * J - 1.0 - 2.0 * theta * std::log(J));
}

}  // namespace hotm
