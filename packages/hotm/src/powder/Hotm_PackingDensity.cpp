#include "powder/Hotm_PackingDensity.hpp"

#include <algorithm>
#include <cmath>

namespace hotm::powder {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double sphereSlabVolume(double c, double r, double z1, double z2) {
  const double a = std::max(z1, c - r) - c, b = std::min(z2, c + r) - c;
  if (b <= a) return 0.0;
  // integral of pi (r^2 - u^2) du from a to b
  return kPi * (r * r * (b - a) - (b * b * b - a * a * a) / 3.0);
}

double packingDensity(const double* z, const double* r, const double* w, std::size_t n, const LayerSpec& layer,
                      double* height) {
  double t = layer.thickness;
  if (t <= 0) {
    double top = layer.floor;
    for (std::size_t i = 0; i < n; ++i) top = std::max(top, z[i] + r[i]);
    t = top - layer.floor;
  }
  if (height) *height = t;
  if (t <= 0 || layer.area <= 0) return 0.0;
  const double z1 = layer.floor, z2 = layer.floor + t;
  double v = 0;
  for (std::size_t i = 0; i < n; ++i) v += w[i] * sphereSlabVolume(z[i], r[i], z1, z2);
  return v / (layer.area * t);
}

double unionVolume(const std::vector<Sphere>& spheres, int n) {
  if (spheres.size() == 1) return 4.0 / 3.0 * kPi * std::pow(spheres[0].radius, 3);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const Sphere& s : spheres)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], s.center[k] - s.radius), hi[k] = std::max(hi[k], s.center[k] + s.radius);
  const double h[3] = {(hi[0] - lo[0]) / n, (hi[1] - lo[1]) / n, (hi[2] - lo[2]) / n};
  long inside = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double p[3] = {lo[0] + (i + 0.5) * h[0], lo[1] + (j + 0.5) * h[1], lo[2] + (k + 0.5) * h[2]};
        for (const Sphere& s : spheres) {
          const double dx = p[0] - s.center[0], dy = p[1] - s.center[1], dz = p[2] - s.center[2];
          if (dx * dx + dy * dy + dz * dz <= s.radius * s.radius) { ++inside; break; }
        }
      }
  return double(inside) * h[0] * h[1] * h[2];
}

double packingDensity(const ParticleBed& bed, double layerThickness, double* height) {
  std::vector<double> z, r, w;
  for (const Particle& p : bed.particles) {
    double sum = 0;
    for (const Sphere& s : p.spheres) sum += 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius;
    const double weight = p.spheres.size() > 1 ? unionVolume(p.spheres) / sum : 1.0;
    for (const Sphere& s : p.spheres) z.push_back(s.center[2]), r.push_back(s.radius), w.push_back(weight);
  }
  LayerSpec layer;
  layer.floor = bed.substrateTop;
  layer.thickness = layerThickness;
  layer.area = (bed.boxUpper[0] - bed.boxLower[0]) * (bed.boxUpper[1] - bed.boxLower[1]);
  return packingDensity(z.data(), r.data(), w.data(), z.size(), layer, height);
}

}  // namespace hotm::powder
