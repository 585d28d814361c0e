// The powder-bed mesher: the particle CSV reader's errors (file, line, column), the contact caps, the "Powder Bed"
// geometry (bodies, shared nodes, the gap kept, volumes) and the graded Box (sizes near and far from the target).
#include <gtest/gtest.h>
#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/Hotm_Error.hpp"
#include "mesh/Hotm_ContactCuts.hpp"
#include "mesh/Hotm_GeometrySource.hpp"
#include "mesh/Hotm_GmshGenerator.hpp"
#include "mesh/Hotm_MeshQuality.hpp"
#include "mesh/Hotm_MeshSizeField.hpp"
#include "mesh/Hotm_MeshTopology.hpp"
#include "powder/Hotm_ParticleCsv.hpp"

using hotm::TetMesh;

namespace {

const char* kHeader = "id,sphere,x_m,y_m,z_m,radius_m,inner_radius_m,qw,qx,qy,qz\n";

// A file in a per-process temporary directory (unit tests also run on 2 ranks at once).
std::string writeFile(const std::string& name, const std::string& text) {
  const std::string dir = "/tmp/hotm_ut_powderbed_" + std::to_string(getpid());
  (void)system(("mkdir -p " + dir).c_str());
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

Teuchos::Array<double> arr(std::initializer_list<double> v) { return Teuchos::Array<double>(v.begin(), v.end()); }

hotm::InputContext context(const std::string& file) {
  hotm::InputContext ctx;
  ctx.file = file;
  ctx.path = {"HOTM", "Geometry", "Powder"};
  return ctx;
}

template <class F>
void expectMessage(F&& f, hotm::ExitCode code, const std::vector<std::string>& needles) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const hotm::Error& e) {
    EXPECT_EQ(int(e.code()), int(code)) << e.what();
    for (const auto& n : needles) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << "'" << n << "' not in: " << e.what();
  }
}

void expectCsvError(const std::string& rows, long line, int column, const std::string& needle) {
  const std::string path = writeFile("bad.csv", std::string(kHeader) + rows);
  try {
    hotm::powder::readParticleCsv(path);
    ADD_FAILURE() << "no error for rows:\n" << rows;
  } catch (const hotm::powder::ParticleCsvError& e) {
    EXPECT_EQ(e.line, line) << e.what();
    EXPECT_EQ(e.column, column) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// The Powder Bed list of the tests: particles file, substrate [-60, 60] x [-50, 50] x [-40, 0] um.
Teuchos::ParameterList bedList(const std::string& csv) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Powder Bed"));
  p.set("Particles File", csv);
  Teuchos::ParameterList& s = p.sublist("Substrate");
  s.set("Lower Corner", arr({-60e-6, -50e-6, -40e-6}));
  s.set("Upper Corner", arr({60e-6, 50e-6, 0}));
  s.set("Bottom Element Size", 20e-6);
  return p;
}

TetMesh buildBed(Teuchos::ParameterList p, const std::string& file) {
  const hotm::InputContext ctx = context(file);
  auto source = hotm::Registry<hotm::GeometrySource>::instance().create(p, ctx);
  return source->build("Powder", ctx);
}

double sphereVolume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4e", v);
  return buf;
}

}  // namespace

TEST(ParticleCsv, ReadsSpheresClumpsAndHollowSpheres) {
  const std::string path = writeFile("good.csv", std::string("# comment\n\n") + kHeader +
                                                     "7,0,1e-5,2e-5,3e-5,1.5e-5,0,1,0,0,0\n"
                                                     "8,0,0,0,0,1e-5,0,0.6,0.8,0,0\n"
                                                     "8,1,1e-5,0,0,1e-5,0,0.6,0.8,0,0\n"
                                                     "9,0,0,0,5e-5,2e-5,1e-5,1,0,0,0\r\n");
  const hotm::powder::ParticleBed bed = hotm::powder::readParticleCsv(path);
  ASSERT_EQ(bed.particles.size(), 3u);
  EXPECT_EQ(bed.particles[0].id, 7);
  EXPECT_EQ(bed.particles[0].spheres[0].center[1], 2e-5);
  EXPECT_EQ(bed.particles[1].spheres.size(), 2u);
  EXPECT_EQ(bed.particles[1].orientation[1], 0.8);
  EXPECT_EQ(bed.particles[2].spheres[0].innerRadius, 1e-5);
}

