#pragma once
// The current surface geometry from the boundary triangles (the mesh's, kept as Lagrangian surface connectivity):
// each owned surface node's area vector b_a = sum over its triangles of (x1 - x0) x (x2 - x0) / 6 (a third of
// area * outward normal), its tributary area a third of the triangles' areas, its normal b_a / |b_a|, all at the
// current node positions. Unlike the incremental Nanson transform of eq. 58 this closes the current surface
// exactly (sum_a b_a = 0, sum_a b_a (x) x_a = V I for the polyhedron), so that the corrected gradients' divergence
// theorem and the surface loads see the surface the nodes actually describe (docs/free_surface.md measures both).
#include <vector>

#include "parallel/Hotm_Distribution.hpp"

namespace hotm {

// overlapX: 3 per overlap node, current positions (m). Updates d.surfaceAreaVector, d.surfaceArea and
// d.surfaceNormal of the owned surface nodes all of whose triangles have their vertices on this rank (owned or
// ghost); the others keep their values. Returns how many owned surface nodes were left so (0 normally).
long long updateSurfaceFromTriangles(LocalDiscretization& d, const double* overlapX);

}  // namespace hotm
