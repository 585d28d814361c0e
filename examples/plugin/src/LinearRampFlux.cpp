// An out-of-tree HOTM plugin: a heat flux whose density ramps linearly in time, q(t) = q0 + qdot t.
// Built as its own shared library against an installed HOTM (docs/writing_a_plugin.md) and loaded by name from the
// XML input: <ParameterList name="Plugins"><Parameter name="Libraries" type="Array(string)" value="{...so}"/>.
#include <boundary/Hotm_HeatFlux.hpp>

#include <cmath>

namespace example {

class LinearRampFlux : public hotm::HeatFlux {
 public:
  static hotm::ParameterSchema schema() {
    hotm::ParameterSchema s("A uniform surface heat flux density that ramps linearly in time (example plugin).");
    s.addDouble("Initial Flux", "Heat flux density at t = 0.", "W/m^2").isRequired();
    s.addDouble("Flux Rate", 0.0, "Rate of change of the flux density.", "W/(m^2 s)");
    return s;
  }
  explicit LinearRampFlux(const Teuchos::ParameterList& p)
      : q0_(p.get<double>("Initial Flux")), rate_(p.get<double>("Flux Rate")) {}

  // SurfaceState's contract: the heat of a step is the load averaged over [stepStart, time]. For a linear ramp the
  // average is the value at the step's midpoint (stepStart is NaN when an instantaneous value is asked for).
  void addNodalHeat(const hotm::SurfaceState& s, double* heat, double* /*dHeatdT: independent of T*/) const override {
    const double t = std::isnan(s.stepStart) ? s.time : 0.5 * (s.stepStart + s.time);
    const double q = q0_ + rate_ * t;
    for (std::size_t i = 0; i < s.count; ++i) heat[i] += q * s.area[i];
  }

 private:
  double q0_, rate_;
};

}  // namespace example

HOTM_REGISTER(hotm::HeatFlux, example::LinearRampFlux, "Linear Ramp Flux")
