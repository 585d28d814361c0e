#pragma once
// The connected components of the meshfree supports: two nodes are connected when one material point's support
// holds both. Separate bodies (two particles before they touch, a particle above the substrate) are separate
// components, and the gradient corrections' operators are block diagonal over them: their null space holds the
// constants (and the linear fields, for the symmetric correction) of each component on its own, so a right-hand
// side must be made consistent per component, not once over all nodes.
#include <initializer_list>
#include <vector>

#include "core/Hotm_Types.hpp"

namespace hotm {

struct LocalDiscretization;
class MeshfreeConnectivity;

struct SupportComponents {
  int count = 0;            // global number of components (the same on every rank)
  std::vector<int> ofNode;  // per overlap node of the connectivity: its component, 0..count-1, numbered by the
                            // largest node global id in it (so the numbering does not depend on the ranks)
};

// Collective. A node no support holds is a component of its own.
SupportComponents supportComponents(const LocalDiscretization& d, const MeshfreeConnectivity& c);

// Removes from each column of b (owned node map) its least-squares part in span{1} (degree 0) or span{1, x, y, z}
// (degree 1) over the owned nodes of each component; X: 3 per overlap node (owned first), the positions.
// Collective. A component too small to span the polynomials loses its part in the span it has.
void removeComponentPolynomials(const LocalDiscretization& d, const SupportComponents& s, const double* X, mv_t& b,
                                int degree);
// The same for several vectors at once (one pass and one reduction for all their columns).
void removeComponentPolynomials(const LocalDiscretization& d, const SupportComponents& s, const double* X,
                                std::initializer_list<mv_t*> vectors, int degree);

}  // namespace hotm