TEST(ParticleCsv, ErrorsNameLineAndColumn) {
  const std::string ok = "1,0,0,0,0,1e-5,0,1,0,0,0\n";
  expectCsvError(ok + "2,0,0,0,abc,1e-5,0,1,0,0,0\n", 3, 5, "(z_m): 'abc' is not a number");
  expectCsvError("1,0,0,0,0,-1e-5,0,1,0,0,0\n", 2, 6, "(radius_m): radius -1e-5 m is not positive");
  expectCsvError("1,0,0,0,0,1e-5,1e-5,1,0,0,0\n", 2, 7, "inner radius 1e-5 m is not in [0, radius");
  expectCsvError("1,0,0,0,0,1e-5,0,1,0,0\n", 2, 0, "the row has 10 values");
  expectCsvError("1,0,0,0,0,1e-5,0,1,0,0,0.5\n", 2, 8, "has norm");
  expectCsvError(ok + "1,2,0,0,0,1e-5,0,1,0,0,0\n", 3, 2, "sphere 2 of particle 1 follows sphere 0");
  expectCsvError(ok + "2,0,0,0,0,1e-5,0,1,0,0,0\n1,1,0,0,0,1e-5,0,1,0,0,0\n", 4, 1, "appears again");
  expectCsvError("1,0,0,0,inf,1e-5,0,1,0,0,0\n", 2, 5, "is not finite");
  const std::string noHeader = writeFile("nohead.csv", "id,sphere,x,y,z\n");
  expectMessage([&] { hotm::powder::readParticleCsv(noHeader); }, hotm::ExitCode::Input, {"line 1", "the header is"});
  expectMessage([&] { hotm::powder::readParticleCsv("/nonexistent/particles.csv"); }, hotm::ExitCode::Input,
                {"/nonexistent/particles.csv", "cannot be opened"});
}

// Two touching spheres and one resting on the floor: the cut faces are exactly the gap apart.
TEST(ContactCuts, TouchingPairsAndFloorKeepTheGap) {
  hotm::powder::ParticleBed bed;
  bed.particles.resize(2);
  bed.particles[0].id = 1;
  bed.particles[0].spheres = {{{0, 0, 1.0}, 1.0, 0}};
  bed.particles[1].id = 2;
  // Sphere 2 touches sphere 1 exactly; its bottom is 0.029 above the floor, more than the gap.
  bed.particles[1].spheres = {{{2.5, 0, 1.6}, std::hypot(2.5, 0.6) - 1.0, 0}};
  hotm::ContactSettings st;
  st.gap = 0.02;
  st.minCapFraction = 0.0;
  st.substrate = true;
  st.substrateTop = 0.0;
  st.substrateLower = {-10, -10};
  st.substrateUpper = {10, 10};
  const hotm::ContactCuts c = hotm::findContactCuts(bed, st);
  EXPECT_EQ(c.pairCuts, 1);
  EXPECT_EQ(c.substrateCuts, 1);
  ASSERT_EQ(c.cuts[0].size(), 2u);
  const hotm::ParticleCut& a = c.cuts[0][0];
  const hotm::ParticleCut& b = c.cuts[1][0];
  double sep = 0;
  for (int k = 0; k < 3; ++k) sep += (b.point[k] - a.point[k]) * a.normal[k];
  EXPECT_NEAR(sep, st.gap, 1e-12);
  EXPECT_NEAR(a.normal[0] + b.normal[0], 0, 1e-15);
  EXPECT_NEAR(c.cuts[0][1].point[2], st.gap, 1e-12);  // the floor cut at z = top + gap
  EXPECT_EQ(c.cuts[0][1].normal[2], -1.0);
}

