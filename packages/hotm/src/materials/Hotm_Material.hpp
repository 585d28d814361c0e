#pragma once
// Materials: the "Materials" list's sublists, referenced by name from "Regions". The interface grows with the
// physics (thermal and mechanical updates work on flat arrays of the material points of one material); the
// foundation needs the reference density, from which each material point's mass is m_p = rho_0 V_p.
#include "core/Hotm_Registry.hpp"

namespace hotm {

class Material {
 public:
  virtual ~Material() = default;
  // Mass density in the reference configuration (kg/m^3).
  virtual double referenceDensity() const = 0;
  // Specific heat capacity (J/(kg K)) and thermal conductivity (W/(m K)) at temperature T (K).
  virtual double specificHeat(double T) const = 0;
  virtual double conductivity(double T) const = 0;
  // dk/dT (W/(m K^2)), for Newton's Jacobian. The default is a central difference over +-0.01 K: exact for a
  // constant or piecewise-linear k away from the table's knots. Override it where the derivative is known.
  virtual double conductivityDerivative(double T) const {
    constexpr double dT = 0.01;
    return (conductivity(T + dT) - conductivity(T - dT)) / (2 * dT);
  }
  // Melting (liquidus) temperature (K) that sets the phase field; 0 = the material does not melt.
  virtual double meltingTemperature() const { return 0.0; }
  // Liquid fraction f_l(T) in [0, 1] (-): the phase-aware stress model blends solid and liquid by it. The
  // default is a step at meltingTemperature(); a material with a melting interval overrides it.
  virtual double liquidFraction(double T) const {
    const double Tm = meltingTemperature();
    return Tm > 0 && T >= Tm ? 1.0 : 0.0;
  }
  // Solidus temperature (K): below it f_l = 0 (to round-off). The default is meltingTemperature().
  virtual double solidusTemperature() const { return meltingTemperature(); }
  // Specific enthalpy e(T) = integral of the apparent heat capacity from a fixed reference temperature (J/kg),
  // latent heat included, and its derivative, the apparent heat capacity de/dT (J/(kg K)). The thermal step
  // balances enthalpy differences e(T_n+1) - e(T_n), which conserves energy exactly across phase change.
  virtual double enthalpy(double T) const = 0;
  virtual double apparentHeatCapacity(double T) const = 0;
};

template <>
Registry<Material>& Registry<Material>::instance();

}  // namespace hotm
