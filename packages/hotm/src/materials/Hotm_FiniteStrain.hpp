#pragma once
// 3x3 kinematics for the stress models (paper sec. 3.4): logarithmic (Hencky) strains through the spectral
// decomposition of symmetric positive-definite tensors, and the incrementally objective rate of deformation of
// eq. 34. Tensors come in and go out as 9 doubles, row-major.
#include <Eigen/Dense>

namespace hotm {
namespace strain {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;
using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

inline Mat3 load(const double* a) { return Eigen::Map<const RowMajor3>(a); }
inline void store(const Mat3& m, double* a) {
  Eigen::Map<RowMajor3> out(a);
  out = m;
}

// Eigenvalues and orthonormal eigenvectors (columns) of a symmetric tensor.
struct Spectral {
  Vec3 values;
  Mat3 vectors;
};
inline Spectral spectral(const Mat3& S) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(S);
  return {es.eigenvalues(), es.eigenvectors()};
}
// sum_i f_i v_i v_i^T
inline Mat3 compose(const Spectral& s, const Vec3& f) { return s.vectors * f.asDiagonal() * s.vectors.transpose(); }

// Spatial Hencky strain e = 1/2 log(A A^T) (eq. 35 in its spatial form; same eigenvalues as 1/2 log(A^T A)).
// Near the identity (the step's incremental dF: |A A^T - I| <= 1/16) by the series log(I + X) = sum_k (-1)^(k+1)
// X^k / k, summed until the remainder bound |X|^(k+1) / ((k+1)(1 - |X|)) (Frobenius norm) is below 1e-17 |X|,
// i.e. to round-off, at most 14 terms; elsewhere by the spectral decomposition (several times dearer).
inline Mat3 henckyStrain(const Mat3& A) {
  const Mat3 B = A * A.transpose();
  const Mat3 X = B - Mat3::Identity();
  const double x = X.norm();
  if (x <= 1.0 / 16.0) {
    Mat3 sum = X, power = X;
    double bound = x;  // |X|^k
    for (int k = 2; x * bound > 1e-17 * x * (k * (1.0 - x)); ++k) {
      power = power * X;
      bound *= x;
      sum += ((k % 2 == 0) ? -1.0 / k : 1.0 / k) * power;
    }
    return 0.25 * (sum + sum.transpose());  // 1/2 log(B), symmetric to round-off
  }
  const Spectral s = spectral(B);
  return compose(s, (0.5 * s.values.array().log()).matrix());
}

// Rate of deformation over the step from the incremental deformation gradient, d = log(dF dF^T) / (2 dt): one
// half of the Lie derivative of the spatial metric (eq. 34), exact for a steady stretching and unchanged by any
// rotation superposed at t_n or t_n+1 (dF -> Q_n+1 dF Q_n^T gives d -> Q_n+1 d Q_n+1^T).
inline Mat3 rateOfDeformation(const Mat3& dF, double dt) { return henckyStrain(dF) / dt; }

inline Mat3 deviator(const Mat3& A) { return A - A.trace() / 3.0 * Mat3::Identity(); }

}  // namespace strain
}  // namespace hotm
