// Random insertion: the separating axis test on known box pairs, no overlap among inserted clumps, hollow spheres
// and spheres (checked pair by pair here), the packing-density formula, and the same seed giving the same bed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "powder/Hotm_BedGenerator.hpp"
#include "powder/Hotm_PackingDensity.hpp"
#include "powder/Hotm_ParticleCsv.hpp"
#include "powder/Hotm_RandomInsertion.hpp"
#include "PowderTestSupport.hpp"

using namespace hotm::powder;
using namespace powder_test;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::array<double, 4> aboutAxis(double angle, double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z), s = std::sin(angle / 2) / n;
  return {std::cos(angle / 2), x * s, y * s, z * s};
}

// Largest overlap between spheres of different particles over the smaller radius, all pairs.
double maxOverlapRatio(const ParticleBed& bed) {
  double worst = 0;
  for (std::size_t a = 0; a < bed.particles.size(); ++a)
    for (std::size_t b = a + 1; b < bed.particles.size(); ++b)
      for (const Sphere& s : bed.particles[a].spheres)
        for (const Sphere& t : bed.particles[b].spheres) {
          const double d = std::sqrt(std::pow(s.center[0] - t.center[0], 2) + std::pow(s.center[1] - t.center[1], 2) +
                                     std::pow(s.center[2] - t.center[2], 2));
          worst = std::max(worst, (s.radius + t.radius - d) / std::min(s.radius, t.radius));
        }
  return worst;
}

std::string csvText(const ParticleBed& bed) {
  const std::string path = "/tmp/hotm_ut_bed_" + std::to_string(::getpid()) + ".csv";
  writeParticleCsv(path, bed);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::remove(path.c_str());
  return ss.str();
}

}  // namespace

TEST(PowderInsertion, SeparatingAxisTest) {
  const std::array<double, 4> id{1, 0, 0, 0};
  const std::array<double, 3> h{0.5, 0.5, 0.5};
  EXPECT_TRUE(obbOverlap({0, 0, 0}, id, h, {0.99, 0, 0}, id, h));
  EXPECT_FALSE(obbOverlap({0, 0, 0}, id, h, {1.01, 0, 0}, id, h));
  // Rotated 45 deg about z, B reaches sqrt(2)/2 along x.
  const auto q45 = aboutAxis(kPi / 4, 0, 0, 1);
  EXPECT_TRUE(obbOverlap({0, 0, 0}, id, h, {1.19, 0, 0}, q45, h));
  EXPECT_FALSE(obbOverlap({0, 0, 0}, id, h, {1.22, 0, 0}, q45, h));
  // Edge against edge: A turned 45 deg about x (its +y edge runs along x at y = 0.707), B 45 deg about z (its -y
  // edge runs along z at y = -0.707), apart along y, which is no face normal of either: only the cross-product
  // axis x cross z separates them (1.45 > 1.414); at 1.38 the two edges interpenetrate where they cross.
  const auto qx = aboutAxis(kPi / 4, 1, 0, 0);
  EXPECT_FALSE(obbOverlap({0, 0, 0}, qx, h, {0, 1.45, 0}, q45, h));
  EXPECT_TRUE(obbOverlap({0, 0, 0}, qx, h, {0, 1.38, 0}, q45, h));
  // Long thin boxes crossing like an X, apart in z by more or less than their thickness.
  const std::array<double, 3> thin{2.0, 0.05, 0.05};
  EXPECT_FALSE(obbOverlap({0, 0, 0}, id, thin, {0, 0, 0.12}, aboutAxis(kPi / 2, 0, 0, 1), thin));
  EXPECT_TRUE(obbOverlap({0, 0, 0}, id, thin, {0, 0, 0.08}, aboutAxis(kPi / 2, 0, 0, 1), thin));
}

