#include "thermal/Hotm_ConductionKernels.hpp"

namespace hotm {

void conductionApply(const std::int64_t* off, std::size_t np, const int* nodes, const double* G, const double* w,
                     const double* xv, double* yv) {
  for (std::size_t p = 0; p < np; ++p) {
    // grad(x) at the point, with four partial sums per component: one sum would be bound by the latency of the
    // additions.
    const std::int64_t b = off[p], e1 = off[p + 1];
    double s0[4] = {0, 0, 0, 0}, s1[4] = {0, 0, 0, 0}, s2[4] = {0, 0, 0, 0};
    std::int64_t e = b;
    for (; e + 4 <= e1; e += 4)
      for (int u = 0; u < 4; ++u) {
        const double xa = xv[nodes[e + u]];
        const double* g = G + 3 * (e + u);
        s0[u] += g[0] * xa;
        s1[u] += g[1] * xa;
        s2[u] += g[2] * xa;
      }
    for (; e < e1; ++e) {
      const double xa = xv[nodes[e]];
      s0[0] += G[3 * e] * xa;
      s1[0] += G[3 * e + 1] * xa;
      s2[0] += G[3 * e + 2] * xa;
    }
    const double g0 = w[p] * ((s0[0] + s0[1]) + (s0[2] + s0[3]));
    const double g1 = w[p] * ((s1[0] + s1[1]) + (s1[2] + s1[3]));
    const double g2 = w[p] * ((s2[0] + s2[1]) + (s2[2] + s2[3]));
    for (std::int64_t e = b; e < e1; ++e) yv[nodes[e]] += G[3 * e] * g0 + G[3 * e + 1] * g1 + G[3 * e + 2] * g2;
  }
}

void conductionDiagonal(const std::int64_t* off, std::size_t np, const int* nodes, const double* G, const double* w,
                        double* diag) {
  for (std::size_t p = 0; p < np; ++p)
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
      diag[nodes[e]] += w[p] * (G[3 * e] * G[3 * e] + G[3 * e + 1] * G[3 * e + 1] + G[3 * e + 2] * G[3 * e + 2]);
}

void conductionApplyGeneral(const std::int64_t* off, std::size_t np, const int* nodes, const double* G,
                            const double* w, const JacobianExtras& ex, const double* x, double* y) {
  const bool corr = ex.xi && ex.xibar;
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t b = off[p], e1 = off[p + 1];
    double g[3] = {0, 0, 0}, s = 0;
    for (std::int64_t e = b; e < e1; ++e) {
      const double xa = x[nodes[e]];
      g[0] += G[3 * e] * xa;
      g[1] += G[3 * e + 1] * xa;
      g[2] += G[3 * e + 2] * xa;
      if (ex.sigma) s += ex.N[e] * xa;
    }
    double v[3];
    for (int k = 0; k < 3; ++k) v[k] = w[p] * g[k] + (ex.sigma ? s * ex.sigma[3 * p + k] : 0.0);
    const double xbv = corr ? ex.xibar[3 * p] * v[0] + ex.xibar[3 * p + 1] * v[1] + ex.xibar[3 * p + 2] * v[2] : 0.0;
    for (std::int64_t e = b; e < e1; ++e) {
      const int a = nodes[e];
      double t = G[3 * e] * v[0] + G[3 * e + 1] * v[1] + G[3 * e + 2] * v[2];
      if (corr) {
        const double* xa = ex.xi + 3 * static_cast<std::size_t>(a);
        t += ex.N[e] * (xa[0] * v[0] + xa[1] * v[1] + xa[2] * v[2] - xbv);
      }
      y[a] += t;
    }
  }
}

void conductionDiagonalGeneral(const std::int64_t* off, std::size_t np, const int* nodes, const double* G,
                               const double* w, const JacobianExtras& ex, double* diag) {
  const bool corr = ex.xi && ex.xibar;
  for (std::size_t p = 0; p < np; ++p)
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const int a = nodes[e];
      double u[3], t = 0;
      for (int k = 0; k < 3; ++k) u[k] = w[p] * G[3 * e + k] + (ex.sigma ? ex.N[e] * ex.sigma[3 * p + k] : 0.0);
      for (int k = 0; k < 3; ++k) {
        double gt = G[3 * e + k];
        if (corr) gt += ex.N[e] * (ex.xi[3 * static_cast<std::size_t>(a) + k] - ex.xibar[3 * p + k]);
        t += gt * u[k];
      }
      diag[a] += t;
    }
}

}  // namespace hotm
