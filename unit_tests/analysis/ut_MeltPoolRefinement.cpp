// The pool's extents are the extremes of the LME isotherm between the line starts: a spherical pool (nodal values
// of 1000 K - a r^2) inside a regular Kuhn cube whose extremes lie 0.35 h from every material point's line
// (barycentres at 1/4, 1/2, 3/4 of a cell; the extremes on node planes). Lines from the points alone fall short
// (0.07 h per side, 0.14 h on the width, measured with the shift removed); the golden-section shift of the best
// line (+-h / 2 across it) must find the extremes that a brute-force search of the same interpolant finds.
// Serial (each rank alone).
#include <gtest/gtest.h>

#include <Teuchos_DefaultSerialComm.hpp>

#include <algorithm>
#include <cmath>

#include "analysis/Hotm_FieldSampler.hpp"
#include "analysis/Hotm_MeltPool.hpp"
#include "discretization/Hotm_GlobalDiscretization.hpp"
#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "../support/Hotm_TestMeshes.hpp"

namespace {

constexpr double H = 1e-5;                         // cell edge (m)
constexpr double kCentre[3] = {3 * H, 3 * H, 3 * H};  // on node planes of the 6 x 6 x 6 cube
constexpr double kA = 1e12;                        // K/m^2
constexpr double kTm = 1000.0 - kA * 1.5e-5 * 1.5e-5;  // the exact sphere's radius: 1.5 h
const hotm::InputContext kCtx{"test.xml", {"HOTM", "Melt Pool"}};

struct RegularCube {
  Teuchos::SerialComm<int> comm;
  hotm::LocalDiscretization d;
  hotm::MeshfreeParameters mp;
  hotm::MeshfreeConnectivity c{mp};
  std::vector<double> nodeT, pointT;
  RegularCube() {
    Teuchos::RCP<const Teuchos::Comm<int>> serial = Teuchos::rcp(new Teuchos::SerialComm<int>());
    hotm::GlobalDiscretization g = hotm::discretize(hotm::test::kuhnCube(6, H, 0.0));
    std::vector<int> part(static_cast<std::size_t>(g.numNodes()), 0);
    d = hotm::distribute(serial, g, part);
    d.regionNames = {"Substrate"};
    d.nodeRegion.assign(static_cast<std::size_t>(d.numOwnedNodes), 0);
    // One spacing for every point (the mesh's vary by a few per cent with the tets' shapes): one interpolant,
    // symmetric about the centre node, whatever start a line has.
    d.mpSpacing.assign(d.mpSpacing.size(), H);
    c.rebuild(d.mpX.data(), d.mpSpacing.data(), d.mpGid.data(), static_cast<std::size_t>(d.numPoints()),
              d.nodeX0.data(), d.nodeGid.data(), static_cast<std::size_t>(d.numOverlapNodes()));
    const std::size_t nn = static_cast<std::size_t>(d.numOverlapNodes()), np = static_cast<std::size_t>(d.numPoints());
    nodeT.resize(nn);
    for (std::size_t a = 0; a < nn; ++a) {
      double r2 = 0;
      for (int k = 0; k < 3; ++k) r2 += (d.nodeX0[3 * a + k] - kCentre[k]) * (d.nodeX0[3 * a + k] - kCentre[k]);
      nodeT[a] = 1000.0 - kA * r2;
    }
    pointT.assign(np, 0.0);
    for (std::size_t p = 0; p < np; ++p)
      for (std::int64_t j = c.offsets()[p]; j < c.offsets()[p + 1]; ++j) pointT[p] += c.shape()[j] * nodeT[c.nodes()[j]];
  }
  hotm::MeltPoolField field() const {
    hotm::MeltPoolField f;
    f.pointT = pointT.data();
    f.nodeT = nodeT.data();
    f.nodeX = d.nodeX0.data();
    f.offsets = c.offsets().data();
    f.nodes = c.nodes().data();
    f.shape = c.shape().data();
    f.gradient = c.gradient().data();
    f.lme = mp.lme;
    return f;
  }
};

// The largest coordinate u along axis `ax` (sign `sg`) of the isotherm of the interpolant (spacing h), over lines
// along that axis through a grid of offsets in the two other axes around the centre: a 21 x 21 grid of step h / 10,
// then 21 x 21 of step h / 200 around its best. Bisection on each line.
double bruteExtreme(hotm::FieldSampler& fs, const std::vector<double>& nodeT, double h, int ax, double sg) {
  const int a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
  const auto line = [&](double o1, double o2) {
    double lo = 0, hi = 3 * H;  // distance from the centre along the axis: T >= Tm at lo, below at hi
    for (int it = 0; it < 60; ++it) {
      const double t = 0.5 * (lo + hi);
      double x[3], T = 0;
      x[ax] = kCentre[ax] + sg * t;
      x[a1] = kCentre[a1] + o1;
      x[a2] = kCentre[a2] + o2;
      fs.resetWarmStart();
      if (fs.sample(x, h, nodeT.data(), &T) && T >= kTm) lo = t;
      else hi = t;
    }
    return lo;
  };
  double best = -1, b1 = 0, b2 = 0;
  for (double step : {0.1 * H, 0.005 * H}) {
    const double c1 = b1, c2 = b2;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) {
        const double v = line(c1 + i * step, c2 + j * step);
        if (v > best) best = v, b1 = c1 + i * step, b2 = c2 + j * step;
      }
  }
  return best;
}

