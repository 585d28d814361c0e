// Defective particles (issue 18, item 2): satellites (small spheres fused onto a particle) and irregular,
// elongated clumps. Their mass properties against a direct integration, the fractions drawn against the requested
// ones (binomial bound), their insertion without overlap, their geometry, and beds of them compacted by DEM (Hertz
// and linear) without overlaps, written with their kinds.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unistd.h>

#include "powder/Hotm_BedGenerator.hpp"
#include "powder/Hotm_BedOutput.hpp"
#include "powder/Hotm_ParticleShape.hpp"
#include "PowderTestSupport.hpp"

using namespace hotm::powder;
using namespace powder_test;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct AxisymmetricMass {
  double volume = 0, centre = 0, axial = 0, transverse = 0;  // m^3, m, m^5 (per unit density)
};

// Direct integration of a union of balls centred on one axis: the cross-section at x is the disc of radius
// rho(x) = max_i sqrt(r_i^2 - (x - c_i)^2), so V = int pi rho^2, I_axis = int pi rho^4 / 2, and about a transverse
// axis through the centre of mass int (pi rho^4 / 4 + pi rho^2 (x - xc)^2) dx. Midpoint rule on 400,000 slices:
// rho^2 is piecewise quadratic with a few kinks, so the error is far below 1e-6.
AxisymmetricMass integrateAxisymmetric(const std::vector<std::array<double, 2>>& balls) {  // {centre, radius}
  double lo = 1e300, hi = -1e300;
  for (const auto& b : balls) lo = std::min(lo, b[0] - b[1]), hi = std::max(hi, b[0] + b[1]);
  const int n = 400000;
  const double h = (hi - lo) / n;
  auto rho2 = [&](double x) {
    double r2 = 0;
    for (const auto& b : balls) r2 = std::max(r2, b[1] * b[1] - (x - b[0]) * (x - b[0]));
    return r2;
  };
  AxisymmetricMass m;
  double first = 0;
  for (int i = 0; i < n; ++i) {
    const double x = lo + (i + 0.5) * h, r2 = rho2(x);
    m.volume += kPi * r2 * h, first += kPi * r2 * x * h, m.axial += 0.5 * kPi * r2 * r2 * h;
  }
  m.centre = first / m.volume;
  for (int i = 0; i < n; ++i) {
    const double x = lo + (i + 0.5) * h, r2 = rho2(x);
    m.transverse += (0.25 * kPi * r2 * r2 + kPi * r2 * (x - m.centre) * (x - m.centre)) * h;
  }
  return m;
}

// The lattice (48^3 midpoint cells over the clump's box, ParticleShape.cpp) against the direct integration. Its
// cells cut by the surface (about A / h^2 of them) each err by at most one cell volume, with signs that behave as
// independent (the lattice is not aligned with the spheres): for a ball of radius R = 18 h the relative standard
// error of the volume is sqrt(4 pi 18^2 / 12) / (4/3 pi 18^3) ~ 8e-4, of a moment of inertia (surface weight R^2
// against the mean 3/5 R^2) 5/3 of that. The asserted 0.5 % and 1 % are six to seven of those standard errors.
void expectMassProperties(const ParticleShape& s, const AxisymmetricMass& exact, const char* what) {
  const double vErr = s.envelopeVolume / exact.volume - 1;
  const double aErr = s.inertia[0] / exact.axial - 1;  // ascending: the axial moment is the smallest (elongated)
  const double t1 = s.inertia[1] / exact.transverse - 1, t2 = s.inertia[2] / exact.transverse - 1;
  std::printf("[ measured ] %s: lattice against direct integration: volume %.2e, axial moment %.2e, transverse "
              "moments %.2e %.2e\n", what, vErr, aErr, t1, t2);
  EXPECT_NEAR(vErr, 0.0, 0.005);
  EXPECT_NEAR(s.solidVolume, s.envelopeVolume, 0.0);
  EXPECT_NEAR(aErr, 0.0, 0.01);
  EXPECT_NEAR(t1, 0.0, 0.01);
  EXPECT_NEAR(t2, 0.0, 0.01);
}

}  // namespace

