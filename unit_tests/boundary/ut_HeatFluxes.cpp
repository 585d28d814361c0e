// Heat-flux modules built through the registry from XML-like lists: laser normalisation on fine grids of surface
// nodes (verification_formulas.md sec. 3.3), projected area on tilted and back-facing surfaces, scan paths
// (polyline, hatching, CSV), convection and radiation against hand values and finite differences, the prescribed
// flux's and prescribed temperature's selection, the volumetric source, the stationary path, and rejected inputs. Serial: every rank runs the same thing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Teuchos_Array.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultComm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>

#include "boundary/Hotm_HeatFlux.hpp"
#include "boundary/Hotm_ScanPath.hpp"

namespace {

using hotm::HeatFlux;
using hotm::ScanPath;
using Arr = Teuchos::Array<double>;

const double kPi = std::acos(-1.0);

Arr arr(const std::vector<double>& v) { return Arr(v); }

std::unique_ptr<HeatFlux> make(Teuchos::ParameterList p) {
  return hotm::Registry<HeatFlux>::instance().create(p, {"test.xml", {"HOTM", "Heat Fluxes", "Laser"}});
}

// The message of the error that creating `p` raises ("" if it is accepted).
std::string rejection(Teuchos::ParameterList p) {
  try {
    make(p);
  } catch (const hotm::InputError& e) {
    EXPECT_EQ(e.code(), hotm::ExitCode::Input);
    return e.what();
  }
  return "";
}

// A laser on for 1 s, at the origin at t = 0.5 s (it creeps by 2 nm): P = 100 W, A = 0.4, w = 50 um.
Teuchos::ParameterList laser(const std::string& type = "Gaussian Laser") {
  Teuchos::ParameterList p;
  p.set("Type", type);
  p.set("Power", 100.0);
  p.set("Absorptivity", 0.4);
  p.set("Beam Radius", 50e-6);
  p.set("Path Points", arr({-1e-9, 0, 0, 1e-9, 0, 0}));
  p.set("Path Speeds", arr({2e-9}));
  return p;
}

// Surface nodes on a grid of nu x nv cells of a plane through `origin` spanned by unit vectors eu, ev (cell
// centres, area du dv each), all with the same normal.
struct Surface {
  std::vector<double> x, n, area, T, heat, dheat;
  hotm::SurfaceState state(double time = 0.5) {
    heat.assign(area.size(), 0.0);
    dheat.assign(area.size(), 0.0);
    hotm::SurfaceState s;
    s.count = area.size();
    s.position = x.data();
    s.normal = n.data();
    s.area = area.data();
    s.temperature = T.empty() ? nullptr : T.data();
    s.time = time;
    return s;
  }
  double apply(const HeatFlux& f, double time = 0.5) {
    const hotm::SurfaceState s = state(time);
    f.addNodalHeat(s, heat.data(), dheat.data());
    return std::accumulate(heat.begin(), heat.end(), 0.0);
  }
};

Surface plane(int nu, double halfU, int nv, double halfV, const hotm::Vec3& eu, const hotm::Vec3& ev,
              const hotm::Vec3& normal, const hotm::Vec3& origin = {0, 0, 0}) {
  Surface g;
  const double du = 2 * halfU / nu, dv = 2 * halfV / nv;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double u = -halfU + (i + 0.5) * du, v = -halfV + (j + 0.5) * dv;
      for (int c = 0; c < 3; ++c) {
        g.x.push_back(origin[c] + u * eu[c] + v * ev[c]);
        g.n.push_back(normal[c]);
      }
      g.area.push_back(du * dv);
    }
  return g;
}

// 400 x 400 nodes, normal +z, covering the disc of radius `reach` around the origin.
Surface flatGrid(double reach) { return plane(400, reach, 400, reach, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}); }

TEST(HeatFluxes, AllFluxTypesRegistered) {
  const auto names = hotm::Registry<HeatFlux>::instance().typeNames();
  for (const char* t : {"Gaussian Laser", "Super-Gaussian Laser", "Convection", "Radiation", "Prescribed Flux",
                        "Uniform Flux", "Prescribed Temperature", "Volumetric Source", "Evaporation"})
    EXPECT_NE(std::find(names.begin(), names.end(), t), names.end()) << t;
}

TEST(HeatFluxes, GaussianTruncatedPowerOnPlane) {
  const double w = 50e-6, AP = 40.0;
  // verification_formulas.md sec. 3.3: fraction of A P inside R_t = w, 1.5 w, 2 w, 3 w (the default).
  const double ratio[] = {1.0, 1.5, 2.0, 3.0}, fraction[] = {0.864665, 0.988891, 0.999665, 0.99999998};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(1 - std::exp(-2 * ratio[k] * ratio[k]), fraction[k], 5e-7);
    Teuchos::ParameterList p = laser();
    if (k < 3) p.set("Truncation Ratio", ratio[k]);
    Surface g = flatGrid(1.02 * ratio[k] * w);
    EXPECT_NEAR(g.apply(*make(p)) / (AP * fraction[k]), 1.0, 1e-4) << "R_t = " << ratio[k] << " w";
  }
}

