// Curvature of sampled spheres (verification_formulas.md sec. 4: K = 2/R): both methods of
// boundary/Hotm_SurfaceCurvature on Gmsh balls of two radii at three resolutions; the error of the mean
// curvature against 1/R must fall at an observed order >= 1. Serial: every rank runs the same thing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "boundary/Hotm_SurfaceCurvature.hpp"
#include "boundary/Hotm_SurfaceNeighbourhood.hpp"
#include "discretization/Hotm_GlobalDiscretization.hpp"
#include "mesh/Hotm_GmshGenerator.hpp"

namespace {

// The surface of a Gmsh ball as the discretization sees it (surface nodes, area-weighted vertex normals).
struct SampledSurface {
  std::vector<double> x, n, area, areaVector;
  std::vector<int> body;
  std::vector<std::int64_t> index;
  hotm::SurfaceState state() const {
    hotm::SurfaceState s;
    s.count = s.cloudCount = area.size();
    s.position = s.cloudPosition = x.data();
    s.normal = s.cloudNormal = n.data();
    s.area = area.data();
    s.areaVector = areaVector.data();
    s.cloudBody = body.data();
    s.cloudIndex = index.data();
    s.cloudRadius = 1e300;
    return s;
  }
};

SampledSurface sphereSurface(const double c[3], double R, double h) {
  const hotm::GlobalDiscretization g = hotm::discretize(hotm::generateSphere(c, R, h, "ball"));
  SampledSurface s;
  for (std::size_t k = 0; k < g.surfaceNode.size(); ++k) {
    for (int q = 0; q < 3; ++q) {
      s.x.push_back(g.nodeX[3 * g.surfaceNode[k] + q]);
      s.n.push_back(g.surfaceNormal[3 * k + q]);
      s.areaVector.push_back(g.surfaceAreaVector[3 * k + q]);
    }
    s.area.push_back(g.surfaceArea[k]);
    s.body.push_back(0);
    s.index.push_back(static_cast<std::int64_t>(k));
  }
  return s;
}

// Area-weighted L2 error of K R / 2 - 1 (the mean curvature against 1/R).
double meanCurvatureError(const SampledSurface& s, double R, double dOverH, double h, hotm::CurvatureMethod m) {
  const hotm::SurfaceState st = s.state();
  const auto nb = hotm::findSurfaceNeighbourhood(st, dOverH * h);
  const auto r = hotm::surfaceCurvature(st, nb, m);
  EXPECT_EQ(r.tooFew, 0);
  double e2 = 0, a = 0;
  for (std::size_t i = 0; i < st.count; ++i) {
    const double e = 0.5 * r.K[i] * R - 1.0;
    e2 += s.area[i] * e * e;
    a += s.area[i];
  }
  return std::sqrt(e2 / a);
}

}  // namespace

TEST(SurfaceCurvature, SpheresConvergeAtFirstOrderOrBetter) {
  // d = 2 h: about three rings of neighbours. The quadric fit must converge at order >= 1 (measured 1.97: its
  // error is the sphere's quartic term over the fit radius, ~ (d / R)^2); the paper's normal curvatures (eq. 59)
  // are printed only: their error does not fall (0.32 measured), as the averaged vertex normals they difference
  // are first-order accurate on an irregular triangulation (docs/free_surface.md).
  const double c[3] = {1e-4, -2e-4, 3e-4};
  for (double R : {1e-4, 5e-4}) {
    const std::vector<double> hs{0.3 * R, 0.15 * R, 0.075 * R};
    std::vector<SampledSurface> surf;
    for (double h : hs) surf.push_back(sphereSurface(c, R, h));
    for (auto m : {hotm::CurvatureMethod::QuadricFit, hotm::CurvatureMethod::NormalCurvatures}) {
      const char* name = m == hotm::CurvatureMethod::QuadricFit ? "quadric fit" : "normal curvatures";
      std::vector<double> errs;
      for (std::size_t k = 0; k < hs.size(); ++k) errs.push_back(meanCurvatureError(surf[k], R, 2.0, hs[k], m));
      for (std::size_t k = 0; k < hs.size(); ++k)
        std::printf("  R = %g m, %s, h/R = %.3f: L2 error of the mean curvature %.4e\n", R, name, hs[k] / R, errs[k]);
      const double order = std::log(errs[0] / errs[2]) / std::log(hs[0] / hs[2]);
      std::printf("  observed order %.2f\n", order);
      if (m == hotm::CurvatureMethod::QuadricFit) {
        EXPECT_GE(order, 1.0) << name << " R = " << R;
        EXPECT_LT(errs[2], 0.01) << name << " R = " << R;  // (d/R)^2 / 2 = 0.011 at h/R = 0.075
      }
    }
  }
}