TEST(PowderDefects, SatelliteMassPropertiesMatchDirectIntegration) {
  // A 30 um sphere with a satellite of 0.3 its radius sunk a quarter of its diameter in, on the z axis.
  const double d = 30e-6, R = d / 2, ratio = 0.3, embed = 0.25, r = ratio * R;
  const ParticleShape s = satelliteClump(d, ratio, embed, {{0, 0, 1}});
  EXPECT_EQ(s.kind, ParticleKind::Satellite);
  ASSERT_EQ(s.spheres.size(), 2u);
  const double dist = R + r * (1 - 2 * embed);
  const AxisymmetricMass exact = integrateAxisymmetric({{0, R}, {dist, r}});
  // The host's centre lies exact.centre from the centre of mass (the body frame's origin).
  const auto& c = s.spheres[0].center;
  EXPECT_NEAR(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / exact.centre, 1.0, 0.02);
  const auto& cs = s.spheres[1].center;
  EXPECT_NEAR(std::sqrt(std::pow(cs[0] - c[0], 2) + std::pow(cs[1] - c[1], 2) + std::pow(cs[2] - c[2], 2)), dist, 1e-12);
  EXPECT_DOUBLE_EQ(s.spheres[1].radius, r);
  expectMassProperties(s, exact, "satellite (ratio 0.3, embedding 0.25)");
}

TEST(PowderDefects, IrregularMassPropertiesMatchDirectIntegration) {
  // Three spheres of radii 1, 0.8, 0.9 (units d/2) on the axis (no lateral offset), aspect ratio 1.8.
  const double d = 30e-6, R = d / 2, aspect = 1.8;
  const ParticleShape s = irregularClump(d, aspect, {1.0, 0.8, 0.9}, {{0, 0}, {0, 0}, {0, 0}});
  EXPECT_EQ(s.kind, ParticleKind::Irregular);
  const double span = (aspect - 1) * d;
  const AxisymmetricMass exact = integrateAxisymmetric({{-0.5 * span, R}, {0, 0.8 * R}, {0.5 * span, 0.9 * R}});
  expectMassProperties(s, exact, "irregular (3 spheres, aspect 1.8)");
}

