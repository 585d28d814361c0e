// An out-of-tree HOTM plugin: a ring-shaped ("doughnut", Laguerre-Gauss LG01) laser beam moving on a scan path,
// q(r) = q0 (r^2 / w^2) exp(-2 r^2 / w^2), zero on the axis and largest at r = w / sqrt(2). It shows that a beam of
// any profile needs only its shape: hotm::LaserBeam (boundary/Hotm_LaserGeometry.hpp) brings the power, the scan
// path, the beam direction, the shadows, the projected areas and the average over the step, and peakFor() the q0
// that makes the profile carry the absorbed power A P.
#include <boundary/Hotm_HeatFlux.hpp>
#include <boundary/Hotm_LaserGeometry.hpp>

#include <cmath>

namespace example {

class RingLaserFlux : public hotm::HeatFlux {
 public:
  // u = r^2 / w^2.
  static double shape(double u) { return u * std::exp(-2.0 * u); }

  static hotm::ParameterSchema schema() {
    hotm::ParameterSchema s("A ring-shaped (doughnut, LG01) laser beam, q(r) = q0 (r^2/w^2) exp(-2 r^2/w^2), with q0 "
                            "such that a plane normal to the beam absorbs A P; moving along a scan path (example "
                            "plugin).");
    hotm::LaserBeam::addSchema(s, "Radius w of the ring's profile: the flux is largest at r = w / sqrt(2) and falls "
                               "to 1.5% of that at r = 2 w.", 3.0);
    return s;
  }
  RingLaserFlux(const Teuchos::ParameterList& p, const hotm::InputContext& ctx)
      : beam_(p, ctx.inputDirectory()), peak_(beam_.peakFor(shape)) {}

  void updateGeometry(const hotm::SurfaceState& s, const Teuchos::Comm<int>& comm) override { beam_.updateShadows(s, comm); }
  void addNodalHeat(const hotm::SurfaceState& s, double* heat, double* /*dHeatdT: independent of T*/) const override {
    beam_.addHeat(s, peak_, shape, heat);
  }
  double peak() const { return peak_; }

 private:
  hotm::LaserBeam beam_;
  double peak_;  // q0 (W/m^2)
};

}  // namespace example

HOTM_REGISTER(hotm::HeatFlux, example::RingLaserFlux, "Ring Laser")
