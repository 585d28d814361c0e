#include "powder/Hotm_RandomInsertion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hotm::powder {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Columns of the rotation matrix of q: the body axes in the world frame.
void axesOf(const std::array<double, 4>& q, double ax[3][3]) {
  for (int i = 0; i < 3; ++i) {
    std::array<double, 3> e{0, 0, 0};
    e[i] = 1;
    const auto v = rotate(q, e);
    for (int k = 0; k < 3; ++k) ax[i][k] = v[k];
  }
}

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

std::array<double, 4> randomOrientation(PowderRandom& rng) {
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return {a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2), b * std::sin(2 * kPi * u3), b * std::cos(2 * kPi * u3)};
}

bool obbOverlap(const std::array<double, 3>& ca, const std::array<double, 4>& qa, const std::array<double, 3>& ha,
                const std::array<double, 3>& cb, const std::array<double, 4>& qb, const std::array<double, 3>& hb) {
  double A[3][3], B[3][3];
  axesOf(qa, A);
  axesOf(qb, B);
  const double d[3] = {cb[0] - ca[0], cb[1] - ca[1], cb[2] - ca[2]};
  double R[3][3], absR[3][3], t[3];
  const double eps = 1e-12;  // keeps near-parallel edge axes (cross product ~ 0) from false separations
  for (int i = 0; i < 3; ++i) {
    t[i] = dot(d, A[i]);
    for (int j = 0; j < 3; ++j) R[i][j] = dot(A[i], B[j]), absR[i][j] = std::abs(R[i][j]) + eps;
  }
  for (int i = 0; i < 3; ++i) {  // A's face normals
    const double rb = hb[0] * absR[i][0] + hb[1] * absR[i][1] + hb[2] * absR[i][2];
    if (std::abs(t[i]) > ha[i] + rb) return false;
  }
  for (int j = 0; j < 3; ++j) {  // B's face normals
    const double ra = ha[0] * absR[0][j] + ha[1] * absR[1][j] + ha[2] * absR[2][j];
    if (std::abs(t[0] * R[0][j] + t[1] * R[1][j] + t[2] * R[2][j]) > ra + hb[j]) return false;
  }
  for (int i = 0; i < 3; ++i) {  // A_i x B_j
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ha[i1] * absR[i2][j] + ha[i2] * absR[i1][j];
      const double rb = hb[j1] * absR[i][j2] + hb[j2] * absR[i][j1];
      if (std::abs(t[i2] * R[i1][j] - t[i1] * R[i2][j]) > ra + rb) return false;
    }
  }
  return true;
}

bool particlesOverlap(const ParticleShape& a, const Pose& pa, const ParticleShape& b, const Pose& pb,
                      const std::array<double, 3>& shift) {
  for (const Sphere& sa : a.spheres) {
    const auto ra = rotate(pa.orientation, sa.center);
    for (const Sphere& sb : b.spheres) {
      const auto rb = rotate(pb.orientation, sb.center);
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        const double dk = (pb.position[k] + shift[k] + rb[k]) - (pa.position[k] + ra[k]);
        d2 += dk * dk;
      }
      const double s = sa.radius + sb.radius;
      if (d2 < s * s) return true;
    }
  }
  return false;
}

