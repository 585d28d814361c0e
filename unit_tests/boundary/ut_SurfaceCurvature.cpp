// Curvature of sampled spheres (verification_formulas.md sec. 4: K = 2/R): both methods of
// boundary/Hotm_SurfaceCurvature on Gmsh balls of two radii at three resolutions; the error of the mean
// curvature against 1/R must fall at an observed order >= 1. Serial: every rank runs the same thing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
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

// A Gmsh ball of radius R about c, its nodes then scaled by `axes` about c: an ellipsoid with semi-axes R axes.
// Gmsh meshes a ball in units of its radius, so one unit ball per h/R, scaled, serves every radius (and saves
// the meshing time).
SampledSurface ellipsoidSurface(const double c[3], double R, double hOverR, const double axes[3]) {
  static std::map<double, hotm::TetMesh> unit;
  if (!unit.count(hOverR)) {
    const double o[3] = {0, 0, 0};
    unit[hOverR] = hotm::generateSphere(o, 1.0, hOverR, "ball");
  }
  hotm::TetMesh mesh = unit[hOverR];
  for (std::size_t k = 0; k < mesh.coords.size(); ++k) mesh.coords[k] = c[k % 3] + R * axes[k % 3] * mesh.coords[k];
  const hotm::GlobalDiscretization g = hotm::discretize(mesh);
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

// K = kappa_1 + kappa_2 of the ellipsoid sum ((x_i - c_i) / s_i)^2 = 1 at x: div(grad F / |grad F|).
double ellipsoidK(const double* x, const double c[3], const double s[3]) {
  double g[3], H[3], g2 = 0, tr = 0, gHg = 0;
  for (int q = 0; q < 3; ++q) {
    g[q] = 2 * (x[q] - c[q]) / (s[q] * s[q]);
    H[q] = 2 / (s[q] * s[q]);
    g2 += g[q] * g[q];
    tr += H[q];
    gHg += g[q] * H[q] * g[q];
  }
  return (g2 * tr - gHg) / std::pow(g2, 1.5);
}

// Area-weighted relative L2 error of the fitted K against the exact one (= that of the mean curvature).
double curvatureError(const SampledSurface& s, double d, hotm::CurvatureMethod m, const double c[3], const double semi[3]) {
  const hotm::SurfaceState st = s.state();
  const auto nb = hotm::findSurfaceNeighbourhood(st, d);
  const auto r = hotm::surfaceCurvature(st, nb, m);
  EXPECT_EQ(r.tooFew, 0);
  double e2 = 0, a = 0;
  for (std::size_t i = 0; i < st.count; ++i) {
    const double e = r.K[i] / ellipsoidK(&s.x[3 * i], c, semi) - 1.0;
    e2 += s.area[i] * e * e;
    a += s.area[i];
  }
  return std::sqrt(e2 / a);
}

const char* methodName(hotm::CurvatureMethod m) {
  return m == hotm::CurvatureMethod::QuadricFit ? "quadric fit"
         : m == hotm::CurvatureMethod::SphericalQuadric ? "spherical quadric" : "normal curvatures (eq. 59)";
}

// Errors at h/R = 0.3, 0.15, 0.075 with d = 2 h, printed; returns the observed orders (first to last).
std::vector<double> orders(double R, const double axes[3]) {
  const double c[3] = {1e-4, -2e-4, 3e-4};
  const double semi[3] = {R * axes[0], R * axes[1], R * axes[2]};
  const std::vector<double> hs{0.3 * R, 0.15 * R, 0.075 * R};
  std::vector<SampledSurface> surf;
  for (double h : hs) surf.push_back(ellipsoidSurface(c, R, h / R, axes));
  std::vector<double> out;
  for (auto m : {hotm::CurvatureMethod::SphericalQuadric, hotm::CurvatureMethod::QuadricFit,
                 hotm::CurvatureMethod::NormalCurvatures}) {
    std::vector<double> errs;
    for (std::size_t k = 0; k < hs.size(); ++k) errs.push_back(curvatureError(surf[k], 2.0 * hs[k], m, c, semi));
    const double order = std::log(errs[0] / errs[2]) / std::log(hs[0] / hs[2]);
    std::printf("  R = %g m, axes %.1f %.1f %.1f, %s: L2 error of the mean curvature %.3e %.3e %.3e at h/R = 0.3, "
                "0.15, 0.075; order %.2f\n", R, axes[0], axes[1], axes[2], methodName(m), errs[0], errs[1], errs[2], order);
    out.push_back(order);
    out.push_back(errs[2]);
  }
  return out;
}

}  // namespace

// d = 2 h (about three rings of neighbours). Asserted: order >= 1 for both quadric fits on spheres of two radii
// and on an ellipsoid; the spherical quadric fits a sphere to round-off (the positions lie on it), the plain
// quadric's sphere error is the quartic term, ~(d/R)^2 / 4 = 0.6% at h/R = 0.075 (bound 1%). The paper's normal
// curvatures (eq. 59) are printed only: their error does not fall, since the averaged vertex normals they
// difference are first-order accurate on an irregular triangulation (docs/free_surface.md).
TEST(SurfaceCurvature, SpheresAndEllipsoidConverge) {
  const double sphere[3] = {1, 1, 1}, ellipsoid[3] = {1.0, 0.8, 0.6};
  for (double R : {1e-4, 5e-4}) {
    const auto o = orders(R, sphere);
    EXPECT_LT(o[1], 1e-6) << "spherical quadric on a sphere, R = " << R;
    EXPECT_GE(o[2], 1.0) << "quadric fit on a sphere, R = " << R;
    EXPECT_LT(o[3], 0.01) << "quadric fit on a sphere, R = " << R;
  }
  const auto o = orders(1e-4, ellipsoid);
  EXPECT_GE(o[0], 1.0) << "spherical quadric on an ellipsoid";
  EXPECT_GE(o[2], 1.0) << "quadric fit on an ellipsoid";
}
