// An out-of-tree HOTM plugin: a material whose conductivity is linear in temperature, k(T) = k0 (1 + b (T - T0)),
// with constant density and specific heat (no latent heat). The interface is materials/Hotm_Material.hpp.
#include <materials/Hotm_Material.hpp>

namespace example {

class LinearConductivityMaterial : public hotm::Material {
 public:
  static hotm::ParameterSchema schema() {
    hotm::ParameterSchema s("Constant density and specific heat; thermal conductivity linear in temperature, "
                            "k(T) = k0 (1 + b (T - T0)) (example plugin).");
    s.addDouble("Density", "Mass density.", "kg/m^3").isRequired().positive();
    s.addDouble("Specific Heat", "Specific heat capacity c.", "J/(kg K)").isRequired().positive();
    s.addDouble("Conductivity", "Thermal conductivity k0 at the Reference Temperature.", "W/(m K)").isRequired().positive();
    s.addDouble("Conductivity Slope", 0.0, "Relative change b of the conductivity per kelvin.", "1/K");
    s.addDouble("Reference Temperature", 293.15, "Temperature T0 at which k = k0.", "K").positive();
    s.addDouble("Maximum Temperature", 4000.0,
                "Highest temperature the run may reach; k must stay positive up to it (checked here).", "K")
        .positive();
    return s;
  }
  explicit LinearConductivityMaterial(const Teuchos::ParameterList& p)
      : rho_(p.get<double>("Density")), c_(p.get<double>("Specific Heat")), k0_(p.get<double>("Conductivity")),
        b_(p.get<double>("Conductivity Slope")), t0_(p.get<double>("Reference Temperature")) {
    // A check the schema cannot express (it involves two parameters): a ParameterError names the parameter, and
    // HOTM reports it with the file and the list.
    const double tmax = p.get<double>("Maximum Temperature");
    for (double T : {0.0, tmax})
      if (!(conductivity(T) > 0))
        throw hotm::ParameterError("Conductivity Slope", "makes k(" + std::to_string(T) + " K) <= 0",
                                   "a slope with k0 (1 + b (T - T0)) > 0 for 0 <= T <= Maximum Temperature");
  }

  double referenceDensity() const override { return rho_; }
  double specificHeat(double) const override { return c_; }
  double conductivity(double T) const override { return k0_ * (1.0 + b_ * (T - t0_)); }
  double conductivityDerivative(double) const override { return k0_ * b_; }
  double enthalpy(double T) const override { return c_ * T; }  // J/kg from 0 K; only differences matter
  double apparentHeatCapacity(double) const override { return c_; }

 private:
  double rho_, c_, k0_, b_, t0_;
};

}  // namespace example

HOTM_REGISTER(hotm::Material, example::LinearConductivityMaterial, "Linear Conductivity")
