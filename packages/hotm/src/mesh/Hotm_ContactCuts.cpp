#include "core/Hotm_Format.hpp"
#include "mesh/Hotm_ContactCuts.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hotm {
namespace {

std::string num(double v) { return formatNumber(v, 6); }

struct FlatSphere {
  std::size_t particle, sphere;
  const powder::Sphere* s;
};

double capVolume(double r, double h) { return M_PI * h * h * (3 * r - h) / 3.0; }

// The tool cylinder is a little wider than the sphere so that its wall never touches the sphere.
constexpr double kToolWidening = 1.05;

}  // namespace

ContactCuts findContactCuts(const powder::ParticleBed& bed, const ContactSettings& st) {
  ContactCuts out;
  out.cuts.resize(bed.particles.size());
  std::vector<FlatSphere> all;
  for (std::size_t p = 0; p < bed.particles.size(); ++p)
    for (std::size_t k = 0; k < bed.particles[p].spheres.size(); ++k) all.push_back({p, k, &bed.particles[p].spheres[k]});
  auto name = [&](const FlatSphere& f) {
    return "particle " + std::to_string(bed.particles[f.particle].id) + " (sphere " + std::to_string(f.sphere) + ")";
  };
  // Places the cap plane at `dist` from the centre (along the unit `n` towards the contact); returns the cut.
  auto cap = [&](const FlatSphere& f, double dist, const std::array<double, 3>& n, const std::string& other) {
    const powder::Sphere& s = *f.s;
    dist = std::min(dist, s.radius * (1.0 - st.minCapFraction));
    if (!(dist > s.innerRadius))
      throw ContactError(name(f) + ": the contact cut towards " + other + " lies " + num(dist) + " m from its centre" +
                             (s.innerRadius > 0 ? ", inside its void (inner radius " + num(s.innerRadius) + " m)"
                                                : ", beyond it"),
                         "contacts that cut a cap off a sphere and leave any void intact: a smaller 'Contact Gap' or "
                         "less overlap");
    ParticleCut c;
    for (int k = 0; k < 3; ++k) c.point[k] = s.center[k] + dist * n[k], c.normal[k] = n[k];
    c.radius = kToolWidening * s.radius;
    c.length = 2.0 * s.radius;
    out.cuts[f.particle].push_back(c);
    out.capVolume += capVolume(s.radius, s.radius - dist);
  };

  // Sweep along x: pairs whose x ranges (widened by the gap) overlap.
  std::sort(all.begin(), all.end(), [](const FlatSphere& a, const FlatSphere& b) {
    return a.s->center[0] - a.s->radius < b.s->center[0] - b.s->radius;
  });
  for (std::size_t i = 0; i < all.size(); ++i) {
    const powder::Sphere& a = *all[i].s;
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      const powder::Sphere& b = *all[j].s;
      if (b.center[0] - b.radius > a.center[0] + a.radius + st.gap) break;
      if (all[i].particle == all[j].particle) continue;
      std::array<double, 3> n;
      double d2 = 0;
      for (int k = 0; k < 3; ++k) n[k] = b.center[k] - a.center[k], d2 += n[k] * n[k];
      const double d = std::sqrt(d2), s = d - a.radius - b.radius;
      if (s >= st.gap) continue;
      const double rMin = std::min(a.radius, b.radius);
      if (-s > st.maxOverlap * rMin || d == 0)
        throw ContactError(name(all[i]) + " and " + name(all[j]) + " overlap by " + num(-s) + " m, " +
                               num(-s / rMin * 100) + "% of the smaller radius",
                           "overlaps of at most 'Maximum Overlap' = " + num(st.maxOverlap) +
                               " of the smaller radius (a compacted bed overlaps by less than 0.01)");
      for (auto& c : n) c /= d;
      // The split plane: the middle of the gap, or the radical plane of overlapping spheres (continuous at s = 0).
      const double m = s >= 0 ? a.radius + 0.5 * s : (d2 + a.radius * a.radius - b.radius * b.radius) / (2 * d);
      cap(all[i], m - 0.5 * st.gap, n, name(all[j]));
      cap(all[j], d - m - 0.5 * st.gap, {-n[0], -n[1], -n[2]}, name(all[i]));
      ++out.pairCuts;
    }
  }
  if (st.substrate) {
    for (const auto& f : all) {
      const powder::Sphere& s = *f.s;
      // Only spheres above the substrate's footprint can touch its top.
      const double dx = std::max({st.substrateLower[0] - s.center[0], 0.0, s.center[0] - st.substrateUpper[0]});
      const double dy = std::max({st.substrateLower[1] - s.center[1], 0.0, s.center[1] - st.substrateUpper[1]});
      if (dx * dx + dy * dy >= s.radius * s.radius) continue;
      const double gap = s.center[2] - s.radius - st.substrateTop;
      if (gap >= st.gap) continue;
      if (-gap > st.maxOverlap * s.radius)
        throw ContactError(name(f) + " reaches " + num(-gap) + " m below the substrate top z = " + num(st.substrateTop) +
                               " m (its centre is at z = " + num(s.center[2]) + " m, radius " + num(s.radius) + " m)",
                           "particles above the substrate top, sunk in by at most 'Maximum Overlap' = " +
                               num(st.maxOverlap) + " of their radius");
      cap(f, s.center[2] - (st.substrateTop + st.gap), {0, 0, -1}, "the substrate");
      ++out.substrateCuts;
    }
  }
  return out;
}

}  // namespace hotm
