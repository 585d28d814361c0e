// Heat Flux Type "Gaussian Laser": the paper's eq. 60, q(r) = 2 A P / (pi w^2) exp(-2 r^2 / w^2), w the 1/e^2
// radius, moving along a scan path; q integrates to A P over a plane normal to the beam.
#include "boundary/Hotm_HeatFlux.hpp"
#include "boundary/Hotm_LaserGeometry.hpp"

namespace hotm {
namespace {

class GaussianLaserFlux : public HeatFlux {
 public:
  static ParameterSchema schema() {
    ParameterSchema s("A Gaussian laser beam (eq. 60), q(r) = 2 A P / (pi w^2) exp(-2 r^2/w^2) with r the distance "
                      "from the beam axis, applied with the projected area to the surface nodes facing the beam, "
                      "moving along a scan path; no heat while the laser is off or outside the path's time span.");
    LaserBeam::addSchema(s);
    return s;
  }
  GaussianLaserFlux(const Teuchos::ParameterList& p, const InputContext& ctx)
      : beam_(p, ctx.inputDirectory()), peak_(2.0 * beam_.absorbedPower() / (std::acos(-1.0) * beam_.radius() * beam_.radius())) {}

  void updateGeometry(const SurfaceState& s, const Teuchos::Comm<int>& comm) override { beam_.updateShadows(s, comm); }
  void addNodalHeat(const SurfaceState& s, double* heat, double* /*dHeatdT: independent of T*/) const override {
    beam_.addHeat(s, peak_, [](double rw2) { return std::exp(-2.0 * rw2); }, heat);
  }

 private:
  LaserBeam beam_;
  double peak_;  // W/m^2
};

}  // namespace

HOTM_REGISTER(HeatFlux, GaussianLaserFlux, "Gaussian Laser")

}  // namespace hotm
