#include "boundary/Hotm_SurfaceCurvature.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace hotm {
namespace {

// A unit tangent frame (t1, t2) completing n.
void frame(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  const Eigen::Vector3d e = std::abs(n.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  t1 = (e - e.dot(n) * n).normalized();
  t2 = n.cross(t1);
}

}  // namespace

CurvatureResult surfaceCurvature(const SurfaceState& s, const SurfaceNeighbourhood& nb, CurvatureMethod method) {
  CurvatureResult r;
  r.K.assign(s.count, 0.0);
  r.normal.assign(3 * s.count, 0.0);
  for (std::size_t i = 0; i < s.count; ++i) {
    const std::int64_t a = s.cloudIndex[i];
    const Eigen::Vector3d xa(s.cloudPosition + 3 * a);
    Eigen::Vector3d n = Eigen::Vector3d(s.cloudNormal + 3 * a).normalized();
    const std::int64_t b0 = nb.offsets[i], b1 = nb.offsets[i + 1];
    const int m = static_cast<int>(b1 - b0);
    if (method == CurvatureMethod::NormalCurvatures) {
      if (m < 3) {
        ++r.tooFew;
      } else {
        Eigen::Vector3d t1, t2;
        frame(n, t1, t2);
        Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
        Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
        for (std::int64_t e = b0; e < b1; ++e) {
          const std::int64_t b = nb.cloud[e];
          const Eigen::Vector3d dx = Eigen::Vector3d(s.cloudPosition + 3 * b) - xa;
          const Eigen::Vector3d dn = Eigen::Vector3d(s.cloudNormal + 3 * b).normalized() - n;
          const double k = dx.dot(dn) / dx.squaredNorm();
          const double u = dx.dot(t1), v = dx.dot(t2), l2 = u * u + v * v;
          if (!(l2 > 0)) continue;
          const Eigen::Vector3d row(u * u / l2, 2 * u * v / l2, v * v / l2);
          M += row * row.transpose();
          rhs += k * row;
        }
        const auto f = M.ldlt();
        if (!(f.rcond() > 1e-12)) {
          ++r.tooFew;  // the neighbours' directions do not span the tangent plane
        } else {
          const Eigen::Vector3d c = f.solve(rhs);
          r.K[i] = std::isfinite(c(0) + c(2)) ? c(0) + c(2) : 0.0;
        }
      }
    } else {
      if (m < 5) {
        ++r.tooFew;
      } else {
        double K = 0;
        for (int pass = 0; pass < 2; ++pass) {
          Eigen::Vector3d t1, t2;
          frame(n, t1, t2);
          Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
          Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
          double scale = 0;  // mean |dx|^2: the unknowns are scaled by it for conditioning
          for (std::int64_t e = b0; e < b1; ++e) scale += (Eigen::Vector3d(s.cloudPosition + 3 * nb.cloud[e]) - xa).squaredNorm();
          scale = std::sqrt(scale / m);
          for (std::int64_t e = b0; e < b1; ++e) {
            const Eigen::Vector3d dx = (Eigen::Vector3d(s.cloudPosition + 3 * nb.cloud[e]) - xa) / scale;
            const double u = dx.dot(t1), v = dx.dot(t2), w = dx.dot(n);
            Eigen::Matrix<double, 5, 1> row;
            // SphericalQuadric: u^2 + w^2/2 and v^2 + w^2/2 for u^2, v^2, so that w = -(u^2 + v^2 + w^2) / (2R),
            // a sphere, is fitted exactly; the change is O(r^4) and leaves the fit's order on other surfaces.
            const double w2 = method == CurvatureMethod::SphericalQuadric ? 0.5 * w * w : 0.0;
            row << u * u + w2, u * v, v * v + w2, u, v;
            M += row * row.transpose();
            rhs += w * row;
          }
          const auto f = M.ldlt();
          if (!(f.rcond() > 1e-12)) {
            ++r.tooFew;  // the neighbours lie on a line or a conic: no unique quadric
            K = 0;
            break;
          }
          const Eigen::Matrix<double, 5, 1> c = f.solve(rhs);
          const double ca = c(0) / scale, cb = c(1) / scale, cc = c(2) / scale, cd = c(3), ce = c(4);
          // Mean curvature of the graph w(u, v) at the origin, times 2, sign flipped: convex (w < 0) positive.
          const double g = 1 + cd * cd + ce * ce;
          K = -((1 + ce * ce) * 2 * ca - 2 * cd * ce * cb + (1 + cd * cd) * 2 * cc) / std::pow(g, 1.5);
          const Eigen::Vector3d nn = (n - cd * t1 - ce * t2).normalized();
          if (!nn.allFinite()) break;
          n = nn;
        }
        r.K[i] = std::isfinite(K) ? K : 0.0;
      }
    }
    for (int c = 0; c < 3; ++c) r.normal[3 * i + c] = n(c);
  }
  return r;
}

}  // namespace hotm
