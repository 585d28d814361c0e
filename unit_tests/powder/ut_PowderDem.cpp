// DEM contact laws against their analytic solutions (../shared/reference/verification_formulas.md sec. 5): a
// head-on Hertz collision (maximum overlap, contact time) and the linear spring-dashpot's restitution; a clump's
// mass properties against the lens formula; a clump and a hollow sphere at rest on the floor.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "powder/Hotm_DemSystem.hpp"
#include "powder/Hotm_ParticleShape.hpp"

using namespace hotm::powder;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Collision {
  double maxOverlap = 0, contactTime = 0, vOut = 0;
};

// Two equal spheres of radius r approaching head-on at relative speed v0 along x; steps until they separate.
// gapRatio: the starting gap over r; it sets where within a step the contact starts.
// r2: the second sphere's radius (default r).
Collision collide(DemParameters p, double r, double v0, double fraction, double contactTime, double gapRatio = 0.3,
                  double r2 = 0) {
  if (r2 <= 0) r2 = r;
  p.gravity = {0, 0, 0};
  p.floor = false;
  p.sideWalls = false;
  p.lower = {-1, -1, -1}, p.upper = {1, 1, 1};
  p.timeStep = fraction * contactTime;
  const double gap = gapRatio * r;  // start apart: the contact begins inside the run
  std::vector<ParticleShape> shapes{sphereShape(2 * r), sphereShape(2 * r2)};
  std::vector<Pose> poses(2);
  poses[0].position = {-(r + 0.5 * gap), 0, 0};
  poses[1].position = {r2 + 0.5 * gap, 0, 0};
  DemSystem dem(shapes, poses, p);
  dem.setVelocity(0, {0.5 * v0, 0, 0});
  dem.setVelocity(1, {-0.5 * v0, 0, 0});
  Collision c;
  double prevDelta = -gap, prevT = 0, tStart = -1;
  for (int i = 0; i < 1000000; ++i) {
    dem.step();
    const double delta = r + r2 - (dem.position(1)[0] - dem.position(0)[0]);
    const double t = dem.time();
    if (delta > 0 && prevDelta <= 0) tStart = prevT + (t - prevT) * (-prevDelta) / (delta - prevDelta);
    c.maxOverlap = std::max(c.maxOverlap, delta);
    if (delta <= 0 && prevDelta > 0) {  // separated: interpolate the crossing
      const double tEnd = prevT + (t - prevT) * prevDelta / (prevDelta - delta);
      c.contactTime = tEnd - tStart;
      break;
    }
    prevDelta = delta, prevT = t;
  }
  for (int i = 0; i < 5; ++i) dem.step();  // free flight afterwards: constant velocities
  c.vOut = dem.velocity(1)[0] - dem.velocity(0)[0];
  return c;
}

}  // namespace

