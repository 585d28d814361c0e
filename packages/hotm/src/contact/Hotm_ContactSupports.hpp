#pragma once
// Body-aware supports: the OTM seizing contact of the paper's sec. 3.2 (eqs. 27-31; docs/contact.md).
//
// A material point's support holds the nodes of its own body and, within the same cut-off radius, the nodes of
// the bodies it has seized. A point p seizes body B when some node a of B in its radius approaches it (eq. 28) or
// is at rest relative to it:
//     (v_a - v_p) . (x_p - x_a) >= 0
// (the paper's strict inequality would leave bodies that touch at rest apart for ever: a powder bed resting on its
// substrate before the laser arrives, every run without mechanics, where all velocities are zero),
// and some node of B in the radius lies within the contact distance delta = "Contact Distance" x h_p of a node of
// p's own body in the radius (the two meshes touch there: without it a point would seize a body a whole support
// radius, 2.8 h, away, and the bodies would stick that far apart), and keeps B from then on (seizing). The capture is recorded per point and body, not per point and node: once
// p touches B it takes every node of B within its radius, so its support is the plain radius search over its own
// body and the bodies it touched (a support holding only the approaching half of B's nearby nodes would be
// lopsided; in a head-on approach all of them approach anyway). The point velocity v_p is the mean of its own
// body's support velocities weighted by exp(-beta |x_p - x_a|^2) (the LME weight without the multiplier: only
// the sign of eq. 28 is needed).
//
// Bodies are given as contact groups: bodies welded together ("Welded Body Pairs", or "Contact" = "Welded")
// share a group and see each other's nodes as their own.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "discretization/Hotm_NeighborSearch.hpp"

namespace hotm {

// Bodies one point can seize (the point field "contact_bodies" has this many components; -1 marks a free slot).
inline constexpr int kContactSlots = 4;

struct ContactSupportInput {
  const int* pointGroup = nullptr;      // contact group of each query point
  const int* nodeGroup = nullptr;       // contact group of each node (indexed as the search's nodes)
  const double* nodeVelocity = nullptr; // 3 per node (m/s); null: nothing approaches
  double* slots = nullptr;              // kContactSlots per point: seized groups, -1 free (in/out)
  bool capture = true;                  // false: keep the slots as they are (restart replay, support retries)
  double contactDistance = 0.5;         // delta / h (-); infinity: eq. 28 within the radius alone
};

struct ContactSupportStats {
  long long foreignEntries = 0;  // support entries of another group after filtering
  long long captures = 0;        // (point, group) pairs seized in this call
  long long overflow = 0;        // seizures refused because the point's slots were full
};

// Filters the rows of `lists` in place (queries: coords 3 per point, spacing h per point for the weights, beta =
// gamma / h^2; nodes: 3 per node, the same indexing as `lists`). Entries keep their order.
ContactSupportStats filterContactSupports(const ContactSupportInput& in, const double* points, const double* spacing,
                                          double gamma, const double* nodes, NeighborLists& lists);

// Contact groups from the welded pairs (flat list b0 b1 b0' b1' ...): group of body b = the smallest body id
// welded to it (union-find). welded = true: every body in group 0. Throws std::invalid_argument with the
// problem when a pair names a body outside 0..numBodies-1, is odd in length or pairs a body with itself.
std::vector<int> contactGroups(int numBodies, const std::vector<long long>& weldedPairs, bool weldedAll);

}  // namespace hotm