TEST(HeatFluxes, GaussianPeakAndProfile) {
  const double w = 50e-6, q0 = 2 * 40.0 / (kPi * w * w);
  Surface g;
  g.x = {0, 0, 0, w, 0, 0, 0, 0.5 * w, 7e-3, 3.1 * w, 0, 0};  // centre, r = w, r = w/2 (any height), outside 3 w
  g.n = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  g.area = {2e-12, 1e-12, 1e-12, 1e-12};
  g.apply(*make(laser()));
  EXPECT_NEAR(g.heat[0] / (q0 * 2e-12), 1.0, 1e-13);
  EXPECT_NEAR(g.heat[1] / (q0 * 1e-12), std::exp(-2.0), 1e-13);
  EXPECT_NEAR(g.heat[2] / (q0 * 1e-12), std::exp(-0.5), 1e-13);
  EXPECT_EQ(g.heat[3], 0.0);
  for (double d : g.dheat) EXPECT_EQ(d, 0.0);
}

TEST(HeatFluxes, GaussianTiltedPlaneUsesProjectedArea) {
  // Plane whose normal is 60 degrees from the (reversed) beam: n . (-d) = 1/2; it stretches the spot by 2 along u.
  const double w = 50e-6, s60 = std::sin(kPi / 3), c60 = 0.5;
  Surface g = plane(800, 2 * 3.06 * w, 400, 3.06 * w, {c60, 0, -s60}, {0, 1, 0}, {s60, 0, c60}, {0, 0, 2e-5});
  EXPECT_NEAR(g.apply(*make(laser())) / (40.0 * 0.99999998), 1.0, 1e-4);

  // The same with the beam along the tilted plane's inward normal: full area, the same total.
  Teuchos::ParameterList p = laser();
  p.set("Beam Direction", arr({-s60, 0, -c60}));
  Surface h = plane(400, 3.06 * w, 400, 3.06 * w, {c60, 0, -s60}, {0, 1, 0}, {s60, 0, c60});
  EXPECT_NEAR(h.apply(*make(p)) / (40.0 * 0.99999998), 1.0, 1e-4);
}

TEST(HeatFluxes, LaserSkipsNodesFacingAway) {
  const double w = 50e-6;
  Surface down = plane(40, w, 40, w, {1, 0, 0}, {0, 1, 0}, {0, 0, -1});
  EXPECT_EQ(down.apply(*make(laser())), 0.0);
  Surface side = plane(40, w, 40, w, {0, 1, 0}, {0, 0, 1}, {1, 0, 0});  // grazing: n . d = 0
  EXPECT_EQ(side.apply(*make(laser())), 0.0);
  Teuchos::ParameterList up = laser();
  up.set("Beam Direction", arr({0, 0, 2}));  // shining upwards (normalised) on the downward face
  EXPECT_GT(down.apply(*make(up)), 0.0);
}

TEST(HeatFluxes, SuperGaussianNormalisation) {
  // Closed form of the plane integral of exp(-2 (r/w)^p) 2 pi r dr against composite Simpson in r.
  const double w = 50e-6;
  for (double p : {2.0, 3.0, 4.0, 8.0}) {
    const int n = 20000;
    const double R = 4 * w, h = R / n;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
      const double r = i * h, f = std::exp(-2 * std::pow(r / w, p)) * 2 * kPi * r;
      sum += f * (i == 0 || i == n ? 1 : i % 2 ? 4 : 2);
    }
    const double closed = kPi * w * w * std::pow(2.0, 1 - 2 / p) * std::tgamma(2 / p) / p;
    EXPECT_NEAR(sum * h / 3 / closed, 1.0, 1e-10) << "p = " << p;
  }

  // p = 2 is the Gaussian, node by node.
  Surface a = flatGrid(3.06 * w), b = flatGrid(3.06 * w);
  Teuchos::ParameterList sg = laser("Super-Gaussian Laser");
  sg.set("Order", 2.0);
  a.apply(*make(laser()));
  b.apply(*make(sg));
  for (std::size_t i = 0; i < a.heat.size(); ++i) ASSERT_NEAR(b.heat[i], a.heat[i], 1e-12 * a.heat[0]) << i;

  // Higher orders absorb A P on a plane.
  for (double p : {4.0, 8.0}) {
    sg.set("Order", p);
    Surface g = flatGrid(3.06 * w);
    EXPECT_NEAR(g.apply(*make(sg)) / 40.0, 1.0, 1e-4) << "p = " << p;
  }
}