TEST(PowderDem, HertzHeadOnCollisionMatchesTheory) {
  // Ti-6Al-4V, R = 15 um, E = 110 GPa, nu = 0.34, rho = 4430, v0 = 1 m/s, elastic (e = 1).
  DemParameters p;
  p.model = ContactModel::Hertz;
  p.youngsModulus = 110e9, p.poissonRatio = 0.34, p.density = 4430, p.restitution = 1.0;
  const double r = 15e-6, v0 = 1.0;
  const double m = p.density * 4.0 / 3.0 * kPi * r * r * r, mStar = m / 2, rStar = r / 2;
  const double eStar = p.youngsModulus / (2 * (1 - p.poissonRatio * p.poissonRatio));
  const double deltaMax = std::pow(15 * mStar * v0 * v0 / (16 * eStar * std::sqrt(rStar)), 0.4);
  const double tc = 2.9432 * deltaMax / v0;
  // The reference's numbers for this case: E* = 6.219e10 Pa, delta_max = 31.23 nm, t_c = 91.9 ns.
  EXPECT_NEAR(eStar / 6.219e10, 1.0, 1e-4);
  EXPECT_NEAR(deltaMax / 31.23e-9, 1.0, 5e-4);
  EXPECT_NEAR(tc / 91.9e-9, 1.0, 1e-3);
  // At the generator's default step (0.05 of the contact time) and at a fine one.
  for (const double fraction : {0.05, 0.01}) {
    const Collision c = collide(p, r, v0, fraction, hertzContactTime(mStar, rStar, eStar, v0));
    std::printf("[ measured ] Hertz, dt = %.2f t_c: max overlap %.4f nm (analytic %.4f, error %.3e), contact time %.4f ns "
                "(analytic %.4f, error %.3e), restitution %.6f\n", fraction, c.maxOverlap * 1e9, deltaMax * 1e9,
                c.maxOverlap / deltaMax - 1, c.contactTime * 1e9, tc * 1e9, c.contactTime / tc - 1, c.vOut / v0);
    EXPECT_NEAR(c.maxOverlap / deltaMax, 1.0, 0.01);
    EXPECT_NEAR(c.contactTime / tc, 1.0, 0.01);
    EXPECT_NEAR(c.vOut / v0, 1.0, 0.01);  // elastic: the speed comes back
  }
}

TEST(PowderDem, HertzDampingRestitutionIndependentOfSpeed) {
  // Tsuji's damping (proportional to sqrt(S_n m*) ~ delta^1/4) makes the restitution of a Hertz contact independent
  // of the impact speed; its coefficient is calibrated to the e asked for (hertzDampingCoefficient). The step's
  // error falls with dt (printed at three steps); 1e-3 is asserted at dt = 0.002 t_c.
  DemParameters p;
  p.model = ContactModel::Hertz;
  p.youngsModulus = 1e8, p.poissonRatio = 0.3, p.density = 4430, p.restitution = 0.5;
  const double r = 15e-6, m = p.density * 4.0 / 3.0 * kPi * r * r * r;
  const double speeds[2] = {0.05, 0.5};
  for (const double fraction : {0.05, 0.01, 0.002}) {
    double e[2];
    for (int i = 0; i < 2; ++i) {
      const double tc = hertzContactTime(m / 2, r / 2, effectiveModulus(p), speeds[i]);
      e[i] = collide(p, r, speeds[i], fraction, tc).vOut / speeds[i];
    }
    std::printf("[ measured ] Hertz with damping, e asked 0.5, dt = %.3f t_c: restitution %.5f at 0.05 m/s, %.5f at "
                "0.5 m/s\n", fraction, e[0], e[1]);
    if (fraction < 0.005) {
      EXPECT_NEAR(e[0], 0.5, 1e-3);
      EXPECT_NEAR(e[1], 0.5, 1e-3);
    }
  }
  // Tsuji's closed-form coefficient, for the record: 2 sqrt(5/6) |beta|, beta(0.5) = -0.215454.
  const double tsuji = 2 * std::sqrt(5.0 / 6.0) * 0.215454;
  std::printf("[ measured ] calibrated coefficient %.5f, Tsuji's closed form %.5f\n", hertzDampingCoefficient(0.5), tsuji);
}

