#pragma once
// Thermal loads: the "Heat Fluxes" list's sublists (laser, convection, radiation, prescribed flux, prescribed
// temperature, volumetric source, ...). A module may do any of three things, each with a default of nothing:
//  - add the heat power flowing into each surface node (W) and its derivative with respect to the node's
//    temperature (W/K), the latter for the Newton linearisation of the implicit thermal step;
//  - add volumetric heat at material points (W per point: power density times the point's volume);
//  - prescribe the temperature of surface nodes (a Dirichlet condition: exact on the faces of the convex hull,
//    where the LME field is the interpolation of the face nodes alone).
#include <Teuchos_Comm.hpp>

#include <cstddef>
#include <limits>

#include "boundary/Hotm_SurfaceState.hpp"
#include "core/Hotm_Registry.hpp"

namespace hotm {

// What volumetric sources see: flat arrays over a rank's material points.
struct PointState {
  std::size_t count = 0;
  const double* position = nullptr;     // 3 per point, current configuration (m)
  const double* volume = nullptr;       // current volume (m^3)
  const double* temperature = nullptr;  // (K) at the start of the step
  double time = 0;                      // simulated time (s): the end of the step
  double stepStart = std::numeric_limits<double>::quiet_NaN();  // start of the step (s); see SurfaceState
};

class HeatFlux {
 public:
  virtual ~HeatFlux() = default;
  virtual void addNodalHeat(const SurfaceState& s, double* heat, double* dHeatdT) const = 0;
  // Heat (W) deposited at each material point.
  virtual void addPointHeat(const PointState& /*p*/, double* /*heat*/) const {}
  // Prescribed temperature (K) of the selected surface nodes; leave the others untouched (NaN = free). Returns
  // whether this module prescribes temperatures at all (so that the solver can skip the constraint machinery).
  virtual bool prescribesTemperature() const { return false; }
  virtual void prescribeTemperature(const SurfaceState& /*s*/, double* /*fixedT*/) const {}
  // Called on every rank together, before the first step and whenever the surface nodes have moved, with the
  // positions of the step's end (s.time): for modules that need the whole surface, such as a laser's shadows.
  virtual void updateGeometry(const SurfaceState& /*s*/, const Teuchos::Comm<int>& /*comm*/) {}
};

template <>
Registry<HeatFlux>& Registry<HeatFlux>::instance();

}  // namespace hotm
