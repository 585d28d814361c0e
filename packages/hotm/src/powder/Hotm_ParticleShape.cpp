#include "powder/Hotm_ParticleShape.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace hotm::powder {
namespace {

constexpr double kPi = 3.14159265358979323846;

void finishBounds(ParticleShape& s) {
  s.boundingRadius = 0;
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Sphere& sp : s.spheres) {
    const double c = std::sqrt(sp.center[0] * sp.center[0] + sp.center[1] * sp.center[1] + sp.center[2] * sp.center[2]);
    s.boundingRadius = std::max(s.boundingRadius, c + sp.radius);
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], sp.center[k] - sp.radius), hi[k] = std::max(hi[k], sp.center[k] + sp.radius);
  }
  for (int k = 0; k < 3; ++k) s.obbCenter[k] = 0.5 * (lo[k] + hi[k]), s.obbHalf[k] = 0.5 * (hi[k] - lo[k]);
}

// Mass properties of a union of solid spheres by midpoint sampling on a lattice (n^3 cells over its box): the
// volume to ~0.1 % at n = 48; the centre of mass and the inertia tensor likewise. Then the spheres are moved to the
// centre-of-mass principal frame.
ParticleShape unionShape(std::vector<Sphere> spheres) {
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Sphere& sp : spheres)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], sp.center[k] - sp.radius), hi[k] = std::max(hi[k], sp.center[k] + sp.radius);
  const int n = 48;
  const double h[3] = {(hi[0] - lo[0]) / n, (hi[1] - lo[1]) / n, (hi[2] - lo[2]) / n};
  const double cell = h[0] * h[1] * h[2];
  double vol = 0, m1[3] = {0, 0, 0}, m2[3][3] = {{0}};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double p[3] = {lo[0] + (i + 0.5) * h[0], lo[1] + (j + 0.5) * h[1], lo[2] + (k + 0.5) * h[2]};
        bool inside = false;
        for (const Sphere& sp : spheres) {
          const double dx = p[0] - sp.center[0], dy = p[1] - sp.center[1], dz = p[2] - sp.center[2];
          if (dx * dx + dy * dy + dz * dz <= sp.radius * sp.radius) { inside = true; break; }
        }
        if (!inside) continue;
        vol += cell;
        for (int a = 0; a < 3; ++a) {
          m1[a] += cell * p[a];
          for (int b = 0; b < 3; ++b) m2[a][b] += cell * p[a] * p[b];
        }
      }
  const double com[3] = {m1[0] / vol, m1[1] / vol, m1[2] / vol};
  Eigen::Matrix3d inertia;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double c = m2[a][b] - vol * com[a] * com[b];  // second moment about the centre of mass
      inertia(a, b) = -c;
    }
  const double trace = -(inertia(0, 0) + inertia(1, 1) + inertia(2, 2));
  for (int a = 0; a < 3; ++a) inertia(a, a) += trace;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // a proper rotation
  ParticleShape s;
  for (Sphere sp : spheres) {
    Eigen::Vector3d c(sp.center[0] - com[0], sp.center[1] - com[1], sp.center[2] - com[2]);
    const Eigen::Vector3d b = axes.transpose() * c;
    sp.center = {b[0], b[1], b[2]};
    s.spheres.push_back(sp);
  }
  s.envelopeVolume = s.solidVolume = vol;
  for (int a = 0; a < 3; ++a) s.inertia[a] = eig.eigenvalues()[a];
  finishBounds(s);
  return s;
}

}  // namespace

double ParticleShape::equivalentDiameter() const { return std::cbrt(6.0 * envelopeVolume / kPi); }

ParticleShape sphereShape(double d, double innerRatio) {
  ParticleShape s;
  const double r = 0.5 * d, ri = innerRatio * r;
  s.spheres.push_back(Sphere{{0, 0, 0}, r, ri});
  s.envelopeVolume = 4.0 / 3.0 * kPi * r * r * r;
  s.solidVolume = 4.0 / 3.0 * kPi * (r * r * r - ri * ri * ri);
  const double i = 8.0 / 15.0 * kPi * (std::pow(r, 5) - std::pow(ri, 5));  // (2/5) m (R^5 - r^5)/(R^3 - r^3) per density
  s.inertia = {i, i, i};
  s.kind = innerRatio > 0 ? ParticleKind::Hollow : ParticleKind::Sphere;
  finishBounds(s);
  return s;
}

ParticleShape chainClump(double d, double aspect, int n) {
  const double r = 0.5 * d, length = aspect * d;
  const double step = (length - d) / (n - 1);
  std::vector<Sphere> sp;
  for (int i = 0; i < n; ++i) sp.push_back(Sphere{{-0.5 * (length - d) + i * step, 0, 0}, r, 0});
  ParticleShape s = unionShape(std::move(sp));
  s.kind = ParticleKind::Clump;
  return s;
}

ParticleShape templateClump(double d, const std::vector<std::array<double, 4>>& unitSpheres) {
  const double r = 0.5 * d;
  std::vector<Sphere> sp;
  for (const auto& u : unitSpheres) sp.push_back(Sphere{{u[0] * r, u[1] * r, u[2] * r}, u[3] * r, 0});
  ParticleShape s = unionShape(std::move(sp));
  s.kind = ParticleKind::Clump;
  return s;
}

ParticleShape satelliteClump(double d, double radiusRatio, double embedding,
                             const std::vector<std::array<double, 3>>& directions) {
  const double R = 0.5 * d, r = radiusRatio * R, dist = R + r * (1 - 2 * embedding);
  std::vector<Sphere> sp{Sphere{{0, 0, 0}, R, 0}};
  for (const auto& u : directions) sp.push_back(Sphere{{dist * u[0], dist * u[1], dist * u[2]}, r, 0});
  ParticleShape s = unionShape(std::move(sp));
  s.kind = ParticleKind::Satellite;
  return s;
}

ParticleShape irregularClump(double d, double aspect, const std::vector<double>& radiusFactors,
                             const std::vector<std::array<double, 2>>& lateralOffsets) {
  const double R = 0.5 * d;
  const std::size_t n = radiusFactors.size();
  const double span = (aspect - 1) * d, step = n > 1 ? span / double(n - 1) : 0.0;
  std::vector<Sphere> sp;
  for (std::size_t i = 0; i < n; ++i)
    sp.push_back(Sphere{{-0.5 * span + double(i) * step, lateralOffsets[i][0] * R, lateralOffsets[i][1] * R},
                        radiusFactors[i] * R, 0});
  ParticleShape s = unionShape(std::move(sp));
  s.kind = ParticleKind::Irregular;
  return s;
}

const char* particleKindName(ParticleKind k) {
  switch (k) {
    case ParticleKind::Sphere: return "sphere";
    case ParticleKind::Hollow: return "hollow";
    case ParticleKind::Clump: return "clump";
    case ParticleKind::Satellite: return "satellite";
    case ParticleKind::Irregular: return "irregular";
  }
  return "";
}

std::array<double, 3> rotate(const std::array<double, 4>& q, const std::array<double, 3>& v) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  // v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
  const double tx = 2 * (y * v[2] - z * v[1]), ty = 2 * (z * v[0] - x * v[2]), tz = 2 * (x * v[1] - y * v[0]);
  return {v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)};
}

}  // namespace hotm::powder
