#pragma once
// Tractions: the "Tractions" list's sublists (surface tension, recoil pressure, pressure, ...). Each adds nodal
// forces (N) on the surface nodes.
#include <Teuchos_Comm.hpp>

#include <limits>

#include "boundary/Hotm_SurfaceState.hpp"
#include "core/Hotm_Registry.hpp"

namespace hotm {

class Traction {
 public:
  virtual ~Traction() = default;
  // Adds this traction's force on each surface node to force[3*i .. 3*i+2] (N).
  virtual void addNodalForces(const SurfaceState& s, double* force) const = 0;
  // The largest stable explicit step (s) this traction allows on these surface nodes (the capillary step of
  // surface tension); +infinity when it sets none. Local to the rank: the caller takes the minimum over ranks.
  virtual double stableStep(const SurfaceState& s) const { return std::numeric_limits<double>::infinity(); }
  // Collective, once before the first step: checks against the discretization (a neighbourhood smaller than
  // the node spacing); throws InputError on every rank alike.
  virtual void checkGeometry(const SurfaceState& s, const Teuchos::Comm<int>& comm) {}
};

template <>
Registry<Traction>& Registry<Traction>::instance();

}  // namespace hotm