TEST(HeatFluxes, PolylineBeamPositionAndLaserState) {
  Teuchos::ParameterList p;
  p.set("Path Type", std::string("Polyline"));
  p.set("Path Start Time", 1e-3);
  p.set("Path Points", arr({0, 0, 0, 1e-3, 0, 0, 1e-3, 2e-3, 0, 0, 2e-3, 1e-4}));
  p.set("Path Speeds", arr({1.0, 0.5, 2.0}));
  p.set("Path Laser On", arr({1, 0, 1}));
  hotm::ParameterSchema schema;
  ScanPath::addSchema(schema);
  schema.validate(p, {});
  const ScanPath path(p);
  ASSERT_EQ(path.segments().size(), 3u);
  const double len3 = std::hypot(1e-3, 1e-4);
  EXPECT_DOUBLE_EQ(path.startTime(), 1e-3);
  EXPECT_NEAR(path.endTime(), 1e-3 + 1e-3 + 4e-3 + len3 / 2, 1e-15);

  auto expectAt = [&](double t, hotm::Vec3 c, bool on) {
    const ScanPath::Beam b = path.beamAt(t);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.centre[k], c[k], 1e-15) << "t = " << t << ", component " << k;
    EXPECT_EQ(b.on, on) << "t = " << t;
  };
  expectAt(0.0, {0, 0, 0}, false);               // before the start
  expectAt(1.5e-3, {0.5e-3, 0, 0}, true);        // half way along the first segment at 1 m/s
  expectAt(4e-3, {1e-3, 1e-3, 0}, false);        // the laser-off segment at 0.5 m/s
  expectAt(6e-3 + len3 / 4, {0.5e-3, 2e-3, 0.5e-4}, true);
  expectAt(1.0, {0, 2e-3, 1e-4}, false);         // after the end

  // Through the Gaussian: heat under the beam while on, none while off or after the end.
  Teuchos::ParameterList l = laser();
  l.remove("Path Points");
  l.remove("Path Speeds");
  l.setParameters(p);
  const auto f = make(l);
  Surface g;
  g.x = {0.5e-3, 0, 0, 1e-3, 1e-3, 0, 0, 2e-3, 1e-4};
  g.n = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  g.area = {1e-12, 1e-12, 1e-12};
  g.apply(*f, 1.5e-3);
  EXPECT_GT(g.heat[0], 0.0);
  g.apply(*f, 4e-3);
  EXPECT_EQ(g.heat[1], 0.0);
  g.apply(*f, 1.0);
  EXPECT_EQ(g.heat[2], 0.0);
  g.apply(*f, path.endTime() - 1e-9);
  EXPECT_GT(g.heat[2], 0.0);
}

TEST(HeatFluxes, HatchingPath) {
  ScanPath::Hatching h;
  h.start = {1e-3, 2e-3, 5e-4};
  h.length = 1e-3;
  h.spacing = 1e-4;
  h.count = 4;
  h.speed = 1.0;
  h.jumpSpeed = 2.0;
  const ScanPath meander = ScanPath::hatching(h, 0.5);
  const auto& s = meander.segments();
  ASSERT_EQ(s.size(), 7u);
  EXPECT_NEAR(meander.endTime(), 0.5 + 4 * 1e-3 / 1.0 + 3 * 1e-4 / 2.0, 1e-15);
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(s[k].laserOn, k % 2 == 0) << k;
    EXPECT_DOUBLE_EQ(s[k].speed, k % 2 == 0 ? 1.0 : 2.0);
    EXPECT_DOUBLE_EQ(s[k].start[2], 5e-4);
  }
  for (int hatch = 0; hatch < 4; ++hatch) {  // even hatches run +x, odd ones -x, each one spacing further in +y
    const auto& g = s[2 * hatch];
    EXPECT_NEAR(g.end[0] - g.start[0], hatch % 2 ? -1e-3 : 1e-3, 1e-15) << hatch;
    EXPECT_NEAR(g.start[1], 2e-3 + hatch * 1e-4, 1e-15) << hatch;
  }

  // One direction: every hatch +x, diagonal jumps back; at 90 degrees hatches run +y and step towards -x.
  h.bidirectional = false;
  const ScanPath raster = ScanPath::hatching(h);
  for (int hatch = 0; hatch < 4; ++hatch)
    EXPECT_NEAR(raster.segments()[2 * hatch].end[0] - raster.segments()[2 * hatch].start[0], 1e-3, 1e-15);
  EXPECT_NEAR(raster.endTime(), 4e-3 + 3 * std::hypot(1e-3, 1e-4) / 2.0, 1e-15);
  h.angleDegrees = 90;
  const ScanPath turned = ScanPath::hatching(h);
  const auto& r = turned.segments();
  EXPECT_NEAR(r[0].end[1] - r[0].start[1], 1e-3, 1e-15);
  EXPECT_NEAR(r[2].start[0] - r[0].start[0], -1e-4, 1e-15);

  // From XML through a laser.
  Teuchos::ParameterList p = laser();
  p.remove("Path Points");
  p.remove("Path Speeds");
  p.set("Path Type", std::string("Hatching"));
  p.set("Hatch Start", arr({0, 0, 0}));
  p.set("Hatch Length", 1e-3);
  p.set("Hatch Spacing", 1e-4);
  p.set("Hatch Count", 3);
  p.set("Hatch Speed", 1.0);
  p.set("Hatch Jump Speed", 2.0);
  EXPECT_EQ(rejection(p), "");
}