TEST(PowderInsertion, ClumpsHollowAndSpheresDoNotOverlap) {
  auto g = baseGenerator(250, 21, 1e-3);
  auto& sh = g.sublist("Shapes");
  sh.set("Clump Fraction", 0.4);
  sh.set("Hollow Fraction", 0.2);
  sh.set("Clump Spheres", 3);
  sh.set("Clump Aspect Ratio", 2.0);
  GenerationReport rep;
  const ParticleBed bed = generateBed(g, context(), &rep, nullptr);
  int clumps = 0, hollow = 0;
  for (const auto& p : bed.particles) {
    clumps += p.spheres.size() > 1;
    hollow += p.spheres[0].innerRadius > 0;
    for (const auto& s : p.spheres)
      for (int k = 0; k < 3; ++k) {  // inside the box (walls)
        EXPECT_GE(s.center[k] - s.radius, bed.boxLower[k] - 1e-15);
        EXPECT_LE(s.center[k] + s.radius, bed.boxUpper[k] + 1e-15);
      }
  }
  std::printf("[ measured ] inserted 250: %d clumps, %d hollow; %lld attempts, %lld OBB tests, %lld sphere tests\n",
              clumps, hollow, (long long)rep.insertionAttempts, (long long)rep.obbTests, (long long)rep.sphereTests);
  EXPECT_GT(clumps, 70);
  EXPECT_GT(hollow, 30);
  EXPECT_GT(rep.obbTests, 0);
  EXPECT_LE(maxOverlapRatio(bed), 0.0);
}

TEST(PowderInsertion, PeriodicInsertionHasNoOverlapAcrossTheSides) {
  auto g = baseGenerator(300, 22, 1e-3);
  g.set("Sides", std::string("Periodic"));
  g.sublist("Shapes").set("Clump Fraction", 0.3);
  const ParticleBed bed = generateBed(g, context(), nullptr, nullptr);
  // Compare every pair with its nearest periodic image.
  double worst = 0;
  const double L[2] = {bed.boxUpper[0] - bed.boxLower[0], bed.boxUpper[1] - bed.boxLower[1]};
  for (std::size_t a = 0; a < bed.particles.size(); ++a)
    for (std::size_t b = a + 1; b < bed.particles.size(); ++b)
      for (const Sphere& s : bed.particles[a].spheres)
        for (const Sphere& t : bed.particles[b].spheres) {
          double dx = t.center[0] - s.center[0], dy = t.center[1] - s.center[1];
          dx -= L[0] * std::round(dx / L[0]), dy -= L[1] * std::round(dy / L[1]);
          const double d = std::sqrt(dx * dx + dy * dy + std::pow(t.center[2] - s.center[2], 2));
          worst = std::max(worst, s.radius + t.radius - d);
        }
  EXPECT_LE(worst, 0.0);
}

TEST(PowderInsertion, SameSeedSameBed) {
  auto g = baseGenerator(120, 5);
  g.sublist("Shapes").set("Clump Fraction", 0.3);
  g.sublist("Compaction").set("Enabled", true);
  g.sublist("Compaction").set("Maximum Steps", 3000);
  const std::string a = csvText(generateBed(g, context(), nullptr, nullptr));
  const std::string b = csvText(generateBed(g, context(), nullptr, nullptr));
  EXPECT_EQ(a, b);
  g.set("Seed", 6);
  EXPECT_NE(a, csvText(generateBed(g, context(), nullptr, nullptr)));
}

TEST(PowderInsertion, SlabVolumeAndCsvRoundTrip) {
  const double r = 2.0, full = 4.0 / 3.0 * kPi * 8.0;
  EXPECT_NEAR(sphereSlabVolume(0, r, -5, 5), full, 1e-12);
  EXPECT_NEAR(sphereSlabVolume(0, r, 0, 5), 0.5 * full, 1e-12);
  EXPECT_NEAR(sphereSlabVolume(0, r, 1, 5), kPi * 1 * 1 * (3 * r - 1) / 3, 1e-12);  // cap of height 1
  ParticleBed bed = generateBed(baseGenerator(50, 3), context(), nullptr, nullptr);
  const std::string path = "/tmp/hotm_ut_rt_" + std::to_string(::getpid()) + ".csv";
  writeParticleCsv(path, bed);
  const ParticleBed back = readParticleCsv(path);
  std::remove(path.c_str());
  ASSERT_EQ(back.particles.size(), bed.particles.size());
  for (std::size_t i = 0; i < bed.particles.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(back.particles[i].spheres[0].center[k], bed.particles[i].spheres[0].center[k]);
}