TEST(PowderDefects, FractionsDrawnMatchTheRequest) {
  // 1,000 particles, each drawn hollow / chain clump / satellite / irregular / solid with probabilities 0.1, 0.1,
  // 0.2, 0.15, 0.45: each count is binomial, asserted within 4 standard deviations sqrt(n p (1 - p)) of n p (a
  // false failure has probability 6e-5 per count).
  const int n = 1000;
  auto g = baseGenerator(n, 21, 2e-3);
  g.set("Box Upper", arr({5e-4, 5e-4, 1e-3}));
  auto& sh = g.sublist("Shapes");
  sh.set("Hollow Fraction", 0.1);
  sh.set("Clump Fraction", 0.1);
  sh.set("Satellite Fraction", 0.2);
  sh.set("Satellites Per Particle", 2);
  sh.set("Irregular Fraction", 0.15);
  sh.set("Irregular Spheres", 4);
  const ParticleBed bed = generateBed(g, context(), nullptr, nullptr);
  std::map<ParticleKind, int> count;
  for (const Particle& p : bed.particles) {
    ++count[p.kind];
    // Each kind has its spheres: satellites 1 + 2, irregular 4, chains 2, else 1.
    const std::size_t want = p.kind == ParticleKind::Satellite ? 3 : p.kind == ParticleKind::Irregular ? 4
                             : p.kind == ParticleKind::Clump ? 2 : 1;
    EXPECT_EQ(p.spheres.size(), want);
  }
  // Inserted (no DEM): no sphere of one particle overlaps a sphere of another (all pairs; the OBB / separating
  // axis broad phase must not miss a satellite or an irregular particle's offset sphere).
  struct S { double x, y, z, r; std::size_t p; };
  std::vector<S> all;
  for (std::size_t i = 0; i < bed.particles.size(); ++i)
    for (const Sphere& sp : bed.particles[i].spheres) all.push_back({sp.center[0], sp.center[1], sp.center[2], sp.radius, i});
  int overlaps = 0;
  for (std::size_t a = 0; a < all.size(); ++a)
    for (std::size_t b = a + 1; b < all.size(); ++b) {
      if (all[a].p == all[b].p) continue;
      const double dx = all[a].x - all[b].x, dy = all[a].y - all[b].y, dz = all[a].z - all[b].z, rs = all[a].r + all[b].r;
      overlaps += dx * dx + dy * dy + dz * dz < rs * rs;
    }
  std::printf("[ measured ] inserted: %zu spheres of %zu particles, %d overlapping pairs\n", all.size(), bed.particles.size(), overlaps);
  EXPECT_EQ(overlaps, 0);
  const std::pair<ParticleKind, double> asked[] = {{ParticleKind::Hollow, 0.1}, {ParticleKind::Clump, 0.1},
      {ParticleKind::Satellite, 0.2}, {ParticleKind::Irregular, 0.15}, {ParticleKind::Sphere, 0.45}};
  for (const auto& [kind, p] : asked) {
    const double sd = std::sqrt(n * p * (1 - p));
    std::printf("[ measured ] %s: %d of %d drawn, %.0f +- %.1f expected (%.2f sd)\n", particleKindName(kind), count[kind],
                n, n * p, sd, (count[kind] - n * p) / sd);
    EXPECT_LT(std::abs(count[kind] - n * p), 4 * sd) << particleKindName(kind);
  }
}

