#pragma once
// The contact line of bodies joined by contact (docs/contact.md, "one free surface"). Where two drops have
// seized each other, their facing sheets around the contact are inside the joined body (surfaceInterior) and
// carry no surface tension. The free surface of each body then ends at a rim, and the energy sigma A_free of the
// joined body has two terms the nodal -sigma K b of the free nodes does not give:
//  - the rim pull: -sigma d(A_free)/dx_a = -sigma dA/dx_a + sigma d(A_inner)/dx_a; the first term is the free
//    node's -sigma K_a b_a, the second sigma sum over the inner triangles t at a of dA_t/dx_a (a triangle with
//    an inner vertex is inner): the free surface pulls its own edge away from the inner sheet, with sigma per
//    unit length of the rim;
//  - the bridge: between the rims of the two bodies the joined body's surface is the neck, a band the mesh does
//    not resolve; its area is about the rim length times the distance between the rims, so each rim node is pulled
//    towards the nearest rim node of the other body with sigma times its share of the rim length.
// Together they are the classical force on the neck: sigma along each free surface's tangent at the junction,
// whose axial parts cancel between the two bodies and whose radial parts open the neck (2 sigma per unit length
// for a neck much smaller than the drops).
#include <vector>

#include "boundary/Hotm_SurfaceState.hpp"

namespace hotm {

struct ContactLineStats {
  long long rimNodes = 0, bridged = 0;  // owned free nodes on a rim; those with a partner rim node found
};

// inner: surfaceInterior's flags (one per cloud entry); coef[i]: f_l sigma (N/m) of owned surface node i; the
// partner rim node is searched within `reach` (m). Adds to force (3 per owned surface node).
ContactLineStats addContactLineForces(const SurfaceState& s, const std::vector<char>& inner, const double* coef,
                                      double reach, double* force);

}  // namespace hotm
