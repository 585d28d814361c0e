// The nodal stable step (ExplicitMechanics::addNodalStiffness / nodalStableStep): a light node gets its own limit.
// Two nodes joined by one material point (a bar in x): K = V M g^2 [[1, -1], [-1, 1]] with g = 1/L, so the exact
// largest frequency is omega^2 = V M g^2 (1/m1 + 1/m2). The Gershgorin bound is max_a 2 V M g^2 / m_a: exact for
// equal masses, and within a factor 2 for a light node. The central difference of that system is integrated at
// the bound's step (stable) and at the step a point-size CFL gives (it ignores the masses: unstable for the light
// node), which is what stopped the melt track (a surface node with 7% of the median mass).
#include <gtest/gtest.h>

#include <Teuchos_DefaultSerialComm.hpp>

#include <cmath>
#include <vector>

#include "core/Hotm_PointFields.hpp"
#include "mechanics/Hotm_ExplicitMechanics.hpp"
#include "parallel/Hotm_Distribution.hpp"

namespace {

struct Bar {
  double L = 1e-5, A = 1e-10, rho = 4000, c = 40, nu = 0;  // m, m^2, kg/m^3, m/s, Pa s
  double V() const { return L * A; }
  double M() const { return rho * c * c; }  // Pa
};

// The central difference of the two-node bar from a small opposite displacement, n steps of dt; returns the
// largest |u| over the run relative to the initial one.
double integrate(const Bar& b, double m1, double m2, double dt, int n) {
  const double k = b.V() * b.M() / (b.L * b.L);  // N/m
  double u1 = 1e-9, u2 = -1e-9, v1 = 0, v2 = 0, worst = 1;
  for (int s = 0; s < n; ++s) {
    const double f = -k * (u1 - u2);
    v1 += dt * f / m1;
    v2 -= dt * f / m2;
    u1 += dt * v1;
    u2 += dt * v2;
    worst = std::max(worst, std::abs(u1 - u2) / 2e-9);
  }
  return worst;
}

// The nodal bound (safety 1) of the bar with masses m1, m2 through ExplicitMechanics.
double nodalBound(const Bar& b, double m1, double m2, double sigmaXX = 0) {
  hotm::LocalDiscretization d;
  d.mpGid = {0};
  d.mpVolume = {b.V()};
  d.mpDensity = {b.rho};
  hotm::PointFields pf;
  pf.resize(1);
  pf.add({"stress", 9, {0.0}, 0u, "Pa", ""});
  pf.add({"wave_speed", 1, {b.c}, 0u, "m/s", ""});
  pf.add({"viscosity", 1, {b.nu}, 0u, "Pa s", ""});
  pf.data("stress")[0] = sigmaXX;
  const std::int64_t off[2] = {0, 2};
  const hotm::LO nodes[2] = {0, 1};
  const double grad[6] = {-1 / b.L, 0, 0, 1 / b.L, 0, 0};
  hotm::MechanicsSettings s;
  s.nodalSafety = 1.0;
  hotm::ExplicitMechanics mech(s);
  std::vector<double> rows(4, 0.0);
  mech.addNodalStiffness(d, pf, off, nodes, grad, rows.data());
  const double mass[2] = {m1, m2};
  const hotm::GO gid[2] = {10, 11};
  Teuchos::SerialComm<int> comm;
  double bound = 0;
  long long who = -1;
  const double dt = mech.nodalStableStep(2, mass, rows.data(), gid, nullptr, comm, &bound, &who);
  EXPECT_DOUBLE_EQ(dt, bound);
  EXPECT_EQ(who, m2 < m1 ? 11 : 10);
  return bound;
}

}  // namespace

TEST(NodalStableStep, EqualMassesGiveTheExactLimit) {
  const Bar b;
  const double m = b.rho * b.V() / 2;
  const double bound = nodalBound(b, m, m);
  const double omega = std::sqrt(b.V() * b.M() / (b.L * b.L) * 2 / m);
  EXPECT_NEAR(bound, 2 / omega, 1e-12 * bound);
  // Stable just below (the amplitude of a central difference near its limit is a few times the initial one),
  // unstable just above (|u| grows by ~1.3 per step).
  EXPECT_LT(integrate(b, m, m, 0.95 * bound, 2000), 10);
  EXPECT_GT(integrate(b, m, m, 1.01 * bound, 2000), 1e3);
}

TEST(NodalStableStep, ALightNodeGetsItsOwnLimit) {
  const Bar b;
  const double m = b.rho * b.V() / 2, light = 0.07 * m;  // 7% of the mass: the melt track's light surface node
  const double bound = nodalBound(b, m, light);
  const double exact = 2 / std::sqrt(b.V() * b.M() / (b.L * b.L) * (1 / m + 1 / light));
  EXPECT_LE(bound, exact);         // a bound: never above the true limit
  EXPECT_GT(bound, exact / std::sqrt(2.0));  // within sqrt(2) of it (Gershgorin's row sum for two nodes)
  EXPECT_LT(integrate(b, m, light, bound, 5000), 10);
  // The equal-mass step (what a step from point sizes sees) is above the light node's limit: it blows up.
  const double pointStep = nodalBound(b, m, m);
  EXPECT_GT(pointStep, 3 * bound);
  EXPECT_GT(integrate(b, m, light, 0.9 * pointStep, 2000), 1e3);
}

TEST(NodalStableStep, StressAndViscosityShortenTheStep) {
  Bar b;
  const double m = b.rho * b.V() / 2;
  const double base = nodalBound(b, m, m);
  // The initial-stress stiffness: |sigma| adds to rho c^2 (here as much again: omega grows by sqrt 2).
  EXPECT_NEAR(nodalBound(b, m, m, b.M()), base / std::sqrt(2.0), 1e-12 * base);
  // A viscosity: 2 / (omega + c / m) with c = 2 nu V g sum|g| = 4 nu V / L^2.
  b.nu = 0.05;
  const double omega = 2 / base, damp = 4 * b.nu * b.V() / (b.L * b.L) / m;
  EXPECT_NEAR(nodalBound(b, m, m), 2 / (omega + damp), 1e-12 * base);
  // Nodes without mass set no limit.
  hotm::MechanicsSettings s;
  hotm::ExplicitMechanics mech(s);
  const double rows[2] = {1.0, 0.0}, mass[1] = {0.0};
  const hotm::GO gid[1] = {0};
  Teuchos::SerialComm<int> comm;
  EXPECT_GT(mech.nodalStableStep(1, mass, rows, gid, nullptr, comm), 1e300);
}