TEST(ContactCuts, TooMuchOverlapAndSunkParticlesAreErrors) {
  hotm::powder::ParticleBed bed;
  bed.particles.resize(2);
  bed.particles[0].id = 1;
  bed.particles[0].spheres = {{{0, 0, 2}, 1.0, 0}};
  bed.particles[1].id = 2;
  bed.particles[1].spheres = {{{1.8, 0, 2}, 1.0, 0}};  // overlap 0.2 = 20% of the radius
  hotm::ContactSettings st;
  st.gap = 0.01;
  EXPECT_THROW(hotm::findContactCuts(bed, st), hotm::ContactError);
  st.maxOverlap = 0.25;
  EXPECT_NO_THROW(hotm::findContactCuts(bed, st));
  bed.particles[1].spheres[0].center = {5, 0, 0.5};  // centre 0.5 above the top, radius 1: sunk by half its radius
  st.substrate = true;
  st.substrateLower = {-10, -10};
  st.substrateUpper = {10, 10};
  try {
    hotm::findContactCuts(bed, st);
    ADD_FAILURE() << "no error";
  } catch (const hotm::ContactError& e) {
    EXPECT_NE(e.problem.find("particle 2 (sphere 0) reaches 0.5 m below the substrate top"), std::string::npos) << e.problem;
  }
}

// A small bed: two touching spheres, a two-sphere clump and a hollow sphere, all on the substrate.
TEST(PowderBedGeometry, BodiesVolumesAndTheGap) {
  const double r = 12e-6;
  const std::string csv = writeFile("bed.csv", std::string(kHeader) +
                                                   "1,0,-30e-6,0,12e-6,12e-6,0,1,0,0,0\n"
                                                   "2,0,-6e-6,0,12e-6,12e-6,0,1,0,0,0\n"
                                                   "3,0,20e-6,-10e-6,10e-6,10e-6,0,1,0,0,0\n"
                                                   "3,1,32e-6,-10e-6,10e-6,10e-6,0,1,0,0,0\n"
                                                   "4,0,10e-6,25e-6,12e-6,12e-6,5e-6,1,0,0,0\n");
  const TetMesh m = buildBed(bedList(csv), csv);
  const hotm::Bodies bodies = hotm::findConnectedBodies(m);
  EXPECT_EQ(bodies.count, 4 + 1);  // particles + substrate: no node shared across bodies
  ASSERT_EQ(m.regionNames.size(), 2u);

  // Volumes: the particles as listed (a two-sphere clump: two balls minus their lens) and the substrate block.
  const double lens = [] {  // two spheres of radius a at distance d: pi (4a + d)(2a - d)^2 / 12
    const double a = 10e-6, d = 12e-6;
    return M_PI * (4 * a + d) * (2 * a - d) * (2 * a - d) / 12.0;
  }();
  const double particles = 2 * sphereVolume(r) + 2 * sphereVolume(10e-6) - lens + sphereVolume(r) - sphereVolume(5e-6);
  const double substrate = 120e-6 * 100e-6 * 40e-6;
  double vParticles = 0, vSubstrate = 0;
  const int substrateRegion = m.regionNames[0] == "Substrate" ? 0 : 1;
  for (std::int64_t t = 0; t < m.numTets(); ++t) {
    const std::int64_t* n = &m.tets[4 * t];
    const double* x = m.coords.data();
    const double v = hotm::signedTetVolume(x + 3 * n[0], x + 3 * n[1], x + 3 * n[2], x + 3 * n[3]);
    (m.tetRegion[t] == substrateRegion ? vSubstrate : vParticles) += v;
  }
  const double errParticles = (vParticles - particles) / particles;
  const double errAll = (vParticles + vSubstrate - particles - substrate) / (particles + substrate);
  RecordProperty("particle_volume_error", sci(errParticles));
  RecordProperty("total_volume_error", sci(errAll));
  EXPECT_LT(std::abs(errAll), 0.02);
  EXPECT_LT(std::abs(errParticles), 0.02);  // the stricter figure: the substrate box is exact
  EXPECT_NEAR(vSubstrate, substrate, 1e-9 * substrate);

  // The gap: no two nodes of different bodies closer than the contact gap (1% of the smallest radius, 0.1 um).
  std::vector<int> nodeBody(std::size_t(m.numNodes()), -1);
  for (std::int64_t t = 0; t < m.numTets(); ++t)
    for (int a = 0; a < 4; ++a) nodeBody[std::size_t(m.tets[4 * t + a])] = bodies.tetBody[t];
  const hotm::BoundaryFaces faces = hotm::findBoundaryFaces(m);
  std::vector<std::int64_t> surface(faces.nodes.begin(), faces.nodes.end());
  std::sort(surface.begin(), surface.end());
  surface.erase(std::unique(surface.begin(), surface.end()), surface.end());
  double closest = 1e300;
  for (std::size_t i = 0; i < surface.size(); ++i)
    for (std::size_t j = i + 1; j < surface.size(); ++j) {
      const std::int64_t a = surface[i], b = surface[j];
      if (nodeBody[a] == nodeBody[b]) continue;
      closest = std::min(closest, std::hypot(m.coords[3 * a] - m.coords[3 * b], m.coords[3 * a + 1] - m.coords[3 * b + 1],
                                             m.coords[3 * a + 2] - m.coords[3 * b + 2]));
    }
  RecordProperty("closest_nodes_of_different_bodies_m", sci(closest));
  EXPECT_GE(closest, 0.999 * 0.01 * 10e-6);

  // Quality and the run-log lines.
  EXPECT_GT(hotm::meshQuality(m).worst, 0.1);
  ASSERT_GE(m.report.size(), 5u);
  EXPECT_NE(m.report[0].find("4 particles (1 clumps, 1 hollow)"), std::string::npos) << m.report[0];
}

