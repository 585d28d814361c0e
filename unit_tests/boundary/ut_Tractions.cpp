// The free-surface tractions built through the registry: the recoil pressure against eq. 55 (0.54 p_amb at the
// boiling point, its temperature dependence, the same saturation pressure as the Evaporation heat flux), the
// surface tension's net force on a closed surface and its capillary step, the Marangoni force against a linear
// surface temperature, sigma(T) laws and their rejected inputs. Serial: every rank runs the same thing.
#include <gtest/gtest.h>

#include <Teuchos_Array.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "boundary/Hotm_HeatFlux.hpp"
#include "boundary/Hotm_Traction.hpp"
#include "discretization/Hotm_GlobalDiscretization.hpp"
#include "mesh/Hotm_GmshGenerator.hpp"

namespace {

using Arr = Teuchos::Array<double>;
const double kPi = std::acos(-1.0);

std::unique_ptr<hotm::Traction> make(Teuchos::ParameterList p) {
  return hotm::Registry<hotm::Traction>::instance().create(p, {"test.xml", {"HOTM", "Tractions", "T"}});
}

std::string rejection(Teuchos::ParameterList p) {
  try {
    make(p);
  } catch (const hotm::InputError& e) {
    EXPECT_EQ(e.code(), hotm::ExitCode::Input);
    return e.what();
  }
  return "";
}

// One surface node of area 1 m^2 facing +z at temperature T.
struct OneNode {
  double x[3] = {0, 0, 0}, n[3] = {0, 0, 1}, b[3] = {0, 0, 1}, area = 1, T, fl = 1, m = 1;
  std::int64_t idx = 0;
  int body = 0;
  explicit OneNode(double t) : T(t) {}
  hotm::SurfaceState state() {
    hotm::SurfaceState s;
    s.count = s.cloudCount = 1;
    s.position = s.cloudPosition = x;
    s.normal = s.cloudNormal = n;
    s.area = &area;
    s.areaVector = b;
    s.temperature = s.cloudTemperature = &T;
    s.liquidFraction = &fl;
    s.nodeMass = &m;
    s.cloudBody = &body;
    s.cloudIndex = &idx;
    s.cloudRadius = 1e300;
    return s;
  }
};

Teuchos::ParameterList recoil() {
  Teuchos::ParameterList p;
  p.set("Type", "Recoil Pressure");
  p.set("Boiling Temperature", 3315.0);
  return p;
}

double recoilPressure(const hotm::Traction& t, double T) {
  OneNode n(T);
  double f[3] = {0, 0, 0};
  t.addNodalForces(n.state(), f);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_EQ(f[1], 0.0);
  return -f[2];  // f = -p A n
}

}  // namespace

TEST(RecoilPressure, IsPoint54AmbientAtTheBoilingPointAndFollowsEq55) {
  const auto t = make(recoil());
  EXPECT_NEAR(recoilPressure(*t, 3315.0), 0.54 * 101325.0, 1e-9 * 101325.0);
  // eq. 55: p(T) / p(T_b) = exp(-lambda / k_B (1/T - 1/T_b)), lambda = 4.3 eV.
  const double theta = 4.3 * 1.602176634e-19 / 1.380649e-23;  // K
  for (double T : {1000.0, 2000.0, 3000.0, 3500.0, 5000.0}) {
    const double expect = 0.54 * 101325.0 * std::exp(-theta * (1.0 / T - 1.0 / 3315.0));
    EXPECT_NEAR(recoilPressure(*t, T), expect, 1e-12 * expect + 1e-300) << T;
  }
  // A threshold switches it off below; another ambient pressure scales it.
  Teuchos::ParameterList p = recoil();
  p.set("Threshold Temperature", 3000.0);
  p.set("Ambient Pressure", 2e5);
  const auto t2 = make(p);
  EXPECT_EQ(recoilPressure(*t2, 2999.0), 0.0);
  EXPECT_NEAR(recoilPressure(*t2, 3315.0), 0.54 * 2e5, 1e-9 * 2e5);
}

TEST(RecoilPressure, SharesTheEvaporationFluxSaturationPressure) {
  // With lambda = L_v M / N_A the recoil is 0.54 p_sat of the Evaporation flux, whose heat is
  // L_v (1 - beta) p_sat sqrt(M / (2 pi R T)) per area.
  const double Lv = 8.84e6, M = 0.0479, Tb = 3315.0;
  Teuchos::ParameterList p = recoil();
  p.set("Latent Heat of Vaporization", Lv);
  p.set("Molar Mass", M);
  const auto t = make(p);
  Teuchos::ParameterList e;
  e.set("Type", "Evaporation");
  e.set("Latent Heat of Vaporization", Lv);
  e.set("Molar Mass", M);
  e.set("Boiling Temperature", Tb);
  e.set("Recondensation Fraction", 0.0);
  auto flux = hotm::Registry<hotm::HeatFlux>::instance().create(e, {"test.xml", {"HOTM", "Heat Fluxes", "E"}});
  for (double T : {2500.0, 3315.0, 4000.0}) {
    OneNode n(T);
    hotm::SurfaceState s = n.state();
    s.time = 1.0;
    s.stepStart = 1.0;
    double q = 0, dq = 0;
    flux->addNodalHeat(s, &q, &dq);
    const double psat = -q / (Lv * std::sqrt(M / (2 * kPi * 8.314462618 * T)));
    EXPECT_NEAR(recoilPressure(*t, T), 0.54 * psat, 1e-9 * psat) << T;
  }
  // Both the energy and the latent heat: one lambda only.
  p.set("Evaporation Energy", 7e-19);
  EXPECT_NE(rejection(p).find("Evaporation Energy"), std::string::npos);
  Teuchos::ParameterList q = recoil();
  q.set("Molar Mass", M);
  EXPECT_NE(rejection(q).find("Latent Heat of Vaporization"), std::string::npos);
}