// The rejection of a laser reading its path from `file`.
std::string csvRejectionOf(const std::string& file) {
  Teuchos::ParameterList p = laser();
  p.remove("Path Points");
  p.remove("Path Speeds");
  p.set("Path Type", std::string("CSV File"));
  p.set("Path File", file);
  return rejection(p);
}

TEST(HeatFluxes, CsvPathEqualsXmlPath) {
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("hotm_ut_scan_path_" + std::to_string(::getpid()) + ".csv")).string();
  {
    std::ofstream out(file);
    out << "# a test path\nx,y,z,speed,laser_on\n0,0,0,,\n1e-3, 0, 0, 1.0, 1\n\n1e-3,2e-3,0,0.5,0\r\n"
           "0,2e-3,1e-4,2,1\n";
  }
  Teuchos::ParameterList xml;
  xml.set("Path Type", std::string("Polyline"));
  xml.set("Path Points", arr({0, 0, 0, 1e-3, 0, 0, 1e-3, 2e-3, 0, 0, 2e-3, 1e-4}));
  xml.set("Path Speeds", arr({1.0, 0.5, 2.0}));
  xml.set("Path Laser On", arr({1, 0, 1}));
  Teuchos::ParameterList csv;
  csv.set("Path Type", std::string("CSV File"));
  csv.set("Path File", file);
  hotm::ParameterSchema schema;
  ScanPath::addSchema(schema);
  schema.validate(xml, {});
  schema.validate(csv, {});
  const ScanPath a(xml), b(csv);
  ASSERT_EQ(a.segments().size(), b.segments().size());
  for (std::size_t k = 0; k < a.segments().size(); ++k) {
    const auto &s = a.segments()[k], &t = b.segments()[k];
    EXPECT_EQ(s.start, t.start);
    EXPECT_EQ(s.end, t.end);
    EXPECT_EQ(s.speed, t.speed);
    EXPECT_EQ(s.laserOn, t.laserOn);
    EXPECT_EQ(s.endTime, t.endTime);
  }

  // Bad files name the file and line.
  auto csvRejection = [&](const std::string& text) {
    std::ofstream(file) << text;
    return csvRejectionOf(file);
  };
  EXPECT_NE(csvRejection("0,0,0,1,1\n1e-3,0,0,0,1\n").find("line 2: speed 0 must be > 0"), std::string::npos);
  EXPECT_NE(csvRejection("0,0,0,1,1\n1e-3,0,0,1\n").find("line 2 has 4 columns"), std::string::npos);
  EXPECT_NE(csvRejection("0,0,0,1,1\n1e-3,0,zero,1,1\n").find("column 'z'"), std::string::npos);
  EXPECT_NE(csvRejection("0,0,0,1,1\n1e-3,0,0,1,0.5\n").find("laser_on"), std::string::npos);
  EXPECT_NE(csvRejection("x,y,z,speed,laser_on\n0,0,0,1,1\n").find("at least 2"), std::string::npos);
  std::remove(file.c_str());
  const std::string m = csvRejectionOf(file);
  EXPECT_NE(m.find("'Path File': cannot open scan path file '" + file + "'"), std::string::npos) << m;
}

TEST(HeatFluxes, BadLaserInputsNameTheParameter) {
  struct Case {
    const char* parameter;
    std::function<void(Teuchos::ParameterList&)> edit;
  };
  const std::vector<Case> cases = {
      {"Path Speeds", [](auto& p) { p.set("Path Speeds", arr({0.0})); }},
      {"Path Speeds", [](auto& p) { p.set("Path Speeds", arr({-1.0})); }},
      {"Path Points", [](auto& p) { p.set("Path Points", arr({0, 0, 0})); }},
      {"Path Points", [](auto& p) { p.set("Path Points", arr({0, 0, 0, 1, 0})); }},
      {"Path Points", [](auto& p) { p.set("Path Points", arr({0, 0, 0, 0, 0, 0})); }},  // zero-length segment
      {"Path Points", [](auto& p) { p.remove("Path Points"); }},
      {"Path Speeds", [](auto& p) { p.set("Path Speeds", arr({1.0, 1.0})); }},
      {"Path Laser On", [](auto& p) { p.set("Path Laser On", arr({1, 0})); }},
      {"Path Laser On", [](auto& p) { p.set("Path Laser On", arr({0.5})); }},
      {"Absorptivity", [](auto& p) { p.set("Absorptivity", 1.2); }},
      {"Beam Radius", [](auto& p) { p.set("Beam Radius", 0.0); }},
      {"Beam Direction", [](auto& p) { p.set("Beam Direction", arr({0, -1})); }},
      {"Beam Direction", [](auto& p) { p.set("Beam Direction", arr({0, 0, 0})); }},
      {"Path Type", [](auto& p) { p.set("Path Type", std::string("Spiral")); }},
      {"Hatch Length", [](auto& p) {
         p.set("Path Type", std::string("Hatching"));
         p.set("Hatch Start", arr({0, 0, 0}));
       }},
      {"Hatch Jump Speed", [](auto& p) { p.set("Hatch Jump Speed", 0.0); }},
      {"Path File", [](auto& p) { p.set("Path Type", std::string("CSV File")); }},
  };
  for (const Case& c : cases) {
    Teuchos::ParameterList p = laser();
    c.edit(p);
    const std::string m = rejection(p);
    EXPECT_NE(m.find(c.parameter), std::string::npos) << c.parameter << ":\n" << m;
    EXPECT_NE(m.find("HOTM -> Heat Fluxes -> Laser"), std::string::npos) << m;
  }
  Teuchos::ParameterList sg = laser("Super-Gaussian Laser");
  EXPECT_NE(rejection(sg).find("Order"), std::string::npos);
  sg.set("Order", 1.5);
  EXPECT_NE(rejection(sg).find("Order"), std::string::npos);
}

