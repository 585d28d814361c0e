#pragma once
// The surface neighbourhood of each owned surface node (paper sec. 3.5): the surface nodes of its body within a
// distance d, S_a = {x_b in Gamma : |x_b - x_a| <= d}, taken from the rank's surface cloud (owned and ghost
// surface nodes, SurfaceState). Nodes whose normal faces away from the node's or is perpendicular to it
// (n_a . n_b <= 1e-6: the far side of a thin wall or of a neck, a face around a box corner) are left out, so that
// a fit never mixes two sheets of the surface and rounding never decides.
#include <cstdint>
#include <vector>

#include "boundary/Hotm_SurfaceState.hpp"

namespace hotm {

struct SurfaceNeighbourhood {
  // Neighbours of surface node i (cloud indices, the node itself excluded): entries [offsets[i], offsets[i+1]).
  std::vector<std::int64_t> offsets, cloud;
};

// O(n) with a cell grid of cell size d over the cloud. Throws Error(Internal) if the state has no cloud.
SurfaceNeighbourhood findSurfaceNeighbourhood(const SurfaceState& s, double d);

}  // namespace hotm