namespace {

// The surface of a Gmsh ball (or of a filleted cube) as the discretization gives it, with temperature T(x).
struct Surface {
  std::vector<double> x, n, b, area, T, fl, m;
  std::vector<int> body;
  std::vector<std::int64_t> idx;
  hotm::SurfaceState state() {
    hotm::SurfaceState s;
    s.count = s.cloudCount = area.size();
    s.position = s.cloudPosition = x.data();
    s.normal = s.cloudNormal = n.data();
    s.area = area.data();
    s.areaVector = b.data();
    s.temperature = s.cloudTemperature = T.data();
    s.liquidFraction = fl.data();
    s.nodeMass = m.data();
    s.cloudBody = body.data();
    s.cloudIndex = idx.data();
    s.cloudRadius = 1e300;
    return s;
  }
};

Surface surfaceOf(const hotm::TetMesh& mesh, double rho) {
  const hotm::GlobalDiscretization g = hotm::discretize(mesh);
  Surface s;
  for (std::size_t k = 0; k < g.surfaceNode.size(); ++k) {
    for (int q = 0; q < 3; ++q) {
      s.x.push_back(g.nodeX[3 * g.surfaceNode[k] + q]);
      s.n.push_back(g.surfaceNormal[3 * k + q]);
      s.b.push_back(g.surfaceAreaVector[3 * k + q]);
    }
    s.area.push_back(g.surfaceArea[k]);
    s.T.push_back(2000.0);
    s.fl.push_back(1.0);
    s.m.push_back(rho * 1e-15);
    s.body.push_back(0);
    s.idx.push_back(static_cast<std::int64_t>(k));
  }
  return s;
}

Teuchos::ParameterList tension(double d) {
  Teuchos::ParameterList p;
  p.set("Type", "Surface Tension");
  p.set("Surface Tension", 1.5);
  p.set("Curvature Neighbourhood", d);
  return p;
}

}  // namespace

TEST(SurfaceTension, ClosedSurfacesFeelNoNetForce) {
  // On a closed surface sigma int K n dA = 0. The discrete sum is -sigma sum K_a b_a with sum b_a = 0 exactly, so
  // what remains is the curvature's variation against b: round-off on a sphere (the spherical quadric is exact
  // there), and on the filleted cube (K from 0 on the faces to 2/r at the corners) a discretisation error that
  // must fall with h. Reported relative to sigma times the surface's total |K| A.
  const double c[3] = {1e-5, 2e-5, -3e-5};
  {
    Surface s = surfaceOf(hotm::generateSphere(c, 1e-4, 2.5e-5, "ball"), 4430);
    const auto t = make(tension(5e-5));
    std::vector<double> f(s.x.size(), 0.0);
    t->addNodalForces(s.state(), f.data());
    double net[3] = {0, 0, 0}, scale = 0;
    for (std::size_t i = 0; i < s.area.size(); ++i) {
      for (int q = 0; q < 3; ++q) net[q] += f[3 * i + q];
      scale += std::sqrt(f[3 * i] * f[3 * i] + f[3 * i + 1] * f[3 * i + 1] + f[3 * i + 2] * f[3 * i + 2]);
    }
    const double rel = std::sqrt(net[0] * net[0] + net[1] * net[1] + net[2] * net[2]) / scale;
    std::printf("  sphere R = 100 um, h = 25 um: |sum f| / sum |f| = %.3e; sum |f| / (2 sigma / R * 4 pi R^2) = %.6f\n",
                rel, scale / (2 * 1.5 / 1e-4 * 4 * kPi * 1e-8));
    EXPECT_LT(rel, 1e-12);
  }
  std::vector<double> rels;
  for (double h : {2e-4, 1e-4, 5e-5}) {
    Surface s = surfaceOf(hotm::generateFilletedCube(c, 1e-3, 1.2e-4, h, "cube"), 4430);
    const auto t = make(tension(2 * h));
    std::vector<double> f(s.x.size(), 0.0);
    t->addNodalForces(s.state(), f.data());
    double net[3] = {0, 0, 0}, scale = 0;
    for (std::size_t i = 0; i < s.area.size(); ++i) {
      for (int q = 0; q < 3; ++q) net[q] += f[3 * i + q];
      scale += std::sqrt(f[3 * i] * f[3 * i] + f[3 * i + 1] * f[3 * i + 1] + f[3 * i + 2] * f[3 * i + 2]);
    }
    rels.push_back(std::sqrt(net[0] * net[0] + net[1] * net[1] + net[2] * net[2]) / scale);
    std::printf("  filleted cube, h = %g m: |sum f| / sum |f| = %.3e\n", h, rels.back());
  }
  EXPECT_LT(rels[2], rels[0]);
  EXPECT_LT(rels[2], 0.05);
}