TEST(MeltPoolRefinement, ExtremesBetweenTheLineStarts) {
  RegularCube cube;
  // The points near the pool share one spacing (the regular mesh): the interpolant the lines see is unique.
  double h = 0;
  for (hotm::LO p = 0; p < cube.d.numPoints(); ++p) {
    double r2 = 0;
    for (int k = 0; k < 3; ++k) r2 += std::pow(cube.d.mpX[3 * p + k] - kCentre[k], 2);
    if (r2 > std::pow(3 * H, 2)) continue;
    if (h == 0) h = cube.d.mpSpacing[p];
    ASSERT_NEAR(cube.d.mpSpacing[p], h, 1e-12 * h);
  }
  ASSERT_GT(h, 0);
  Teuchos::ParameterList p;
  p.set("Isotherm Temperature", kTm);
  hotm::MeltPoolAnalysis::schema()->validate(p, kCtx);
  hotm::MeltPoolAnalysis m(p, kCtx);
  m.setup(cube.d, cube.d.nodeX0.data(), {}, cube.comm);
  const hotm::MeltPoolSize s = m.update(cube.d, cube.field(), cube.comm);

  hotm::FieldSampler fs;
  fs.build(cube.d.nodeX0.data(), cube.d.nodeGid.data(), static_cast<std::size_t>(cube.d.numOverlapNodes()),
           hotm::cutoffRadius(h, cube.mp.lme), cube.mp.lme);
  const double xMax = bruteExtreme(fs, cube.nodeT, h, 0, 1), xMin = bruteExtreme(fs, cube.nodeT, h, 0, -1);
  const double yMax = bruteExtreme(fs, cube.nodeT, h, 1, 1), yMin = bruteExtreme(fs, cube.nodeT, h, 1, -1);
  const double zMin = bruteExtreme(fs, cube.nodeT, h, 2, -1);
  // The interpolated pool is the exact sphere (radius 1.5 h) shrunk by the LME's smoothing of a concave quadratic
  // (T lower by a times the weights' second moment about x, about 0.8 h^2 here): 1.21 h, the same on every side.
  EXPECT_NEAR(xMax, 1.5 * H, 0.5 * H);
  EXPECT_NEAR(xMin, xMax, 1e-6 * H);
  EXPECT_NEAR(yMax, xMax, 1e-6 * H);
  // Golden sections of 10 samples leave the shifted start within 0.005 h of the extreme: an extent error of
  // (0.005 h)^2 / (2 R) < 1e-5 h; the brute force's grid as much. 1e-4 h is far below the unrefined 0.07 h.
  const double tol = 1e-4 * H;
  EXPECT_NEAR(s.length, xMax + xMin, tol);
  EXPECT_NEAR(s.width, yMax + yMin, tol);
  EXPECT_NEAR(s.depth, 6 * H - (kCentre[2] - zMin), tol);  // below the substrate top z = 6 h
}

}  // namespace
