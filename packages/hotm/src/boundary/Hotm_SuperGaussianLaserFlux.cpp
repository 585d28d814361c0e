// Heat Flux Type "Super-Gaussian Laser": q(r) = q0 exp(-2 (r/w)^p), a flatter top for p > 2 (p = 2: Gaussian).
// Normalisation: with u = 2 (r/w)^p, the integral of exp(-2 (r/w)^p) 2 pi r dr over the plane is
// pi w^2 2^(1 - 2/p) Gamma(2/p) / p, so q0 = A P p 2^(2/p) / (2 pi w^2 Gamma(2/p)) absorbs A P.
#include "boundary/Hotm_HeatFlux.hpp"
#include "boundary/Hotm_LaserGeometry.hpp"

namespace hotm {
namespace {

class SuperGaussianLaserFlux : public HeatFlux {
 public:
  static ParameterSchema schema() {
    ParameterSchema s("A super-Gaussian laser beam of order p, q(r) = q0 exp(-2 (r/w)^p) with q0 = A P p 2^(2/p) / "
                      "(2 pi w^2 Gamma(2/p)) so that a plane absorbs A P; p = 2 is the Gaussian, larger p a flatter "
                      "top. Applied like the Gaussian Laser: projected area, facing nodes, along a scan path.");
    s.addDouble("Order", "Order p of the profile (2: Gaussian; flatter top for larger p).", "-").isRequired().atLeast(2);
    LaserBeam::addSchema(s);
    return s;
  }
  SuperGaussianLaserFlux(const Teuchos::ParameterList& p, const InputContext& ctx)
      : beam_(p, ctx.inputDirectory()),
        halfOrder_(0.5 * p.get<double>("Order")),
        peak_(beam_.absorbedPower() * 2.0 * halfOrder_ * std::pow(2.0, 1.0 / halfOrder_) /
              (2.0 * std::acos(-1.0) * beam_.radius() * beam_.radius() * std::tgamma(1.0 / halfOrder_))) {}

  void updateGeometry(const SurfaceState& s, const Teuchos::Comm<int>& comm) override { beam_.updateShadows(s, comm); }
  void addNodalHeat(const SurfaceState& s, double* heat, double* /*dHeatdT: independent of T*/) const override {
    const double m = halfOrder_;  // (r/w)^p = (r^2/w^2)^(p/2)
    beam_.addHeat(s, peak_, [m](double rw2) { return std::exp(-2.0 * std::pow(rw2, m)); }, heat);
  }

 private:
  LaserBeam beam_;
  double halfOrder_;  // p / 2
  double peak_;       // q0 (W/m^2)
};

}  // namespace

HOTM_REGISTER(HeatFlux, SuperGaussianLaserFlux, "Super-Gaussian Laser")

}  // namespace hotm