TEST(SurfaceTension, CapillaryStepAndLiquidFraction) {
  OneNode n(2000.0);
  n.m = 2e-12;
  // A one-node "surface" has no neighbours: its curvature is left at 0, so only the step is tested here.
  const auto t = make(tension(1e-5));
  EXPECT_NEAR(t->stableStep(n.state()), std::sqrt(2e-12 / (2 * kPi * 1.5)), 1e-15);
  n.fl = 0.25;  // a mushy node: a quarter of the tension
  EXPECT_NEAR(t->stableStep(n.state()), std::sqrt(2e-12 / (2 * kPi * 0.375)), 1e-15);
  n.fl = 0.0;  // solid: no limit
  EXPECT_TRUE(std::isinf(t->stableStep(n.state())));
}

TEST(SurfaceTension, TemperatureLawsAndBadInputs) {
  // Linear law through the Marangoni force on a flat grid with T = T0 + G x: f = A dsigma/dT G e_x.
  Surface s;
  const double h = 1e-5, G = 1e7;
  for (int i = 0; i < 11; ++i)
    for (int j = 0; j < 11; ++j) {
      const double px = i * h + (j % 2) * 0.3 * h, py = j * h;
      for (double v : {px, py, 0.0}) s.x.push_back(v);
      for (double v : {0.0, 0.0, 1.0}) { s.n.push_back(v); s.b.push_back(v * h * h); }
      s.area.push_back(h * h);
      s.T.push_back(2000.0 + G * px);
      s.fl.push_back(1.0);
      s.m.push_back(1e-12);
      s.body.push_back(0);
      s.idx.push_back(static_cast<std::int64_t>(s.area.size() - 1));
    }
  Teuchos::ParameterList p;
  p.set("Type", "Marangoni");
  p.set("Surface Tension", 1.5);
  p.set("Surface Tension Temperature Coefficient", -2.6e-4);
  p.set("Reference Temperature", 1900.0);
  p.set("Gradient Neighbourhood", 2.1 * h);
  const auto m = make(p);
  std::vector<double> f(s.x.size(), 0.0);
  m->addNodalForces(s.state(), f.data());
  const std::size_t centre = 5 * 11 + 5;
  EXPECT_NEAR(f[3 * centre], h * h * -2.6e-4 * G, 1e-9 * std::abs(h * h * 2.6e-4 * G));
  EXPECT_NEAR(f[3 * centre + 1], 0.0, 1e-9 * std::abs(h * h * 2.6e-4 * G));
  EXPECT_EQ(f[3 * centre + 2], 0.0);

  // Rejected: negative sigma, a table whose temperatures do not increase, negative table values, neither/both.
  Teuchos::ParameterList neg = tension(1e-5);
  neg.set("Surface Tension", -1.0);
  EXPECT_NE(rejection(neg).find("Surface Tension"), std::string::npos);
  Teuchos::ParameterList tab = tension(1e-5);
  tab.remove("Surface Tension");
  tab.set("Surface Tension Temperatures", Arr(std::vector<double>{2000.0, 1900.0}));
  tab.set("Surface Tension Values", Arr(std::vector<double>{1.5, 1.6}));
  EXPECT_NE(rejection(tab).find("increasing"), std::string::npos);
  tab.set("Surface Tension Temperatures", Arr(std::vector<double>{1900.0, 2000.0}));
  tab.set("Surface Tension Values", Arr(std::vector<double>{1.5, -1.0}));
  EXPECT_NE(rejection(tab).find("Surface Tension Values"), std::string::npos);
  Teuchos::ParameterList none = tension(1e-5);
  none.remove("Surface Tension");
  EXPECT_NE(rejection(none).find("no surface tension"), std::string::npos);
  Teuchos::ParameterList both = tension(1e-5);
  both.set("Surface Tension Temperatures", Arr(std::vector<double>{1900.0, 2000.0}));
  both.set("Surface Tension Values", Arr(std::vector<double>{1.5, 1.4}));
  EXPECT_NE(rejection(both).find("both"), std::string::npos);
  // A table is interpolated linearly: sigma(1950 K) = 1.45 N/m gives the capillary step.
  tab.set("Surface Tension Values", Arr(std::vector<double>{1.5, 1.4}));
  const auto t = make(tab);
  OneNode n(1950.0);
  EXPECT_NEAR(t->stableStep(n.state()), std::sqrt(1.0 / (2 * kPi * 1.45)), 1e-12);
}