TEST(PowderDefects, SatelliteAndIrregularGeometryAsAsked) {
  // Every satellite is the asked radius, sunk into its host as asked; every irregular sphere's radius lies in
  // [(1 - v) d/2, d/2] and each sphere overlaps a neighbour, so each particle is one body.
  auto g = baseGenerator(300, 5, 8e-4);
  auto& sh = g.sublist("Shapes");
  sh.set("Satellite Fraction", 0.5);
  sh.set("Satellites Per Particle", 3);
  sh.set("Satellite Radius Ratio", 0.25);
  sh.set("Satellite Embedding", 0.3);
  sh.set("Irregular Fraction", 0.5);
  sh.set("Irregular Radius Variation", 0.25);
  sh.set("Irregular Aspect Ratio Minimum", 1.3);
  sh.set("Irregular Aspect Ratio Maximum", 1.9);
  const ParticleBed bed = generateBed(g, context(), nullptr, nullptr);
  int sat = 0, irr = 0;
  double worstEmbed = 0, worstRatio = 0, minAspect = 1e9, maxAspect = 0;
  for (const Particle& p : bed.particles) {
    auto dist = [&](std::size_t a, std::size_t b) {
      const auto &x = p.spheres[a].center, &y = p.spheres[b].center;
      return std::sqrt(std::pow(x[0] - y[0], 2) + std::pow(x[1] - y[1], 2) + std::pow(x[2] - y[2], 2));
    };
    if (p.kind == ParticleKind::Satellite) {
      ++sat;
      const double R = p.spheres[0].radius;
      for (std::size_t k = 1; k < p.spheres.size(); ++k) {
        const double r = p.spheres[k].radius;
        worstRatio = std::max(worstRatio, std::abs(r / R - 0.25));
        worstEmbed = std::max(worstEmbed, std::abs((R + r - dist(0, k)) / (2 * r) - 0.3));
      }
    } else if (p.kind == ParticleKind::Irregular) {
      ++irr;
      double rMax = 0;
      for (const Sphere& s : p.spheres) rMax = std::max(rMax, s.radius);
      for (std::size_t k = 0; k < p.spheres.size(); ++k) {
        EXPECT_GE(p.spheres[k].radius, 0.75 * rMax * (1 - 1e-12));
        bool overlaps = false;
        for (std::size_t j = 0; j < p.spheres.size(); ++j)
          overlaps = overlaps || (j != k && dist(j, k) < p.spheres[j].radius + p.spheres[k].radius);
        EXPECT_TRUE(overlaps) << "particle " << p.id << " sphere " << k;
      }
      // The centres' span along the chain over the drawn diameter d, + 1: the aspect ratio. The first and last
      // spheres are span apart along the axis and at most 2 sqrt(2) v d/2 sideways.
      const double span = dist(0, p.spheres.size() - 1), dDrawn = 2 * rMax;  // (1 - v) d <= 2 rMax <= d
      minAspect = std::min(minAspect, span / dDrawn + 1), maxAspect = std::max(maxAspect, span / dDrawn + 1);
    }
  }
  std::printf("[ measured ] %d satellite and %d irregular particles: satellite radius ratio off by %.1e, embedding by "
              "%.1e; irregular centre span + d over the largest diameter %.3f..%.3f\n", sat, irr, worstRatio, worstEmbed,
              minAspect, maxAspect);
  EXPECT_GT(sat, 0);
  EXPECT_GT(irr, 0);
  EXPECT_LT(worstRatio, 1e-12);
  EXPECT_LT(worstEmbed, 1e-9);
  // Span >= (a_min - 1) d >= (a_min - 1) 2 rMax; at most sqrt(((a_max - 1) d)^2 + 8 v^2 (d/2)^2) with d <= 2 rMax / (1 - v).
  EXPECT_GE(minAspect, 1.3 - 1e-9);
  EXPECT_LE(maxAspect, 1 + std::sqrt(std::pow(0.9, 2) + 2 * 0.25 * 0.25) / (1 - 0.25) + 1e-9);
}

TEST(PowderDefects, DefectiveBedCompactsWithoutOverlapAndIsWritten) {
  // 120 particles, a third satellites and a third irregular, Hertz with friction, walls: compacted to 0.40 in a
  // 60 um layer; no pair overlaps by more than 1 % of the smaller radius. The HDF5 file carries the kinds.
  auto g = baseGenerator(120, 3, 6e-4);
  g.set("Box Upper", arr({1.6e-4, 1.6e-4, 6e-4}));
  auto& sh = g.sublist("Shapes");
  sh.set("Satellite Fraction", 0.33);
  sh.set("Irregular Fraction", 0.33);
  auto& c = g.sublist("Compaction");
  c.set("Enabled", true);
  c.set("Friction Coefficient", 0.3);
  c.set("Target Packing Density", 0.40);
  c.set("Layer Thickness", 60e-6);
  GenerationReport rep;
  const ParticleBed bed = generateBed(g, context(), &rep, nullptr);
  const BedStatistics st = computeStatistics(bed, 60e-6, false);
  std::printf("[ measured ] satellites + irregular: %s after %lld steps (%.3f core-s): packing %.4f in 60 um; largest "
              "overlap %.4f%% of the smaller radius; %lld satellite, %lld irregular\n", stopReasonText(rep.compaction.reason),
              (long long)rep.compaction.steps, rep.compaction.cpuSeconds, rep.compaction.density,
              100 * st.maxOverlapRatio, (long long)st.satellites, (long long)st.irregular);
  EXPECT_EQ(rep.compaction.reason, StopReason::Target);
  EXPECT_NEAR(rep.compaction.density, 0.40, 0.01);
  EXPECT_LT(st.maxOverlapRatio, 0.01);
  EXPECT_GT(st.satellites, 0);
  EXPECT_GT(st.irregular, 0);
  // The same seed gives the same bed.
  const ParticleBed again = generateBed(g, context(), nullptr, nullptr);
  ASSERT_EQ(again.particles.size(), bed.particles.size());
  for (std::size_t i = 0; i < bed.particles.size(); ++i) {
    ASSERT_EQ(again.particles[i].spheres.size(), bed.particles[i].spheres.size());
    for (std::size_t k = 0; k < bed.particles[i].spheres.size(); ++k)
      for (int j = 0; j < 3; ++j) ASSERT_EQ(again.particles[i].spheres[k].center[j], bed.particles[i].spheres[k].center[j]);
  }
  // HDF5 /particles/kind.
  const std::string path = "/tmp/hotm_ut_defects_" + std::to_string(::getpid()) + ".h5";
  writeParticleHdf5(path, bed);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t ds = H5Dopen2(f, "/particles/kind", H5P_DEFAULT);
  ASSERT_GE(ds, 0);
  std::vector<long long> kind(bed.particles.size());
  EXPECT_GE(H5Dread(ds, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, kind.data()), 0);
  H5Dclose(ds);
  H5Fclose(f);
  std::remove(path.c_str());
  for (std::size_t i = 0; i < bed.particles.size(); ++i) EXPECT_EQ(kind[i], (long long)bed.particles[i].kind);
}