TEST(PowderBedGeometry, InputErrors) {
  const std::string csv = writeFile("one.csv", std::string(kHeader) + "1,0,0,0,10e-6,10e-6,0,1,0,0,0\n");
  Teuchos::ParameterList p = bedList(csv);
  p.sublist("Generator").set("Particles", 10);
  expectMessage([&] { buildBed(p, csv); }, hotm::ExitCode::Input, {"Particles File", "given together with"});
  p = bedList("missing.csv");
  expectMessage([&] { buildBed(p, csv); }, hotm::ExitCode::Input, {"Particles File", "missing.csv", "cannot be opened"});
  const std::string sunk = writeFile("sunk.csv", std::string(kHeader) + "1,0,0,0,-2e-6,10e-6,0,1,0,0,0\n");
  expectMessage([&] { buildBed(bedList(sunk), sunk); }, hotm::ExitCode::Input, {"Particles File", "below the substrate top"});
  p = bedList(csv);
  p.sublist("Substrate").set("Top Element Size", 30e-6);
  expectMessage([&] { buildBed(p, csv); }, hotm::ExitCode::Input, {"Top Element Size", "is not below the Bottom Element Size"});
  p = bedList(csv);
  p.sublist("Substrate").set("Growth Rate", 1.0);
  expectMessage([&] { buildBed(p, csv); }, hotm::ExitCode::Input, {"Growth Rate", "out of range"});
}

