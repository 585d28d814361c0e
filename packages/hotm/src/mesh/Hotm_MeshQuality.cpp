#include "mesh/Hotm_MeshQuality.hpp"

#include <cmath>
#include <cstdio>

namespace hotm {
namespace {

void sub(const double* a, const double* b, double* r) {
  for (int k = 0; k < 3; ++k) r[k] = a[k] - b[k];
}
void cross(const double* u, const double* v, double* r) {
  r[0] = u[1] * v[2] - u[2] * v[1];
  r[1] = u[2] * v[0] - u[0] * v[2];
  r[2] = u[0] * v[1] - u[1] * v[0];
}
double dot(const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
double norm(const double* u) { return std::sqrt(dot(u, u)); }

}  // namespace

double tetRadiusRatio(const double* a, const double* b, const double* c, const double* d) {
  double u[3], v[3], w[3];
  sub(b, a, u);
  sub(c, a, v);
  sub(d, a, w);
  double vw[3], wu[3], uv[3];
  cross(v, w, vw);
  cross(w, u, wu);
  cross(u, v, uv);
  const double sixV = std::abs(dot(u, vw));
  if (sixV == 0) return 0.0;
  // Circumradius: |u^2 (v x w) + v^2 (w x u) + w^2 (u x v)| / (2 * 6V).
  double m[3];
  for (int k = 0; k < 3; ++k) m[k] = dot(u, u) * vw[k] + dot(v, v) * wu[k] + dot(w, w) * uv[k];
  const double R = norm(m) / (2.0 * sixV);
  // Inradius: 3V / (sum of face areas); the fourth face is (c - b) x (d - b).
  double cb[3], db[3], f4[3];
  sub(c, b, cb);
  sub(d, b, db);
  cross(cb, db, f4);
  const double area = 0.5 * (norm(vw) + norm(wu) + norm(uv) + norm(f4));
  const double r = 0.5 * sixV / area;
  return 3.0 * r / R;
}

MeshQualityStats meshQuality(const TetMesh& mesh) {
  MeshQualityStats s;
  const double* x = mesh.coords.data();
  double sum = 0;
  for (std::int64_t t = 0; t < mesh.numTets(); ++t) {
    const std::int64_t* n = &mesh.tets[4 * t];
    const double q = tetRadiusRatio(x + 3 * n[0], x + 3 * n[1], x + 3 * n[2], x + 3 * n[3]);
    sum += q;
    if (q < 0.1) ++s.below01;
    if (q < s.worst || s.worstTet < 0) s.worst = q, s.worstTet = t;
  }
  if (mesh.numTets() > 0) s.mean = sum / double(mesh.numTets());
  return s;
}

std::string meshSummary(const TetMesh& mesh, const MeshQualityStats& q) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%lld tets (= material points), %lld nodes; radius ratio 3 r_in/R_circ: worst %.3f, mean %.3f, "
                "%lld below 0.1",
                static_cast<long long>(mesh.numTets()), static_cast<long long>(mesh.numNodes()), q.worst, q.mean,
                static_cast<long long>(q.below01));
  return buf;
}

}  // namespace hotm
