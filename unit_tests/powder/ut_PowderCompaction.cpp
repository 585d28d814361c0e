// DEM compaction to a target packing density: 300 particles (Gaussian 30 +- 5 um, 15-45 um) poured under gravity
// into a 200 x 200 um periodic box stop at 0.40 and at 0.55 in the 100 um layer above the substrate. The density
// is checked independently (Monte Carlo points in the layer, from the written bed), and no two particles overlap
// by more than 1 % of the smaller radius.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "powder/Hotm_BedGenerator.hpp"
#include "powder/Hotm_PowderRandom.hpp"
#include "PowderTestSupport.hpp"

using namespace hotm::powder;
using namespace powder_test;

namespace {

// Fraction of 200,000 random points of the layer [0, t] x box inside some sphere (periodic images in x, y):
// standard error sqrt(phi (1 - phi) / n) ~ 0.0011.
double monteCarloLayerDensity(const ParticleBed& bed, double t) {
  PowderRandom rng(99);
  const double L[2] = {bed.boxUpper[0] - bed.boxLower[0], bed.boxUpper[1] - bed.boxLower[1]};
  // Bin the spheres in x-y cells for speed.
  const int nc = 8;
  std::vector<std::vector<const Sphere*>> cells(nc * nc);
  for (const auto& p : bed.particles)
    for (const auto& s : p.spheres) {
      if (s.center[2] - s.radius > t) continue;
      for (int ix = 0; ix < nc; ++ix)
        for (int iy = 0; iy < nc; ++iy) {
          // cell centre, minimum image distance to the sphere in x-y, conservative
          const double cx = bed.boxLower[0] + (ix + 0.5) * L[0] / nc, cy = bed.boxLower[1] + (iy + 0.5) * L[1] / nc;
          double dx = s.center[0] - cx, dy = s.center[1] - cy;
          dx -= L[0] * std::round(dx / L[0]), dy -= L[1] * std::round(dy / L[1]);
          if (std::abs(dx) < s.radius + 0.5 * L[0] / nc && std::abs(dy) < s.radius + 0.5 * L[1] / nc)
            cells[ix * nc + iy].push_back(&s);
        }
    }
  const int n = 200000;
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    const double x = bed.boxLower[0] + rng.uniform() * L[0], y = bed.boxLower[1] + rng.uniform() * L[1];
    const double z = bed.substrateTop + rng.uniform() * t;
    const int ix = std::min(nc - 1, int((x - bed.boxLower[0]) / L[0] * nc)), iy = std::min(nc - 1, int((y - bed.boxLower[1]) / L[1] * nc));
    for (const Sphere* s : cells[ix * nc + iy]) {
      double dx = x - s->center[0], dy = y - s->center[1];
      dx -= L[0] * std::round(dx / L[0]), dy -= L[1] * std::round(dy / L[1]);
      const double dz = z - s->center[2];
      if (dx * dx + dy * dy + dz * dz < s->radius * s->radius) { ++inside; break; }
    }
  }
  return double(inside) / n;
}

double maxOverlapPeriodic(const ParticleBed& bed) {
  double worst = 0;
  const double L[2] = {bed.boxUpper[0] - bed.boxLower[0], bed.boxUpper[1] - bed.boxLower[1]};
  for (std::size_t a = 0; a < bed.particles.size(); ++a)
    for (std::size_t b = a + 1; b < bed.particles.size(); ++b)
      for (const Sphere& s : bed.particles[a].spheres)
        for (const Sphere& u : bed.particles[b].spheres) {
          double dx = u.center[0] - s.center[0], dy = u.center[1] - s.center[1];
          dx -= L[0] * std::round(dx / L[0]), dy -= L[1] * std::round(dy / L[1]);
          const double d = std::sqrt(dx * dx + dy * dy + std::pow(u.center[2] - s.center[2], 2));
          worst = std::max(worst, (s.radius + u.radius - d) / std::min(s.radius, u.radius));
        }
  return worst;
}

void compactTo(double target) {
  auto g = baseGenerator(300, 7);
  g.set("Sides", std::string("Periodic"));
  auto& c = g.sublist("Compaction");
  c.set("Enabled", true);
  c.set("Young's Modulus", 1e8);
  c.set("Target Packing Density", target);
  c.set("Layer Thickness", 1e-4);
  GenerationReport rep;
  const ParticleBed bed = generateBed(g, context(), &rep, nullptr);
  const double mc = monteCarloLayerDensity(bed, 1e-4);
  const double overlap = maxOverlapPeriodic(bed);
  std::printf("[ measured ] target %.2f: %s after %lld steps (%.3f core-s): packing %.4f (Monte Carlo %.4f), largest "
              "overlap %.4f%% of the smaller radius\n", target, stopReasonText(rep.compaction.reason),
              (long long)rep.compaction.steps, rep.compaction.cpuSeconds, rep.compaction.density, mc, 100 * overlap);
  EXPECT_EQ(rep.compaction.reason, StopReason::Target);
  EXPECT_NEAR(rep.compaction.density, target, 0.01);
  EXPECT_NEAR(mc, target, 0.01);
  EXPECT_LT(overlap, 0.01);
}

}  // namespace