TEST(PowderDefects, LinearSpringDashpotBedCompacts) {
  // The linear law in a bed (its force averaged over the step's cell, with the look-ahead of pairs and walls, and
  // the discrete damping ratio): 100 particles, a fifth satellites, a fifth irregular, k_n = 50 N/m, friction 0.3,
  // walls, to 0.45 in a 60 um layer; no pair overlaps by 1 % of the smaller radius, no sphere sinks into the floor
  // or a wall by 1 % of its radius.
  auto g = baseGenerator(100, 4, 4e-4);
  g.set("Box Upper", arr({1.5e-4, 1.5e-4, 4e-4}));
  auto& sh = g.sublist("Shapes");
  sh.set("Satellite Fraction", 0.2);
  sh.set("Irregular Fraction", 0.2);
  auto& c = g.sublist("Compaction");
  c.set("Enabled", true);
  c.set("Contact Model", std::string("Linear Spring Dashpot"));
  c.set("Normal Stiffness", 50.0);
  c.set("Friction Coefficient", 0.3);
  c.set("Target Packing Density", 0.45);
  c.set("Layer Thickness", 60e-6);
  GenerationReport rep;
  const ParticleBed bed = generateBed(g, context(), &rep, nullptr);
  const BedStatistics st = computeStatistics(bed, 60e-6, false);
  double below = 0, outside = 0;
  for (const Particle& p : bed.particles)
    for (const Sphere& s : p.spheres) {
      below = std::max(below, (bed.substrateTop - (s.center[2] - s.radius)) / s.radius);
      for (int k = 0; k < 2; ++k)
        outside = std::max({outside, (bed.boxLower[k] - (s.center[k] - s.radius)) / s.radius,
                            (s.center[k] + s.radius - bed.boxUpper[k]) / s.radius});
    }
  std::printf("[ measured ] linear spring-dashpot bed: %s after %lld steps (%.3f core-s): packing %.4f in 60 um; "
              "overlap %.4f%%, floor %.4f%%, walls %.4f%% of the radius\n", stopReasonText(rep.compaction.reason),
              (long long)rep.compaction.steps, rep.compaction.cpuSeconds, rep.compaction.density,
              100 * st.maxOverlapRatio, 100 * below, 100 * outside);
  EXPECT_EQ(rep.compaction.reason, StopReason::Target);
  EXPECT_NEAR(rep.compaction.density, 0.45, 0.01);
  EXPECT_LT(st.maxOverlapRatio, 0.01);
  EXPECT_LT(below, 0.01);
  EXPECT_LT(outside, 0.01);
}
