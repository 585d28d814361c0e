#include "boundary/Hotm_SurfaceGradient.hpp"

#include <Eigen/Dense>

#include <cmath>

#include "core/Hotm_Error.hpp"

namespace hotm {

std::vector<double> surfaceTemperatureGradient(const SurfaceState& s, const SurfaceNeighbourhood& nb) {
  std::vector<double> g(3 * s.count, 0.0);
  if (s.count > 0 && !s.cloudTemperature)
    throw Error(ExitCode::Internal, "a surface temperature gradient was asked for without the cloud's temperatures");
  for (std::size_t i = 0; i < s.count; ++i) {
    const std::int64_t a = s.cloudIndex[i];
    const Eigen::Vector3d xa(s.cloudPosition + 3 * a);
    const Eigen::Vector3d n = Eigen::Vector3d(s.cloudNormal + 3 * a).normalized();
    const Eigen::Vector3d e = std::abs(n.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d t1 = (e - e.dot(n) * n).normalized(), t2 = n.cross(t1);
    const std::int64_t b0 = nb.offsets[i], b1 = nb.offsets[i + 1];
    const int m = static_cast<int>(b1 - b0);
    if (m < 2) continue;
    const int k = m >= 6 ? 5 : 2;
    double scale = 0;
    for (std::int64_t q = b0; q < b1; ++q) scale += (Eigen::Vector3d(s.cloudPosition + 3 * nb.cloud[q]) - xa).squaredNorm();
    scale = std::sqrt(scale / m);
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(k, k);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(k), row(k);
    for (std::int64_t q = b0; q < b1; ++q) {
      const std::int64_t b = nb.cloud[q];
      const Eigen::Vector3d dx = (Eigen::Vector3d(s.cloudPosition + 3 * b) - xa) / scale;
      const double u = dx.dot(t1), v = dx.dot(t2);
      row(0) = u;
      row(1) = v;
      if (k == 5) {
        row(2) = u * u;
        row(3) = u * v;
        row(4) = v * v;
      }
      M += row * row.transpose();
      rhs += (s.cloudTemperature[b] - s.cloudTemperature[a]) * row;
    }
    Eigen::LDLT<Eigen::MatrixXd> f(M);
    if (f.info() != Eigen::Success || !(f.rcond() > 1e-12)) continue;
    const Eigen::VectorXd c = f.solve(rhs);
    const Eigen::Vector3d gr = (c(0) * t1 + c(1) * t2) / scale;
    if (gr.allFinite())
      for (int q = 0; q < 3; ++q) g[3 * i + q] = gr(q);
  }
  return g;
}

}  // namespace hotm