TEST(PowderCompaction, ReachesPackingDensity040) { compactTo(0.40); }
TEST(PowderCompaction, ReachesPackingDensity055) { compactTo(0.55); }

TEST(PowderCompaction, MonodisperseBedPouredToRestPacksAsRandomPacking) {
  // Near-monodisperse (30 +- 0.3 um, 29-31 um) frictionless spheres poured under gravity and left to come to rest:
  // the packing density in the layer of 3 diameters above the floor lies in 0.55-0.64 (random loose to random
  // close packing of monodisperse spheres, verification_formulas.md sec. 5 and 7.7; the floor's ordering effect
  // stays within it over 3 diameters).
  auto g = baseGenerator(300, 8);
  g.set("Sides", std::string("Periodic"));
  auto& s = g.sublist("Size Distribution");
  s.set("Standard Deviation", 0.3e-6);
  s.set("Minimum Diameter", 29e-6);
  s.set("Maximum Diameter", 31e-6);
  auto& c = g.sublist("Compaction");
  c.set("Enabled", true);
  c.set("Layer Thickness", 90e-6);
  c.set("Background Damping", 200.0);  // settles sooner; at rest the drag is gone
  GenerationReport rep;
  const ParticleBed bed = generateBed(g, context(), &rep, nullptr);
  const double overlap = maxOverlapPeriodic(bed);
  std::printf("[ measured ] monodisperse poured bed: %s after %lld steps (%.3f core-s): packing %.4f in 90 um, largest "
              "overlap %.4f%%\n", stopReasonText(rep.compaction.reason), (long long)rep.compaction.steps,
              rep.compaction.cpuSeconds, rep.compaction.density, 100 * overlap);
  EXPECT_EQ(rep.compaction.reason, StopReason::Rest);
  EXPECT_GE(rep.compaction.density, 0.55);
  EXPECT_LE(rep.compaction.density, 0.64);
  EXPECT_LT(overlap, 0.01);
}

TEST(PowderCompaction, ClumpsAndHollowSpheresWithFrictionCompact) {
  // 40 % chain clumps, 20 % hollow spheres, friction 0.3, walls: compaction to 0.45 in a 60 um layer keeps every
  // pair within 1 % overlap, every particle inside the walls and above the floor within 1 % of its radius.
  auto g = baseGenerator(200, 9, 6e-4);
  auto& sh = g.sublist("Shapes");
  sh.set("Clump Fraction", 0.4);
  sh.set("Hollow Fraction", 0.2);
  auto& c = g.sublist("Compaction");
  c.set("Enabled", true);
  c.set("Friction Coefficient", 0.3);
  c.set("Target Packing Density", 0.45);
  c.set("Layer Thickness", 60e-6);
  GenerationReport rep;
  const ParticleBed bed = generateBed(g, context(), &rep, nullptr);
  double overlap = 0, below = 0, outside = 0;
  for (std::size_t a = 0; a < bed.particles.size(); ++a) {
    for (const Sphere& s : bed.particles[a].spheres) {
      below = std::max(below, (bed.substrateTop - (s.center[2] - s.radius)) / s.radius);
      for (int k = 0; k < 2; ++k)
        outside = std::max({outside, (bed.boxLower[k] - (s.center[k] - s.radius)) / s.radius,
                            (s.center[k] + s.radius - bed.boxUpper[k]) / s.radius});
    }
    for (std::size_t b = a + 1; b < bed.particles.size(); ++b)
      for (const Sphere& s : bed.particles[a].spheres)
        for (const Sphere& u : bed.particles[b].spheres) {
          const double d = std::sqrt(std::pow(u.center[0] - s.center[0], 2) + std::pow(u.center[1] - s.center[1], 2) +
                                     std::pow(u.center[2] - s.center[2], 2));
          overlap = std::max(overlap, (s.radius + u.radius - d) / std::min(s.radius, u.radius));
        }
  }
  std::printf("[ measured ] clumps + hollow + friction: %s after %lld steps (%.3f core-s): packing %.4f; overlap %.4f%%, "
              "floor %.4f%%, walls %.4f%% of the radius\n", stopReasonText(rep.compaction.reason),
              (long long)rep.compaction.steps, rep.compaction.cpuSeconds, rep.compaction.density, 100 * overlap,
              100 * below, 100 * outside);
  EXPECT_EQ(rep.compaction.reason, StopReason::Target);
  EXPECT_NEAR(rep.compaction.density, 0.45, 0.01);
  EXPECT_LT(overlap, 0.01);
  EXPECT_LT(below, 0.01);
  EXPECT_LT(outside, 0.01);
}