TEST(PowderDem, LinearSpringDashpotRestitution) {
  // Issue 18: the requested restitution within 1e-3, here at the generator's default step (0.05 t_c). The force is
  // averaged over each step's cell (DemSystem::linearForce), so the dashpot's jump at the contact's start and end
  // no longer costs an O(dt) impulse; what is left is velocity Verlet's O(dt^2) error. Where in a step the contact
  // starts varies with the starting gap: 16 gaps, the largest error asserted. The limit 1e-3 is the issue's.
  DemParameters p;
  p.model = ContactModel::LinearSpringDashpot;
  p.normalStiffness = 50.0, p.density = 4430;
  const double r = 15e-6, v0 = 0.2;
  const double m = p.density * 4.0 / 3.0 * kPi * r * r * r;
  for (const double e : {0.1, 0.5, 0.9}) {
    p.restitution = e;
    const double tc = linearContactTime(m / 2, p.normalStiffness, e);
    for (const double fraction : {0.1, 0.05, 0.01}) {
      double worst = 0, worstTime = 0;
      for (int k = 0; k < 16; ++k) {
        // Gaps 0.3 r + k/16 of the approach in one step: the contact starts at 16 phases within a step.
        const double gapRatio = 0.3 + (k / 16.0) * v0 * fraction * tc / r;
        const Collision c = collide(p, r, v0, fraction, tc, gapRatio);
        worst = std::max(worst, std::abs(c.vOut / v0 - e));
        worstTime = std::max(worstTime, std::abs(c.contactTime / tc - 1));
      }
      std::printf("[ measured ] linear spring-dashpot e = %.2f, dt = %.2f t_c, 16 phases: largest restitution error "
                  "%.2e, largest contact time error %.2e\n", e, fraction, worst, worstTime);
      if (fraction <= 0.05) {
        EXPECT_LT(worst, 1e-3);
      }
    }
    // Unequal spheres (r and 1.7 r) at the step of the equal pair: a heavier m*, so another omega0 dt (between
    // the entries of the damping-ratio table).
    const double fraction = 0.05;
    double worst = 0;
    for (int k = 0; k < 8; ++k) {
      const double gapRatio = 0.3 + (k / 8.0) * v0 * fraction * tc / r;
      const Collision c = collide(p, r, v0, fraction, tc, gapRatio, 1.7 * r);
      worst = std::max(worst, std::abs(c.vOut / v0 - e));
    }
    std::printf("[ measured ] linear spring-dashpot e = %.2f, radii r and 1.7 r at dt = 0.05 t_c(r, r), 8 phases: "
                "largest restitution error %.2e\n", e, worst);
    EXPECT_LT(worst, 1e-3);
  }
}

TEST(PowderDem, LinearSpringDashpotBounceOnTheFloor) {
  // The same on the floor (a wall: m* = m): a sphere falling without gravity at 0.2 m/s, default step.
  DemParameters p;
  p.model = ContactModel::LinearSpringDashpot;
  p.normalStiffness = 50.0, p.density = 4430, p.gravity = {0, 0, 0}, p.sideWalls = false;
  p.lower = {-1e-3, -1e-3, 0}, p.upper = {1e-3, 1e-3, 1e-3};
  const double r = 15e-6, v0 = 0.2, m = p.density * 4.0 / 3.0 * kPi * r * r * r;
  for (const double e : {0.5, 0.9}) {
    p.restitution = e;
    const double tc = linearContactTime(m, p.normalStiffness, e);
    p.timeStep = 0.05 * tc;
    double worst = 0;
    for (int k = 0; k < 8; ++k) {
      std::vector<Pose> poses(1);
      poses[0].position = {0, 0, r * 1.2 + (k / 8.0) * v0 * p.timeStep};
      DemSystem dem({sphereShape(2 * r)}, poses, p);
      dem.setVelocity(0, {0, 0, -v0});
      int i = 0;
      while (i++ < 100000 && !(dem.velocity(0)[2] > 0 && dem.position(0)[2] > 1.05 * r)) dem.step();
      worst = std::max(worst, std::abs(dem.velocity(0)[2] / v0 - e));
    }
    std::printf("[ measured ] linear spring-dashpot on the floor, e = %.2f, dt = 0.05 t_c, 8 phases: largest "
                "restitution error %.2e\n", e, worst);
    EXPECT_LT(worst, 1e-3);
  }
}

