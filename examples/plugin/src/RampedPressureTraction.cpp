// An out-of-tree HOTM plugin: a pressure that ramps up linearly to its final value, p(t) = p1 min(1, t / t_ramp),
// on the surface nodes a hotm::SurfaceSelection picks (a box, a cone of normals, a node set), so that it selects
// nodes with the same parameters and checks as the built-in loads. The interface is boundary/Hotm_Traction.hpp.
#include <boundary/Hotm_SurfaceSelection.hpp>
#include <boundary/Hotm_Traction.hpp>

#include <algorithm>

namespace example {

class RampedPressureTraction : public hotm::Traction {
 public:
  static hotm::ParameterSchema schema() {
    hotm::ParameterSchema s("A pressure p(t) = p1 min(1, t / t_ramp) on the selected surface nodes, positive pushing "
                            "inwards: f_i = -p A_i n_i (example plugin).");
    s.addDouble("Pressure", "Final pressure p1, positive when compressive.", "Pa").isRequired();
    s.addDouble("Ramp Time", "Time t_ramp over which the pressure rises from 0 to p1.", "s").isRequired().positive();
    hotm::SurfaceSelection::addSchema(s, false);
    return s;
  }
  explicit RampedPressureTraction(const Teuchos::ParameterList& p)
      : p1_(p.get<double>("Pressure")), ramp_(p.get<double>("Ramp Time")), select_(p, false) {}

  // Forces at the time s.time (the explicit mechanics' step).
  void addNodalForces(const hotm::SurfaceState& s, double* force) const override {
    if (!select_.active(s.time)) return;
    const double pressure = p1_ * std::min(1.0, s.time / ramp_);
    for (std::size_t i = 0; i < s.count; ++i) {
      const double w = select_.weight(s, i);
      if (w == 0) continue;
      // The area vector (exact on flat faces and at edges) when HOTM provides it, else area times normal.
      for (int c = 0; c < 3; ++c)
        force[3 * i + c] -= pressure * w * (s.areaVector ? s.areaVector[3 * i + c] : s.area[i] * s.normal[3 * i + c]);
    }
  }

 private:
  double p1_, ramp_;
  hotm::SurfaceSelection select_;
};

}  // namespace example

HOTM_REGISTER(hotm::Traction, example::RampedPressureTraction, "Ramped Pressure")
