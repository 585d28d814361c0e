#pragma once
// The tangential (surface) gradient of the cloud's temperature at each owned surface node: least squares over
// its surface neighbourhood in the node's tangent plane, T_b - T_a = g_u u + g_v v (+ the quadratic terms
// u^2, u v, v^2 when there are at least 6 neighbours, so that a curved temperature field does not bias g).
#include <vector>

#include "boundary/Hotm_SurfaceNeighbourhood.hpp"
#include "boundary/Hotm_SurfaceState.hpp"

namespace hotm {

// 3 per surface node (K/m), tangent to the surface; zero where fewer than 2 neighbours span the plane. Throws
// Error(Internal) if the state has no cloud temperature.
std::vector<double> surfaceTemperatureGradient(const SurfaceState& s, const SurfaceNeighbourhood& nb);

}  // namespace hotm