// Central difference of node i's heat with respect to its temperature.
double centralDifference(const HeatFlux& f, Surface g, std::size_t i) {
  const double h = 1e-5 * g.T[i];
  g.T[i] += h;
  g.apply(f);
  const double up = g.heat[i];
  g.T[i] -= 2 * h;
  g.apply(f);
  return (up - g.heat[i]) / (2 * h);
}

TEST(HeatFluxes, ConvectionValuesAndDerivative) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Convection"));
  p.set("Heat Transfer Coefficient", 25.0);
  p.set("Ambient Temperature", 300.0);
  const auto f = make(p);
  Surface g;
  g.x.assign(9, 0.0);
  g.n = {0, 0, 1, 1, 0, 0, 0, -1, 0};
  g.area = {1e-6, 2e-6, 3e-6};
  g.T = {1300, 300, 250};
  g.apply(*f);
  EXPECT_DOUBLE_EQ(g.heat[0], -25.0 * 1000 * 1e-6);  // -0.025 W
  EXPECT_DOUBLE_EQ(g.heat[1], 0.0);
  EXPECT_DOUBLE_EQ(g.heat[2], 25.0 * 50 * 3e-6);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(g.dheat[i], -25.0 * g.area[i]);
    EXPECT_NEAR(centralDifference(*f, g, i), g.dheat[i], 1e-8 * std::abs(g.dheat[i]));
  }
  p.set("Heat Transfer Coefficient", -1.0);
  EXPECT_NE(rejection(p).find("Heat Transfer Coefficient"), std::string::npos);
}

TEST(HeatFluxes, RadiationValuesAndDerivative) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Radiation"));
  p.set("Emissivity", 0.4);
  p.set("Ambient Temperature", 300.0);
  const auto f = make(p);
  Surface g;
  g.x.assign(6, 0.0);
  g.n = {0, 0, 1, 0, 0, 1};
  g.area = {1e-6, 4e-6};
  g.T = {2000, 300};
  g.apply(*f);
  // 0.4 * 5.670374419e-8 * (300^4 - 2000^4) * 1e-6 = -0.3627... W; at ambient nothing.
  const double es = 0.4 * 5.670374419e-8;
  EXPECT_NEAR(g.heat[0], es * (8.1e9 - 1.6e13) * 1e-6, 1e-15);
  EXPECT_NEAR(g.heat[0], -0.36272, 1e-5);
  EXPECT_NEAR(g.heat[1], 0.0, 1e-18);
  EXPECT_NEAR(g.dheat[0], -4 * es * 8e9 * 1e-6, 1e-15);  // -7.2566e-4 W/K
  EXPECT_NEAR(g.dheat[1], -4 * es * 2.7e7 * 4e-6, 1e-18);
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_NEAR(centralDifference(*f, g, i), g.dheat[i], 1e-8 * std::abs(g.dheat[i]));
  p.set("Emissivity", 1.1);
  EXPECT_NE(rejection(p).find("Emissivity"), std::string::npos);
}

