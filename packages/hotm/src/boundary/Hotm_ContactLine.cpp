#include "boundary/Hotm_ContactLine.hpp"

#include <cmath>

#include "boundary/Hotm_SurfaceNeighbourhood.hpp"

namespace hotm {

ContactLineStats addContactLineForces(const SurfaceState& s, const std::vector<char>& inner, const double* coef,
                                      double reach, double* force) {
  ContactLineStats st;
  if (!s.cloudGroup || !s.triangleCloud || s.count == 0) return st;
  std::vector<std::int64_t> owned(s.cloudCount, -1);
  for (std::size_t i = 0; i < s.count; ++i) owned[static_cast<std::size_t>(s.cloudIndex[i])] = static_cast<std::int64_t>(i);
  // Rim pull: sum over the inner triangles at each free owned vertex of dA_t/dx_a = n_t x (x_c - x_b) / 2, (a, b, c)
  // counterclockwise; in the triangle's plane, normal to the opposite edge, pointing away from it.
  std::vector<double> rim(3 * s.count, 0.0);
  std::vector<char> onRim(s.count, 0);
  for (std::size_t t = 0; t < s.triangleCount; ++t) {
    const std::int64_t* v = s.triangleCloud + 3 * t;
    if (!inner[v[0]] && !inner[v[1]] && !inner[v[2]]) continue;
    const double* x0 = s.cloudPosition + 3 * v[0];
    const double* x1 = s.cloudPosition + 3 * v[1];
    const double* x2 = s.cloudPosition + 3 * v[2];
    const double u[3] = {x1[0] - x0[0], x1[1] - x0[1], x1[2] - x0[2]}, w[3] = {x2[0] - x0[0], x2[1] - x0[1], x2[2] - x0[2]};
    double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 0)) continue;
    for (double& c : n) c /= len;
    for (int k = 0; k < 3; ++k) {
      const std::int64_t a = v[k];
      if (inner[a] || owned[a] < 0) continue;
      const std::size_t i = static_cast<std::size_t>(owned[a]);
      const double* xb = s.cloudPosition + 3 * v[(k + 1) % 3];
      const double* xc = s.cloudPosition + 3 * v[(k + 2) % 3];
      const double e[3] = {xc[0] - xb[0], xc[1] - xb[1], xc[2] - xb[2]};
      rim[3 * i] += 0.5 * (n[1] * e[2] - n[2] * e[1]);
      rim[3 * i + 1] += 0.5 * (n[2] * e[0] - n[0] * e[2]);
      rim[3 * i + 2] += 0.5 * (n[0] * e[1] - n[1] * e[0]);
      onRim[i] = 1;
    }
  }
  std::vector<std::int64_t> rimEntries;
  std::vector<std::size_t> rimNodes;
  for (std::size_t i = 0; i < s.count; ++i)
    if (onRim[i]) {
      rimEntries.push_back(s.cloudIndex[i]);
      rimNodes.push_back(i);
    }
  st.rimNodes = static_cast<long long>(rimNodes.size());
  // Bridge: towards the nearest free node of the other body, with the rim length share |P r| (P: the tangent
  // plane of the node; r the rim pull per unit sigma, whose in-plane length is the node's share of the rim).
  const std::vector<std::int64_t> partner = nearestOfOtherBody(s, rimEntries, reach, inner.data());
  for (std::size_t r = 0; r < rimNodes.size(); ++r) {
    const std::size_t i = rimNodes[r];
    const double c = coef[i];
    if (!(c > 0)) continue;
    const double* n = s.cloudNormal + 3 * s.cloudIndex[i];
    double* f = force + 3 * i;
    const double* ri = rim.data() + 3 * i;
    const double rn = ri[0] * n[0] + ri[1] * n[1] + ri[2] * n[2];
    const double pt[3] = {ri[0] - rn * n[0], ri[1] - rn * n[1], ri[2] - rn * n[2]};
    const double ell = std::sqrt(pt[0] * pt[0] + pt[1] * pt[1] + pt[2] * pt[2]);
    for (int q = 0; q < 3; ++q) f[q] += c * ri[q];
    if (partner[r] < 0) continue;
    const double* xa = s.cloudPosition + 3 * s.cloudIndex[i];
    const double* xp = s.cloudPosition + 3 * partner[r];
    const double g[3] = {xp[0] - xa[0], xp[1] - xa[1], xp[2] - xa[2]};
    const double gl = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (!(gl > 0)) continue;
    ++st.bridged;
    for (int q = 0; q < 3; ++q) f[q] += c * ell * g[q] / gl;
  }
  return st;
}

}  // namespace hotm
