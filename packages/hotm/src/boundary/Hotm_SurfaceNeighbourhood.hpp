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

// O(n) with a cell grid of cell size d over the cloud. Throws Error(Internal) if the state has no cloud. With
// s.cloudGroup the neighbours are those of the node's joined group (bodies in contact share one surface) instead
// of its body. excluded (one flag per cloud entry, may be null): entries left out of every neighbourhood.
SurfaceNeighbourhood findSurfaceNeighbourhood(const SurfaceState& s, double d, const char* excluded = nullptr);

// The inner surfaces of joined bodies (needs s.cloudGroup; without it, none): cloud entry j is inside the joined
// body when a surface node k of another body of its group lies within d in front of it (x_k - x_j) . n_j > 0,
// facing it (n_j . n_k <= -1e-6) with j in front of k. Two such sheets are closer than the neighbourhood a
// curvature is fitted over: at that scale the gap between them is closed, they are no longer free surface (the
// two drops' facing caps around their contact), and a fit that took both would mix two sheets. One flag per
// cloud entry; an entry's flag is exact when the cloud holds every surface node within d of it (one rank, or
// within cloudRadius - d of an owned node).
std::vector<char> surfaceInterior(const SurfaceState& s, double d);

// For each cloud entry in `entries`: the nearest cloud entry of another body of the same joined group (needs
// s.cloudGroup) within `reach`, not excluded (flags per cloud entry, may be null); -1 where there is none.
std::vector<std::int64_t> nearestOfOtherBody(const SurfaceState& s, const std::vector<std::int64_t>& entries,
                                             double reach, const char* excluded);

}  // namespace hotm