InsertionResult insertRandomly(const std::vector<ParticleShape>& shapes, const InsertionBox& box, PowderRandom& rng,
                               int maxAttempts) {
  InsertionResult res;
  const std::size_t n = shapes.size();
  res.poses.resize(n);
  if (n == 0) return res;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return shapes[i].boundingRadius > shapes[j].boundingRadius; });
  double rMax = 0;
  for (const auto& s : shapes) rMax = std::max(rMax, s.boundingRadius);
  const double L[3] = {box.upper[0] - box.lower[0], box.upper[1] - box.lower[1], box.upper[2] - box.lower[2]};
  // Cells at least two of the largest bounding radii wide: every particle that can touch one in a cell is in
  // that cell's 27-cell neighbourhood.
  int nc[3];
  double cs[3];
  for (int k = 0; k < 3; ++k) {
    nc[k] = std::max(1, int(std::floor(L[k] / (2 * rMax))));
    cs[k] = L[k] / nc[k];
  }
  std::vector<std::vector<std::size_t>> cells(std::size_t(nc[0]) * nc[1] * nc[2]);
  auto cellOf = [&](const std::array<double, 3>& p, int c[3]) {
    for (int k = 0; k < 3; ++k) c[k] = std::min(nc[k] - 1, std::max(0, int((p[k] - box.lower[k]) / cs[k])));
  };
  const ParticleShape* shapePtr = shapes.data();
  for (const std::size_t idx : order) {
    const ParticleShape& s = shapes[idx];
    bool placed = false;
    for (int attempt = 0; attempt < maxAttempts && !placed; ++attempt) {
      ++res.attempts;
      Pose p;
      p.orientation = s.isClump() ? randomOrientation(rng) : std::array<double, 4>{1, 0, 0, 0};
      for (int k = 0; k < 3; ++k) p.position[k] = rng.uniform(box.lower[k], box.upper[k]);
      // Inside the box: every sphere in z, and in x, y too with walls.
      bool inside = true;
      for (const Sphere& sp : s.spheres) {
        const auto c = rotate(p.orientation, sp.center);
        for (int k = box.periodic ? 2 : 0; k < 3 && inside; ++k)
          inside = p.position[k] + c[k] - sp.radius >= box.lower[k] && p.position[k] + c[k] + sp.radius <= box.upper[k];
        if (!inside) break;
      }
      if (!inside) continue;
      int c[3];
      cellOf(p.position, c);
      // The cells to visit per direction: the 3 around c (wrapped when periodic), or all when fewer than 3.
      int visit[3][3], nv[3];
      for (int k = 0; k < 3; ++k) {
        const bool per = box.periodic && k < 2;
        nv[k] = 0;
        if (per && nc[k] < 3) {
          for (int m = 0; m < nc[k]; ++m) visit[k][nv[k]++] = m;
          continue;
        }
        for (int dd = -1; dd <= 1; ++dd) {
          int m = c[k] + dd;
          if (m < 0 || m >= nc[k]) {
            if (!per) continue;
            m = (m + nc[k]) % nc[k];
          }
          visit[k][nv[k]++] = m;
        }
      }
      bool clash = false;
      for (int iz = 0; iz < nv[2] && !clash; ++iz)
        for (int iy = 0; iy < nv[1] && !clash; ++iy)
          for (int ix = 0; ix < nv[0] && !clash; ++ix) {
            for (const std::size_t other : cells[(std::size_t(visit[2][iz]) * nc[1] + visit[1][iy]) * nc[0] + visit[0][ix]]) {
              const ParticleShape& o = shapePtr[other];
              const Pose& po = res.poses[other];
              std::array<double, 3> shift{0, 0, 0};
              if (box.periodic)  // minimum image in x and y
                for (int k = 0; k < 2; ++k) shift[k] = -L[k] * std::round((po.position[k] - p.position[k]) / L[k]);
              double d2 = 0;
              for (int k = 0; k < 3; ++k) {
                const double dk = po.position[k] + shift[k] - p.position[k];
                d2 += dk * dk;
              }
              const double rr = s.boundingRadius + o.boundingRadius;
              if (d2 >= rr * rr) continue;
              if (s.isClump() || o.isClump()) {
                ++res.obbTests;
                const auto ca = rotate(p.orientation, s.obbCenter);
                const auto cb = rotate(po.orientation, o.obbCenter);
                const std::array<double, 3> pa{p.position[0] + ca[0], p.position[1] + ca[1], p.position[2] + ca[2]};
                const std::array<double, 3> pb{po.position[0] + shift[0] + cb[0], po.position[1] + shift[1] + cb[1],
                                               po.position[2] + cb[2]};
                if (!obbOverlap(pa, p.orientation, s.obbHalf, pb, po.orientation, o.obbHalf)) continue;
              }
              res.sphereTests += std::int64_t(s.spheres.size() * o.spheres.size());
              clash = particlesOverlap(s, p, o, po, shift);
              if (clash) break;
            }
          }
      if (clash) continue;
      res.poses[idx] = p;
      cells[(std::size_t(c[2]) * nc[1] + c[1]) * nc[0] + c[0]].push_back(idx);
      placed = true;
    }
    if (!placed) {
      res.failed = int(idx);
      return res;
    }
  }
  return res;
}

}  // namespace hotm::powder