TEST(HeatFluxes, EvaporationValuesAndDerivative) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Evaporation"));
  p.set("Latent Heat of Vaporization", 8.88e6);
  p.set("Molar Mass", 0.0459);
  p.set("Boiling Temperature", 3315.0);
  const auto f = make(p);
  Surface g;
  g.x.assign(9, 0.0);
  g.n = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  g.area = {1e-10, 1e-10, 2e-10};
  g.T = {3315, 4000, 1000};
  g.apply(*f);
  // At the boiling point p_sat = p_amb: mdot = 0.82 * 101325 * sqrt(M / (2 pi R T_b)) = 42.77 kg/(m^2 s)
  // (hand value), q = L_v mdot = 3.798e8 W/m^2.
  const double R = 8.314462618, pi = 3.14159265358979323846;
  const double mdotB = 0.82 * 101325.0 * std::sqrt(0.0459 / (2 * pi * R * 3315.0));
  EXPECT_NEAR(mdotB, 42.77, 0.01);  // hand value
  EXPECT_NEAR(g.heat[0], -8.88e6 * mdotB * 1e-10, 1e-12 * 8.88e6 * mdotB * 1e-10);
  // Clausius-Clapeyron at 4000 K: p_sat / p_amb = exp(L_v M / R (1/3315 - 1/4000)).
  const double ratio = std::exp(8.88e6 * 0.0459 / R * (1 / 3315.0 - 1 / 4000.0));
  EXPECT_NEAR(g.heat[1] / g.heat[0], ratio * std::sqrt(3315.0 / 4000.0), 1e-12 * ratio);
  EXPECT_LT(std::abs(g.heat[2]), 1e-12 * std::abs(g.heat[0]));  // negligible far below boiling
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(centralDifference(*f, g, i), g.dheat[i], 1e-6 * std::abs(g.dheat[i]) + 1e-300);
  EXPECT_LT(g.dheat[1], 0.0);
  p.set("Recondensation Fraction", 1.0);
  EXPECT_NE(rejection(p).find("Recondensation Fraction"), std::string::npos);
}

TEST(HeatFluxes, PrescribedFluxSelection) {
  Surface g;  // nodes: top centre, top outside the box, side (+x) inside the box
  g.x = {0, 0, 1e-3, 5e-3, 0, 1e-3, 1e-3, 0, 0};
  g.n = {0, 0, 1, 0, 0, 1, 1, 0, 0};
  g.area = {0.5, 0.5, 1.0};
  Teuchos::ParameterList p;
  p.set("Type", std::string("Prescribed Flux"));
  p.set("Flux", 2.0);
  g.apply(*make(p));
  EXPECT_EQ(g.heat, std::vector<double>({1.0, 1.0, 2.0}));  // no criterion: everywhere

  p.set("Box Lower", arr({-1e-3, -1e-3, -1e-3}));
  p.set("Box Upper", arr({1e-3, 1e-3, 1e-3}));  // inclusive: the side node at x = 1e-3 is in
  g.apply(*make(p));
  EXPECT_EQ(g.heat, std::vector<double>({1.0, 0.0, 2.0}));

  p.set("Normal Direction", arr({0, 0, 5}));
  p.set("Normal Max Angle", 0.0);
  g.apply(*make(p));
  EXPECT_EQ(g.heat, std::vector<double>({1.0, 0.0, 0.0}));
  p.set("Normal Max Angle", 90.0);  // the side node's normal is exactly 90 degrees off
  g.apply(*make(p));
  EXPECT_EQ(g.heat, std::vector<double>({1.0, 0.0, 2.0}));

  p.set("Start Time", 1.0);
  p.set("End Time", 2.0);
  const auto f = make(p);
  EXPECT_EQ(g.apply(*f, 0.5), 0.0);
  EXPECT_EQ(g.apply(*f, 1.0), 3.0);
  EXPECT_EQ(g.apply(*f, 2.0), 0.0);

  Teuchos::ParameterList bad = p;
  bad.set("Box Upper", arr({1e-3, -2e-3, 1e-3}));
  EXPECT_NE(rejection(bad).find("Box Upper"), std::string::npos);
  bad = p;
  bad.remove("Normal Max Angle");
  EXPECT_NE(rejection(bad).find("Normal Max Angle"), std::string::npos);
  bad = p;
  bad.set("End Time", 1.0);
  EXPECT_NE(rejection(bad).find("End Time"), std::string::npos);
  bad = p;
  bad.set("Box Lower", arr({0, 0}));
  EXPECT_NE(rejection(bad).find("Box Lower"), std::string::npos);
}

TEST(HeatFluxes, PrescribedTemperatureSelectionAndRamp) {
  Surface g;  // nodes: top centre, top outside the box, side (+x) inside the box
  g.x = {0, 0, 1e-3, 5e-3, 0, 1e-3, 1e-3, 0, 0};
  g.n = {0, 0, 1, 0, 0, 1, 1, 0, 0};
  g.area = {0.5, 0.5, 1.0};
  Teuchos::ParameterList p;
  p.set("Type", std::string("Prescribed Temperature"));
  p.set("Temperature", 400.0);
  p.set("Temperature Rate", 100.0);
  p.set("Box Lower", arr({-1e-3, -1e-3, -1e-3}));
  p.set("Box Upper", arr({1e-3, 1e-3, 1e-3}));
  p.set("Normal Direction", arr({0, 0, 1}));
  p.set("Normal Max Angle", 10.0);
  p.set("Start Time", 1.0);
  const auto f = make(p);
  EXPECT_TRUE(f->prescribesTemperature());
  const double nan = std::nan("");
  std::vector<double> fixed(3, nan);
  f->prescribeTemperature(g.state(0.5), fixed.data());  // before the window: nothing
  EXPECT_TRUE(std::isnan(fixed[0]) && std::isnan(fixed[1]) && std::isnan(fixed[2]));
  f->prescribeTemperature(g.state(1.5), fixed.data());
  EXPECT_DOUBLE_EQ(fixed[0], 450.0);  // 400 + 100 K/s * 0.5 s
  EXPECT_TRUE(std::isnan(fixed[1]) && std::isnan(fixed[2]));
  EXPECT_EQ(g.apply(*f, 1.5), 0.0);  // no heat of its own: the solver counts the constraint's
  Teuchos::ParameterList bad = p;
  bad.set("Temperature", -1.0);
  EXPECT_NE(rejection(bad).find("Temperature"), std::string::npos);
  bad = p;
  bad.set("Projected Area", true);  // not a parameter of this type
  EXPECT_NE(rejection(bad).find("Projected Area"), std::string::npos);
  // A type without the constraint says so.
  Teuchos::ParameterList q;
  q.set("Type", std::string("Uniform Flux"));
  q.set("Flux", 1.0);
  EXPECT_FALSE(make(q)->prescribesTemperature());
}

