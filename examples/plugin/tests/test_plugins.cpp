// Unit tests of the example plugins, built out of tree against an installed HOTM (standalone/CMakeLists.txt) and
// linked with the plugins' library, so that its HOTM_REGISTER lines have run: each module is made by HOTM's
// registry from a parameter list, as a run makes it, and checked against values computed by hand.
#include <gtest/gtest.h>

#include <boundary/Hotm_HeatFlux.hpp>
#include <boundary/Hotm_Traction.hpp>
#include <materials/Hotm_Material.hpp>

#include <cmath>
#include <vector>

namespace {

const hotm::InputContext kCtx{"test.xml", {"HOTM", "Heat Fluxes", "Test"}};

// A flat square surface z = 0 of n x n nodes with spacing a, facing up (+z), centred on the origin.
struct FlatSurface {
  std::vector<double> x, normal, area, areaVector;
  hotm::SurfaceState s;
  FlatSurface(int n, double a) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        x.insert(x.end(), {(i - 0.5 * (n - 1)) * a, (j - 0.5 * (n - 1)) * a, 0.0});
        normal.insert(normal.end(), {0.0, 0.0, 1.0});
        area.push_back(a * a);
        areaVector.insert(areaVector.end(), {0.0, 0.0, a * a});
      }
    s.count = area.size();
    s.position = x.data();
    s.normal = normal.data();
    s.area = area.data();
    s.areaVector = areaVector.data();
  }
  double total(const std::vector<double>& v) const {
    double t = 0;
    for (double q : v) t += q;
    return t;
  }
};

TEST(LinearRampFlux, StepHeatIsTheIntegralOverTheStep) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Linear Ramp Flux"));
  p.set("Initial Flux", 1e6);
  p.set("Flux Rate", 1e12);
  auto flux = hotm::Registry<hotm::HeatFlux>::instance().create(p, kCtx);
  FlatSurface f(3, 1e-5);
  const double A = 9e-10;  // m^2
  // Step [t0, t1]: heat * (t1 - t0) = integral of (q0 + qdot t) A dt, exactly.
  const double t0 = 2e-7, t1 = 5e-7;
  f.s.stepStart = t0;
  f.s.time = t1;
  std::vector<double> heat(f.s.count, 0.0);
  flux->addNodalHeat(f.s, heat.data(), nullptr);
  const double exact = A * (1e6 * (t1 - t0) + 0.5e12 * (t1 * t1 - t0 * t0));
  EXPECT_NEAR(f.total(heat) * (t1 - t0), exact, 1e-12 * exact);
  // Instantaneous (stepStart NaN): q(t1) A.
  f.s.stepStart = std::nan("");
  std::fill(heat.begin(), heat.end(), 0.0);
  flux->addNodalHeat(f.s, heat.data(), nullptr);
  EXPECT_NEAR(f.total(heat), A * (1e6 + 1e12 * t1), 1e-12 * A * 1e6);
}

TEST(RingLaser, CarriesTheAbsorbedPower) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Ring Laser"));
  p.set("Power", 100.0);
  p.set("Absorptivity", 0.4);
  p.set("Beam Radius", 40e-6);
  p.set("Path Type", std::string("Stationary"));
  p.set("Path Points", Teuchos::Array<double>({0.0, 0.0, 0.0}));
  p.set("Dwell Time", 1.0);
  auto flux = hotm::Registry<hotm::HeatFlux>::instance().create(p, kCtx);
  // On a plane, the flux integrates to A P: q0 = 4 A P / (pi w^2) (int_0^inf u exp(-2u) du = 1/4, truncation at
  // 3 w drops 19 exp(-18) = 3e-7). The nodal sum on a grid of w / 20 over +-3.2 w is a midpoint rule of a smooth
  // integrand: accurate to round-off here.
  const double w = 40e-6;
  FlatSurface f(129, w / 20);
  f.s.time = 1e-6;
  std::vector<double> heat(f.s.count, 0.0);
  flux->addNodalHeat(f.s, heat.data(), nullptr);
  EXPECT_NEAR(f.total(heat), 40.0, 40.0 * 1e-6);
  // Nothing on the axis: the node at the centre gets no heat.
  EXPECT_EQ(heat[f.s.count / 2], 0.0);
}

TEST(LinearConductivity, PropertiesAndCheck) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Linear Conductivity"));
  p.set("Density", 4000.0);
  p.set("Specific Heat", 600.0);
  p.set("Conductivity", 10.0);
  p.set("Conductivity Slope", 1e-3);
  auto m = hotm::Registry<hotm::Material>::instance().create(p, kCtx);
  EXPECT_DOUBLE_EQ(m->conductivity(1293.15), 20.0);
  EXPECT_DOUBLE_EQ(m->conductivityDerivative(500.0), 1e-2);
  EXPECT_DOUBLE_EQ(m->enthalpy(400.0) - m->enthalpy(300.0), 6e4);
  // A slope that makes k negative below T0 is rejected, naming the parameter.
  Teuchos::ParameterList q = p;
  q.set("Conductivity Slope", 0.01);
  try {
    hotm::Registry<hotm::Material>::instance().create(q, kCtx);
    FAIL() << "a negative conductivity was accepted";
  } catch (const hotm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter: Conductivity Slope"), std::string::npos) << e.what();
  }
}

TEST(RampedPressure, ForceOnTheSelectedFace) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Ramped Pressure"));
  p.set("Pressure", 2e5);
  p.set("Ramp Time", 1e-6);
  p.set("Normal Direction", Teuchos::Array<double>({0.0, 0.0, 1.0}));
  p.set("Normal Max Angle", 10.0);
  auto t = hotm::Registry<hotm::Traction>::instance().create(p, kCtx);
  FlatSurface f(4, 1e-5);
  std::vector<double> force(3 * f.s.count, 0.0);
  f.s.time = 0.25e-6;  // a quarter of the ramp
  t->addNodalForces(f.s, force.data());
  double fz = 0;
  for (std::size_t i = 0; i < f.s.count; ++i) fz += force[3 * i + 2];
  EXPECT_NEAR(fz, -0.25 * 2e5 * 16e-10, 1e-12);
}

}  // namespace
