#include "contact/Hotm_ContactSupports.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace hotm {

namespace {

bool seized(const double* slot, int g) {
  for (int k = 0; k < kContactSlots; ++k)
    if (slot[k] == double(g)) return true;
  return false;
}

}  // namespace

ContactSupportStats filterContactSupports(const ContactSupportInput& in, const double* points, const double* spacing,
                                          double gamma, const double* nodes, NeighborLists& lists) {
  ContactSupportStats st;
  const std::size_t nq = lists.numQueries();
  std::int64_t out = 0;  // write position: rows shrink in place, the read position is always ahead
  std::int64_t begin = lists.offsets[0];
  for (std::size_t q = 0; q < nq; ++q) {
    const std::int64_t end = lists.offsets[q + 1];
    const int own = in.pointGroup[q];
    double* slot = in.slots + kContactSlots * q;
    bool foreign = false;
    for (std::int64_t e = begin; e < end && !foreign; ++e) foreign = in.nodeGroup[lists.indices[e]] != own;
    if (foreign && in.capture && in.nodeVelocity) {
      // v_p: LME-weight mean of the own group's nodal velocities.
      const double* xp = points + 3 * q;
      const double beta = gamma / (spacing[q] * spacing[q]);
      double vp[3] = {0, 0, 0}, wsum = 0;
      for (std::int64_t e = begin; e < end; ++e) {
        const std::int32_t a = lists.indices[e];
        if (in.nodeGroup[a] != own) continue;
        double d2 = 0;
        for (int c = 0; c < 3; ++c) d2 += (xp[c] - nodes[3 * a + c]) * (xp[c] - nodes[3 * a + c]);
        const double w = std::exp(-beta * d2);
        wsum += w;
        for (int c = 0; c < 3; ++c) vp[c] += w * in.nodeVelocity[3 * a + c];
      }
      if (wsum > 0)
        for (double& c : vp) c /= wsum;
      const double delta = in.contactDistance * spacing[q], delta2 = delta * delta;
      const bool anyDistance = !(delta < std::numeric_limits<double>::max());
      for (std::int64_t e = begin; e < end; ++e) {
        const std::int32_t a = lists.indices[e];
        const int g = in.nodeGroup[a];
        if (g == own || seized(slot, g)) continue;
        double s = 0;  // eq. 28
        for (int c = 0; c < 3; ++c) s += (in.nodeVelocity[3 * a + c] - vp[c]) * (xp[c] - nodes[3 * a + c]);
        if (!(s >= 0)) continue;  // approaching, or at rest relative to p (see the header)
        bool touching = anyDistance;  // node a within delta of a node of p's own body in the radius
        for (std::int64_t f = begin; f < end && !touching; ++f) {
          const std::int32_t b = lists.indices[f];
          if (in.nodeGroup[b] != own) continue;
          double d2 = 0;
          for (int c = 0; c < 3; ++c) d2 += (nodes[3 * a + c] - nodes[3 * b + c]) * (nodes[3 * a + c] - nodes[3 * b + c]);
          touching = d2 < delta2;
        }
        if (!touching) continue;
        int k = 0;
        while (k < kContactSlots && slot[k] >= 0) ++k;
        if (k == kContactSlots) {
          ++st.overflow;
          continue;
        }
        slot[k] = double(g);
        ++st.captures;
      }
    }
    lists.offsets[q] = out;
    for (std::int64_t e = begin; e < end; ++e) {
      const std::int32_t a = lists.indices[e];
      const int g = in.nodeGroup[a];
      if (g != own) {
        if (!seized(slot, g)) continue;
        ++st.foreignEntries;
      }
      lists.indices[out++] = a;
    }
    begin = end;
  }
  lists.offsets[nq] = out;
  lists.indices.resize(static_cast<std::size_t>(out));
  return st;
}

std::vector<int> contactGroups(int numBodies, const std::vector<long long>& pairs, bool weldedAll) {
  std::vector<int> parent(static_cast<std::size_t>(std::max(numBodies, 0)));
  if (weldedAll) {
    std::fill(parent.begin(), parent.end(), 0);
    return parent;
  }
  std::iota(parent.begin(), parent.end(), 0);
  if (pairs.size() % 2 != 0)
    throw std::invalid_argument("has " + std::to_string(pairs.size()) + " entries, not a list of pairs");
  const auto find = [&](int b) {
    while (parent[b] != b) b = parent[b] = parent[parent[b]];
    return b;
  };
  for (std::size_t i = 0; i < pairs.size(); i += 2) {
    for (std::size_t j = i; j < i + 2; ++j)
      if (pairs[j] < 0 || pairs[j] >= numBodies)
        throw std::invalid_argument("pair " + std::to_string(i / 2 + 1) + " names body " + std::to_string(pairs[j]) +
                                    ", but the mesh has " + std::to_string(numBodies) + " bodies (0.." +
                                    std::to_string(numBodies - 1) + ")");
    if (pairs[i] == pairs[i + 1])
      throw std::invalid_argument("pair " + std::to_string(i / 2 + 1) + " pairs body " + std::to_string(pairs[i]) +
                                  " with itself");
    const int a = find(static_cast<int>(pairs[i])), b = find(static_cast<int>(pairs[i + 1]));
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  for (int b = 0; b < numBodies; ++b) parent[b] = find(b);
  return parent;
}

}  // namespace hotm