TEST(MeshSizeField, SizeFormula) {
  hotm::GradedSize s;
  s.maxSize = 10;
  hotm::SizeRefinement plane;
  plane.point = {0, 0, 5};
  plane.direction = {0, 0, 2};
  plane.fineSize = 1;
  plane.fineDistance = 2;
  plane.growthRate = 1.5;
  s.refinements.push_back(plane);
  const double at[3][3] = {{3, 4, 5}, {0, 0, 8}, {0, 0, -100}};
  EXPECT_DOUBLE_EQ(hotm::gradedSizeAt(s, at[0]), 1.0);
  EXPECT_DOUBLE_EQ(hotm::gradedSizeAt(s, at[1]), 1.0 + 0.5 * 1.0);  // d = 3, 1 beyond the fine zone
  EXPECT_DOUBLE_EQ(hotm::gradedSizeAt(s, at[2]), 10.0);            // capped
  hotm::SizeRefinement line;
  line.kind = hotm::SizeRefinement::Kind::Line;
  line.point = {1, 1, 0};
  line.direction = {1, 0, 0};
  line.fineSize = 0.5;
  line.growthRate = 2;
  const double x[3] = {7, 4, 4};  // 5 from the line
  EXPECT_DOUBLE_EQ(hotm::refinementDistance(line, x), 5.0);
  s.refinements.push_back(line);
  EXPECT_DOUBLE_EQ(hotm::gradedSizeAt(s, x), 1.0);  // plane: d = 1, in its fine zone; line: 0.5 + 5
  const double far[3] = {0, 1, -50};
  EXPECT_DOUBLE_EQ(hotm::gradedSizeAt(s, far), 10.0);
}

// A plate graded from its top face: edges near the top about the fine size, near the bottom about the coarse one.
TEST(GradedBox, FineAtTheTopCoarseBelow) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Box"));
  p.set("Lower Corner", arr({0, 0, -1e-3}));
  p.set("Upper Corner", arr({1e-3, 1e-3, 0}));
  p.set("Element Size", 0.25e-3);
  Teuchos::ParameterList& r = p.sublist("Refinements").sublist("top");
  r.set("Target", std::string("Face"));
  r.set("Face", std::string("z+"));
  r.set("Fine Size", 0.05e-3);
  r.set("Growth Rate", 1.4);
  hotm::InputContext ctx = context("input.xml");
  auto source = hotm::Registry<hotm::GeometrySource>::instance().create(p, ctx);
  const TetMesh m = source->build("Plate", ctx);
  EXPECT_NEAR(hotm::totalVolume(m), 1e-9, 1e-12 * 1e-9);
  // Mean edge length of the tets with their centroid in the top and bottom 0.1 mm.
  double top = 0, bottom = 0;
  long nTop = 0, nBottom = 0;
  for (std::int64_t t = 0; t < m.numTets(); ++t) {
    const std::int64_t* n = &m.tets[4 * t];
    double zc = 0, len = 0;
    for (int a = 0; a < 4; ++a) zc += 0.25 * m.coords[3 * n[a] + 2];
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        len += std::hypot(m.coords[3 * n[a]] - m.coords[3 * n[b]], m.coords[3 * n[a] + 1] - m.coords[3 * n[b] + 1],
                          m.coords[3 * n[a] + 2] - m.coords[3 * n[b] + 2]) / 6.0;
    if (zc > -0.1e-3) top += len, ++nTop;
    if (zc < -0.9e-3) bottom += len, ++nBottom;
  }
  top /= nTop;
  bottom /= nBottom;
  RecordProperty("mean_edge_top_m", sci(top));
  RecordProperty("mean_edge_bottom_m", sci(bottom));
  RecordProperty("tets", std::to_string(m.numTets()));
  // Gmsh meets a size target to within tens of percent; the factor 5 between the two sizes must show.
  EXPECT_GT(top, 0.6 * 0.05e-3);
  EXPECT_LT(top, 1.6 * 0.05e-3);
  EXPECT_GT(bottom, 0.6 * 0.25e-3);
  EXPECT_LT(bottom, 1.6 * 0.25e-3);
  // Far fewer tets than a uniform fine mesh (6 V / h^3 = 48,000).
  EXPECT_LT(m.numTets(), 48000 / 3);
  EXPECT_GT(hotm::meshQuality(m).worst, 0.1);
  ASSERT_EQ(m.report.size(), 1u);
  EXPECT_NE(m.report[0].find("graded sizes 5e-05..0.00025 m"), std::string::npos) << m.report[0];

  // A fine size not below the coarse one, and a line without its direction, are input errors.
  Teuchos::ParameterList bad = p;
  bad.sublist("Refinements").sublist("top").set("Fine Size", 0.3e-3);
  expectMessage([&] { hotm::Registry<hotm::GeometrySource>::instance().create(bad, ctx)->build("Plate", ctx); },
                hotm::ExitCode::Input, {"Refinements -> top", "Fine Size", "is not below the box's Element Size"});
  bad = p;
  bad.sublist("Refinements").sublist("top").set("Target", std::string("Line"));
  bad.sublist("Refinements").sublist("top").set("Point", arr({0, 0, 0}));
  expectMessage([&] { hotm::Registry<hotm::GeometrySource>::instance().create(bad, ctx)->build("Plate", ctx); },
                hotm::ExitCode::Input, {"Direction", "missing"});
}

