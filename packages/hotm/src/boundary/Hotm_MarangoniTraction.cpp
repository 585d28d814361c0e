// Traction Type "Marangoni": the thermocapillary shear stress on the liquid surface, t = grad_s sigma =
// dsigma/dT grad_s T (tangential: it pulls the surface towards higher surface tension), integrated at the nodes:
// f_a = f_l,a A_a dsigma/dT(T_a) grad_s T_a, with grad_s T the least-squares tangential gradient of the nodal
// temperatures over the surface neighbourhood (boundary/Hotm_SurfaceGradient) and f_l,a the node's liquid fraction.
// The paper lists it as missing (sec. 6). Its normal counterpart is the "Surface Tension" traction (list both).
#include <Teuchos_CommHelpers.hpp>

#include <cstdio>
#include <string>

#include "boundary/Hotm_SurfaceGradient.hpp"
#include "boundary/Hotm_SurfaceNeighbourhood.hpp"
#include "boundary/Hotm_SurfaceTensionLaw.hpp"
#include "boundary/Hotm_Traction.hpp"

namespace hotm {
namespace {

std::string g4(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

class MarangoniTraction : public Traction {
 public:
  static ParameterSchema schema() {
    ParameterSchema s("Thermocapillary (Marangoni) shear on the liquid surface: f_a = f_l A_a dsigma/dT grad_s T, the "
                      "surface gradient of T fitted over the surface nodes within the Gradient Neighbourhood. Needs "
                      "Mechanics; docs/free_surface.md.");
    SurfaceTensionLaw::addSchema(s);
    s.addDouble("Gradient Neighbourhood", "Radius d of the surface neighbourhood the temperature gradient is fitted "
                "over (at least the surface node spacing; about twice it).", "m").isRequired().positive();
    return s;
  }
  MarangoniTraction(const Teuchos::ParameterList& p, const InputContext& ctx)
      : law_(p, ctx), d_(p.get<double>("Gradient Neighbourhood")), ctx_(ctx) {}

  void checkGeometry(const SurfaceState& s, const Teuchos::Comm<int>& comm) override {
    if (d_ > s.cloudRadius)
      throw InputError(ctx_, "Gradient Neighbourhood",
                       g4(d_) + " m is larger than the ghost layer radius (" + g4(s.cloudRadius) +
                           " m) within which a rank sees the other ranks' surface nodes",
                       "at most " + g4(s.cloudRadius) + " m (about twice the node spacing is best)");
    const SurfaceNeighbourhood nb = findSurfaceNeighbourhood(s, d_);
    long long few = 0, gfew = 0;
    for (std::size_t i = 0; i < s.count; ++i) few += nb.offsets[i + 1] - nb.offsets[i] < 2 ? 1 : 0;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, few, Teuchos::outArg(gfew));
    if (gfew > 0)
      throw InputError(ctx_, "Gradient Neighbourhood",
                       std::to_string(gfew) + " surface nodes have fewer than 2 surface neighbours within " +
                           g4(d_) + " m (smaller than the node spacing)",
                       "a larger neighbourhood, about twice the surface node spacing");
  }

  void addNodalForces(const SurfaceState& s, double* force) const override {
    if (s.count == 0) return;
    if (!s.temperature || !s.liquidFraction)
      throw Error(ExitCode::Internal, "the Marangoni traction was called without temperatures or liquid fractions");
    const std::vector<double> g = surfaceTemperatureGradient(s, findSurfaceNeighbourhood(s, d_));
    for (std::size_t i = 0; i < s.count; ++i) {
      const double fl = s.liquidFraction[i];
      if (!(fl > 0)) continue;
      const double c = fl * s.area[i] * law_.derivative(s.temperature[i]);
      for (int q = 0; q < 3; ++q) force[3 * i + q] += c * g[3 * i + q];
    }
  }

 private:
  SurfaceTensionLaw law_;
  double d_;
  InputContext ctx_;
};

}  // namespace

HOTM_REGISTER(Traction, MarangoniTraction, "Marangoni")

}  // namespace hotm