TEST(HeatFluxes, VolumetricSourceBoxAndWindow) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Volumetric Source"));
  p.set("Power Density", 1e12);
  p.set("Box Lower", arr({0, 0, 0}));
  p.set("Box Upper", arr({1e-3, 1e-3, 1e-3}));
  p.set("End Time", 1.0);
  const auto f = make(p);
  std::vector<double> x = {5e-4, 5e-4, 5e-4, 2e-3, 5e-4, 5e-4}, v = {1e-12, 2e-12}, heat(2, 0.0);
  hotm::PointState ps;
  ps.count = 2;
  ps.position = x.data();
  ps.volume = v.data();
  ps.time = 0.5;
  f->addPointHeat(ps, heat.data());
  EXPECT_DOUBLE_EQ(heat[0], 1.0);  // 1e12 W/m^3 * 1e-12 m^3
  EXPECT_EQ(heat[1], 0.0);         // outside the box
  ps.time = 1.0;                   // the window is closed at End Time
  f->addPointHeat(ps, heat.data());
  EXPECT_DOUBLE_EQ(heat[0], 1.0);
  Teuchos::ParameterList bad = p;
  bad.remove("Power Density");
  EXPECT_NE(rejection(bad).find("Power Density"), std::string::npos);
}

TEST(HeatFluxes, StationaryPathStaysAndSwitchesOff) {
  Teuchos::ParameterList p;
  p.set("Path Type", std::string("Stationary"));
  p.set("Path Points", arr({1e-4, 2e-4, 3e-4}));
  p.set("Dwell Time", 2e-3);
  p.set("Path Start Time", 1e-3);
  Teuchos::ParameterList full = laser();
  full.remove("Path Speeds");
  for (auto it = p.begin(); it != p.end(); ++it) full.setEntry(p.name(it), p.entry(it));
  const auto f = make(full);  // accepted through the laser schema
  const ScanPath path(full);
  EXPECT_FALSE(path.beamAt(0.5e-3).on);
  const auto b = path.beamAt(2e-3);
  EXPECT_TRUE(b.on);
  EXPECT_EQ(b.centre[0], 1e-4);
  EXPECT_EQ(b.centre[1], 2e-4);
  EXPECT_EQ(b.centre[2], 3e-4);
  EXPECT_FALSE(path.beamAt(3e-3).on);
  Teuchos::ParameterList bad = full;
  bad.set("Path Points", arr({0, 0, 0, 1, 1, 1}));
  EXPECT_NE(rejection(bad).find("exactly one point"), std::string::npos);
  bad = full;
  bad.remove("Dwell Time");
  EXPECT_NE(rejection(bad).find("Dwell Time"), std::string::npos);
}

TEST(HeatFluxes, StepAveragedLoadsDepositTheStepsEnergy) {
  // A beam on from t = 0 to 1 ms moving 100 um along x on a plane: a step [0.8, 1.2] ms is half on, so it gets
  // half the absorbed power (a right-end sample would give none); a step inside moves the beam by 40 um and
  // still deposits A P.
  Teuchos::ParameterList p = laser();
  p.set("Path Points", arr({-50e-6, 0, 0, 50e-6, 0, 0}));
  p.set("Path Speeds", arr({0.1}));
  const auto f = make(p);
  Surface g = flatGrid(400e-6);
  hotm::SurfaceState s = g.state(1.2e-3);
  s.stepStart = 0.8e-3;
  f->addNodalHeat(s, g.heat.data(), g.dheat.data());
  const double half = std::accumulate(g.heat.begin(), g.heat.end(), 0.0);
  EXPECT_NEAR(half, 0.5 * 40.0, 40.0 * 1e-6);
  s = g.state(0.6e-3);
  s.stepStart = 0.2e-3;
  f->addNodalHeat(s, g.heat.data(), g.dheat.data());
  EXPECT_NEAR(std::accumulate(g.heat.begin(), g.heat.end(), 0.0), 40.0, 40.0 * 1e-6);
  EXPECT_EQ(g.apply(*f, 1.2e-3), 0.0);  // instantaneous (no step start): off at 1.2 ms

  Teuchos::ParameterList q;  // a flux window [1, 2) s and a step [1.5, 2.5] s: half of it
  q.set("Type", std::string("Prescribed Flux"));
  q.set("Flux", 2.0);
  q.set("Start Time", 1.0);
  q.set("End Time", 2.0);
  Surface one;
  one.x = {0, 0, 0};
  one.n = {0, 0, 1};
  one.area = {1.0};
  hotm::SurfaceState t = one.state(2.5);
  t.stepStart = 1.5;
  make(q)->addNodalHeat(t, one.heat.data(), one.dheat.data());
  EXPECT_DOUBLE_EQ(one.heat[0], 1.0);
}

}  // namespace