// A line refinement (the MathEval distance of a line): small tets along it, the coarse size far from it.
TEST(GradedBox, FineAlongALine) {
  Teuchos::ParameterList p;
  p.set("Type", std::string("Box"));
  p.set("Lower Corner", arr({0, 0, -0.5e-3}));
  p.set("Upper Corner", arr({1e-3, 1e-3, 0}));
  p.set("Element Size", 0.2e-3);
  Teuchos::ParameterList& r = p.sublist("Refinements").sublist("track");
  r.set("Target", std::string("Line"));
  r.set("Point", arr({0, 0.5e-3, 0}));
  r.set("Direction", arr({2, 0, 0}));
  r.set("Fine Size", 0.04e-3);
  hotm::InputContext ctx = context("input.xml");
  const TetMesh m = hotm::Registry<hotm::GeometrySource>::instance().create(p, ctx)->build("Plate", ctx);
  EXPECT_NEAR(hotm::totalVolume(m), 0.5e-9, 1e-12 * 0.5e-9);
  double nearSum = 0, farSum = 0;
  long nNear = 0, nFar = 0;
  for (std::int64_t t = 0; t < m.numTets(); ++t) {
    const std::int64_t* n = &m.tets[4 * t];
    double c[3] = {0, 0, 0}, len = 0;
    for (int a = 0; a < 4; ++a)
      for (int k = 0; k < 3; ++k) c[k] += 0.25 * m.coords[3 * n[a] + k];
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        len += std::hypot(m.coords[3 * n[a]] - m.coords[3 * n[b]], m.coords[3 * n[a] + 1] - m.coords[3 * n[b] + 1],
                          m.coords[3 * n[a] + 2] - m.coords[3 * n[b] + 2]) / 6.0;
    const double d = std::hypot(c[1] - 0.5e-3, c[2]);
    if (d < 0.06e-3) nearSum += len, ++nNear;  // sizes 40..58 um there
    if (d > 0.6e-3) farSum += len, ++nFar;     // capped at 200 um
  }
  ASSERT_GT(nNear, 0);
  ASSERT_GT(nFar, 0);
  RecordProperty("mean_edge_near_line_m", sci(nearSum / nNear));
  RecordProperty("mean_edge_far_m", sci(farSum / nFar));
  EXPECT_GT(nearSum / nNear, 0.6 * 0.04e-3);
  EXPECT_LT(nearSum / nNear, 1.6 * 0.058e-3);
  EXPECT_GT(farSum / nFar, 0.6 * 0.2e-3);
  EXPECT_LT(farSum / nFar, 1.6 * 0.2e-3);
}
