// Heat Flux Type "Volumetric Source": a power density q''' (W/m^3) deposited in the material points inside a box
// during a time window; each point receives q''' V_p, spread to its nodes with the shape functions.
#include <algorithm>
#include <limits>
#include <stdexcept>

#include "boundary/Hotm_HeatFlux.hpp"
#include "boundary/Hotm_ScanPath.hpp"

namespace hotm {
namespace {

class VolumetricSource : public HeatFlux {
 public:
  static ParameterSchema schema() {
    ParameterSchema s("A uniform volumetric heat source in the material points inside a box during a time window.");
    s.addDouble("Power Density", "Heat generated per unit volume (negative: a sink).", "W/m^3").isRequired();
    exactlyThreeEntries(s.addDoubleArray("Box Lower", "Lower corner {x, y, z} of the heated box (inclusive). "
                                         "Absent: no lower bound.", "m"));
    exactlyThreeEntries(s.addDoubleArray("Box Upper", "Upper corner {x, y, z} of the heated box (inclusive), not "
                                         "below Box Lower. Absent: no upper bound.", "m"));
    s.addDouble("Start Time", "Acts from this time on (inclusive). Absent: from the start.", "s");
    s.addDouble("End Time", "Acts before this time (exclusive), after Start Time. Absent: to the end.", "s");
    return s;
  }

  explicit VolumetricSource(const Teuchos::ParameterList& p) : q_(p.get<double>("Power Density")) {
    const double inf = std::numeric_limits<double>::infinity();
    lower_ = p.isParameter("Box Lower") ? vec3Parameter(p, "Box Lower") : Vec3{-inf, -inf, -inf};
    upper_ = p.isParameter("Box Upper") ? vec3Parameter(p, "Box Upper") : Vec3{inf, inf, inf};
    for (int c = 0; c < 3; ++c)
      if (upper_[c] < lower_[c])
        throw std::invalid_argument("'Box Upper' entry " + std::to_string(c) + " is below the same entry of 'Box Lower'");
    if (p.isParameter("Start Time")) start_ = p.get<double>("Start Time");
    if (p.isParameter("End Time")) end_ = p.get<double>("End Time");
    if (!(end_ > start_)) throw std::invalid_argument("'End Time' must be after 'Start Time'");
  }

  void addNodalHeat(const SurfaceState&, double*, double*) const override {}
  void addPointHeat(const PointState& s, double* heat) const override {
    // The step's share inside the time window (instantaneous when the step has no length).
    double on;
    if (s.time > s.stepStart) {
      const double o = std::min(s.time, end_) - std::max(s.stepStart, start_);
      on = o > 0 ? o / (s.time - s.stepStart) : 0.0;
    } else {
      on = s.time >= start_ && s.time < end_ ? 1.0 : 0.0;
    }
    if (on == 0) return;
    for (std::size_t i = 0; i < s.count; ++i) {
      const double* x = s.position + 3 * i;
      bool in = true;
      for (int c = 0; c < 3; ++c) in = in && x[c] >= lower_[c] && x[c] <= upper_[c];
      if (in) heat[i] += on * q_ * s.volume[i];
    }
  }

 private:
  double q_;
  Vec3 lower_, upper_;
  double start_ = -std::numeric_limits<double>::infinity(), end_ = std::numeric_limits<double>::infinity();
};

}  // namespace

HOTM_REGISTER(HeatFlux, VolumetricSource, "Volumetric Source")

}  // namespace hotm