namespace {
// A plane (2 um cells over +-150 um, normal +z) and a sphere of radius 20 um whose bottom is 5 um above it
// (Fibonacci points, equal areas, radial normals): the sphere's shadow on the plane is a disc of 20 um. On
// several ranks the nodes are dealt out round-robin, so that shadows fall across ranks.
struct SphereOverPlane {
  Surface g;
  std::vector<char> mine;
  std::size_t planeNodes = 0;
  SphereOverPlane(int rank, int size) {
    Surface all = plane(150, 150e-6, 150, 150e-6, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
    planeNodes = all.area.size();
    const int ns = 4000;
    const double R = 20e-6, zc = 25e-6, golden = kPi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < ns; ++k) {
      const double z = 1.0 - (2.0 * k + 1.0) / ns, r = std::sqrt(1.0 - z * z), phi = golden * k;
      const double nx = r * std::cos(phi), ny = r * std::sin(phi);
      for (double c : {R * nx, R * ny, zc + R * z}) all.x.push_back(c);
      for (double c : {nx, ny, z}) all.n.push_back(c);
      all.area.push_back(4 * kPi * R * R / ns);
    }
    for (std::size_t i = 0; i < all.area.size(); ++i) {
      mine.push_back(static_cast<int>(i % static_cast<std::size_t>(size)) == rank);
      if (!mine.back()) continue;
      for (int c = 0; c < 3; ++c) {
        g.x.push_back(all.x[3 * i + c]);
        g.n.push_back(all.n[3 * i + c]);
      }
      g.area.push_back(all.area[i]);
    }
  }
};
}  // namespace

TEST(HeatFluxes, LaserShadows) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const double AP = 40.0;
  SphereOverPlane sp(comm->getRank(), comm->getSize());
  const auto total = [&](HeatFlux& f, bool shadows) {
    if (shadows) f.updateGeometry(sp.g.state(), *comm);
    double local = sp.g.apply(f), global = 0;
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, local, Teuchos::outArg(global));
    return global;
  };
  // Every facing node lit: the plane's A P (the truncation at 150 um = 3 w loses 1.5e-8) plus what the sphere
  // intercepts, the beam's power inside r = R: A P (1 - exp(-2 R^2 / w^2)) = 10.95 W.
  Teuchos::ParameterList p = laser();
  auto f = make(p);
  const double unshadowed = total(*f, false);
  EXPECT_NEAR(unshadowed / (AP * (2.0 - std::exp(-2.0 * 0.16))), 1.0, 0.01);
  // With the shadows: what crosses the plane z = const above everything, A P, to the resolution of the
  // silhouettes (1%).
  const double shadowed = total(*f, true);
  EXPECT_NEAR(shadowed / AP, 1.0, 0.01) << "unshadowed " << unshadowed;
  // Under the sphere the plane is dark, outside its shadow lit; the sphere's upper half lit, its lower half not
  // facing the beam.
  const std::vector<double> lit = sp.g.heat;
  Teuchos::ParameterList q = laser();
  q.set("Shadowing", false);
  auto g = make(q);
  EXPECT_DOUBLE_EQ(total(*g, true), unshadowed);  // Shadowing false: updateGeometry changes nothing
  for (std::size_t i = 0; i < lit.size(); ++i) {
    const double* x = &sp.g.x[3 * i];
    const double r = std::hypot(x[0], x[1]);
    if (x[2] == 0 && r < 17e-6) {
      EXPECT_EQ(lit[i], 0.0) << "plane node at r = " << r;
    }
    if (x[2] == 0 && r > 25e-6) {
      EXPECT_EQ(lit[i], sp.g.heat[i]) << "plane node at r = " << r;
    }
    if (x[2] > 27e-6 && sp.g.n[3 * i + 2] > 0.3) {
      EXPECT_EQ(lit[i], sp.g.heat[i]) << "sphere node at z = " << x[2];
    }
  }
  // A plane alone: every node is lit, the same bits as without shadows.
  Surface flat = flatGrid(150e-6);
  auto h = make(laser());
  const double before = flat.apply(*h);
  h->updateGeometry(flat.state(), *Teuchos::DefaultComm<int>::getComm());
  EXPECT_EQ(flat.apply(*h), before);
}