TEST(PowderDem, ClumpMassPropertiesMatchTheLens) {
  // Two spheres of radius r, centres r apart: volume 2 (4/3 pi r^3) - pi (4r + s)(2r - s)^2 / 12 at s = r.
  const double d = 30e-6, r = d / 2;
  const ParticleShape s = chainClump(d, 1.5, 2);
  const double lens = kPi * (4 * r + r) * std::pow(2 * r - r, 2) / 12;
  const double exact = 2 * 4.0 / 3.0 * kPi * r * r * r - lens;
  EXPECT_NEAR(s.envelopeVolume / exact, 1.0, 0.005);
  // Principal frame: centres on the x axis, symmetric about the centre of mass; the axial moment the smallest.
  ASSERT_EQ(s.spheres.size(), 2u);
  const double ax = std::abs(s.spheres[0].center[0]) + std::abs(s.spheres[0].center[1]) + std::abs(s.spheres[0].center[2]);
  EXPECT_NEAR(ax, 0.5 * r, 0.01 * r);
  EXPECT_NEAR(s.spheres[0].center[0] + s.spheres[1].center[0], 0.0, 1e-3 * r);
  EXPECT_LT(std::min({s.inertia[0], s.inertia[1], s.inertia[2]}), 0.9 * std::max({s.inertia[0], s.inertia[1], s.inertia[2]}));
  // The same two spheres as an explicit template {x, y, z, r} in units of d/2 give the same body.
  const ParticleShape t = templateClump(d, {{-0.5, 0, 0, 1}, {0.5, 0, 0, 1}});
  EXPECT_NEAR(t.envelopeVolume / s.envelopeVolume, 1.0, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(t.inertia[k] / s.inertia[k], 1.0, 1e-9);
  // A hollow sphere: (4/3) pi (R^3 - r^3) of material, (8/15) pi (R^5 - r^5) per density of inertia.
  const ParticleShape h = sphereShape(d, 0.5);
  EXPECT_NEAR(h.solidVolume / (4.0 / 3.0 * kPi * (std::pow(r, 3) - std::pow(0.5 * r, 3))), 1.0, 1e-12);
  EXPECT_NEAR(h.envelopeVolume / (4.0 / 3.0 * kPi * std::pow(r, 3)), 1.0, 1e-12);
}

TEST(PowderDem, ClumpSettlesOnTheFloorLyingDown) {
  // A 3-sphere chain dropped tilted onto the floor comes to rest lying flat: all three spheres touch the floor
  // (the rigid-body rotation works), and none sinks by more than 1 % of its radius.
  DemParameters p;
  p.model = ContactModel::Hertz;
  p.youngsModulus = 1e8, p.poissonRatio = 0.3, p.density = 4430, p.restitution = 0.3, p.friction = 0.3;
  p.periodic = false, p.sideWalls = false;
  p.lower = {-1e-3, -1e-3, 0}, p.upper = {1e-3, 1e-3, 1e-3};
  const double d = 30e-6;
  std::vector<ParticleShape> shapes{chainClump(d, 2.0, 3)};
  std::vector<Pose> poses(1);
  poses[0].position = {0, 0, 40e-6};
  const double angle = 0.4;  // tilted about y
  poses[0].orientation = {std::cos(angle / 2), 0, std::sin(angle / 2), 0};
  const double mStar = 0.5 * p.density * shapes[0].solidVolume;
  p.timeStep = 0.05 * hertzContactTime(mStar, d / 4, effectiveModulus(p), 0.1);
  DemSystem dem(shapes, poses, p);
  int steps = 0;
  while (steps < 400000 && !(steps > 1000 && dem.rmsSpeed() < 1e-5)) dem.step(), ++steps;
  double minZ = 1, maxZ = 0;
  for (std::size_t s = 0; s < dem.numSpheres(); ++s) {
    minZ = std::min(minZ, dem.spherePosition(s)[2]);
    maxZ = std::max(maxZ, dem.spherePosition(s)[2]);
  }
  std::printf("[ measured ] clump on the floor after %d steps: sphere centres at z = %.4f..%.4f um (radius %.1f um)\n",
              steps, minZ * 1e6, maxZ * 1e6, d * 0.5e6);
  EXPECT_LT(steps, 400000);
  EXPECT_GT(minZ, 0.99 * d / 2);
  EXPECT_LT(maxZ, 1.01 * d / 2);
}
