// The symmetric integration correction (thermal/Hotm_SymmetricCorrection) on LME shape functions of a perturbed
// Kuhn-triangulated cube: the corrected gradients sum to zero at every point (conservation), reproduce linear
// fields exactly (the temperature gradient), and satisfy the discrete divergence theorem
// sum_p V_p G^_a(x_p) = b_a at every node to the solver tolerance, where the LME gradients miss it by percents.
// They are also no less accurate than the LME gradients on a quadratic field. Serial (each rank alone).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <Eigen/Dense>

#include "discretization/Hotm_GlobalDiscretization.hpp"
#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "mesh/Hotm_TetMesh.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "thermal/Hotm_CompressedGradients.hpp"
#include "thermal/Hotm_LinearCoarseSpace.hpp"
#include "thermal/Hotm_SymmetricCorrection.hpp"
#include "../support/Hotm_TestDiscretizations.hpp"

TEST(SymmetricCorrection, ConservationLinearConsistencyAndDivergenceTheorem) {
  hotm::LocalDiscretization d = hotm::test::kuhnCubeAlone(8);
  hotm::MeshfreeParameters mp;
  hotm::MeshfreeConnectivity c(mp);
  const auto diag = c.rebuild(d.mpX.data(), d.mpSpacing.data(), d.mpGid.data(), static_cast<std::size_t>(d.numPoints()),
                              d.nodeX0.data(), d.nodeGid.data(), static_cast<std::size_t>(d.numOverlapNodes()));
  ASSERT_LT(diag.failedPoint, 0) << diag.failure;
  const std::size_t np = static_cast<std::size_t>(d.numPoints()), nn = static_cast<std::size_t>(d.numOverlapNodes());
  hotm::SymmetricCorrection sym(1e-12, 5000);
  const hotm::SymmetricCorrectionStats st = sym.compute(d, c);
  EXPECT_TRUE(st.converged) << st.finalResidual;
  EXPECT_GT(st.iterations, 0);
  EXPECT_GT(st.aggregates, 1);  // the two-level preconditioner is the default
  const auto& Gh = sym.gradients();
  const auto& G = c.gradient();
  ASSERT_EQ(Gh.size(), G.size());
  const auto& off = c.offsets();
  const double* X = c.nodePositions().data();
  std::vector<double> b(3 * nn, 0.0), plain(3 * nn, 0.0), corrected(3 * nn, 0.0);
  for (std::size_t s = 0; s < d.surfaceNode.size(); ++s)
    for (int k = 0; k < 3; ++k) b[3 * static_cast<std::size_t>(d.surfaceNode[s]) + k] = d.surfaceAreaVector[3 * s + k];
  double bmax = 0, errL = 0, errS = 0, ref = 0;
  for (double v : b) bmax = std::max(bmax, std::abs(v));
  for (std::size_t p = 0; p < np; ++p) {
    double sum[3] = {0, 0, 0}, lin[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, gmax = 0;
    double gl[3] = {0, 0, 0}, gs[3] = {0, 0, 0};
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const std::size_t a = static_cast<std::size_t>(c.nodes()[e]);
      const double* xa = X + 3 * a;
      const double T = xa[0] * xa[0] + xa[1] * xa[2];  // a quadratic field
      for (int k = 0; k < 3; ++k) {
        plain[3 * a + k] += d.mpVolume[p] * G[3 * e + k];
        corrected[3 * a + k] += d.mpVolume[p] * Gh[3 * e + k];
        sum[k] += Gh[3 * e + k];
        for (int j = 0; j < 3; ++j) lin[k][j] += Gh[3 * e + k] * xa[j];
        gmax = std::max(gmax, std::abs(Gh[3 * e + k]));
        gl[k] += G[3 * e + k] * T;
        gs[k] += Gh[3 * e + k] * T;
      }
    }
    for (int k = 0; k < 3; ++k) {
      ASSERT_LT(std::abs(sum[k]), 1e-12 * gmax) << "point " << p;  // partition of unity
      for (int j = 0; j < 3; ++j) ASSERT_NEAR(lin[k][j], k == j ? 1.0 : 0.0, 1e-9) << "point " << p;  // linear fields
    }
    const double* xp = &d.mpX[3 * p];
    const double ex[3] = {2 * xp[0], xp[2], xp[1]};
    for (int k = 0; k < 3; ++k) {
      errL += d.mpVolume[p] * (gl[k] - ex[k]) * (gl[k] - ex[k]);
      errS += d.mpVolume[p] * (gs[k] - ex[k]) * (gs[k] - ex[k]);
      ref += d.mpVolume[p] * ex[k] * ex[k];
    }
  }
  double before = 0, after = 0;
  for (std::size_t i = 0; i < 3 * nn; ++i) {
    before = std::max(before, std::abs(plain[i] - b[i]));
    after = std::max(after, std::abs(corrected[i] - b[i]));
  }
  EXPECT_GT(before, 1e-3 * bmax);  // what the one-point quadrature misses
  EXPECT_LT(after, 1e-9 * bmax);
  // Measured 2.08e-2 against 2.15e-2 for the LME gradients (relative L2 error of grad(x^2 + y z)).
  EXPECT_LT(std::sqrt(errS / ref), 1.05 * std::sqrt(errL / ref));
  // A second compute on the same connectivity starts from the solution.
  EXPECT_LE(sym.compute(d, c).iterations, 2);
}

namespace {

struct Cube : hotm::test::KuhnCubeConnectivity {
  std::vector<double> xbar, cinv;  // the points' frames, as the correction computes them
  explicit Cube(int n) : KuhnCubeConnectivity(n) {
    const std::size_t np = c.numPoints();
    xbar.assign(3 * np, 0.0);
    cinv.assign(9 * np, 0.0);
    const double* X = c.nodePositions().data();
    for (std::size_t p = 0; p < np; ++p) {
      Eigen::Vector3d xb = Eigen::Vector3d::Zero();
      for (std::int64_t e = c.offsets()[p]; e < c.offsets()[p + 1]; ++e)
        xb += c.shape()[e] * Eigen::Vector3d(X + 3 * static_cast<std::size_t>(c.nodes()[e]));
      Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
      for (std::int64_t e = c.offsets()[p]; e < c.offsets()[p + 1]; ++e) {
        const Eigen::Vector3d dx = Eigen::Vector3d(X + 3 * static_cast<std::size_t>(c.nodes()[e])) - xb;
        C += c.shape()[e] * dx * dx.transpose();
      }
      const Eigen::Matrix3d Ci = C.inverse();
      for (int k = 0; k < 3; ++k) xbar[3 * p + k] = xb[k];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) cinv[9 * p + 3 * i + j] = Ci(i, j);
    }
  }
  // y = L v (one column), written out from the definition: per point V_p N_a (v_a - vbar_p - dx_a^T C_p^-1 E_p).
  std::vector<double> applyL(const std::vector<double>& v) const {
    std::vector<double> y(v.size(), 0.0);
    const double* X = c.nodePositions().data();
    for (std::size_t p = 0; p < c.numPoints(); ++p) {
      double vb = 0, E[3] = {0, 0, 0};
      for (std::int64_t e = c.offsets()[p]; e < c.offsets()[p + 1]; ++e) {
        const std::size_t a = static_cast<std::size_t>(c.nodes()[e]);
        vb += c.shape()[e] * v[a];
        for (int i = 0; i < 3; ++i) E[i] += c.shape()[e] * (X[3 * a + i] - xbar[3 * p + i]) * v[a];
      }
      for (std::int64_t e = c.offsets()[p]; e < c.offsets()[p + 1]; ++e) {
        const std::size_t a = static_cast<std::size_t>(c.nodes()[e]);
        double q = 0;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) q += (X[3 * a + i] - xbar[3 * p + i]) * cinv[9 * p + 3 * i + j] * E[j];
        y[a] += d.mpVolume[p] * c.shape()[e] * (v[a] - vb - q);
      }
    }
    return y;
  }
};

// The coarse level solves the Galerkin problem exactly: for v = P v_c (a random piecewise-linear field on the
// aggregates), P A_c^-1 P^T L v = v up to the null space of L, so L of the answer is L v.
TEST(LinearCoarseSpace, InvertsTheGalerkinOperator) {
  const Cube cube(8);
  ASSERT_LT(cube.diag.failedPoint, 0) << cube.diag.failure;
  const std::size_t nn = static_cast<std::size_t>(cube.d.numOverlapNodes());
  hotm::LinearAggregationCoarseSpace coarse;
  coarse.build(cube.d, cube.c, cube.xbar.data(), cube.cinv.data(), 3.0, 20000);
  const int na = coarse.numAggregates();
  ASSERT_GT(na, 8);
  // v = P v_c with the coarse space's own functions: 1 and (x - c_I) / H on the nodes of aggregate I. The
  // aggregates and centroids are not exposed, so v is built through apply() itself: v = P (random coarse vector)
  // is obtained as P e for e = A_c^-1 P^T r with r random, which is a piecewise-linear field.
  const auto coarseSolve = [&](const std::vector<double>& r) {  // P A_c^-1 P^T r, one column
    hotm::mv_t R(cube.d.ownedNodeMap, 1), Z(cube.d.ownedNodeMap, 1);
    {
      auto rv = R.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (std::size_t a = 0; a < nn; ++a) rv(a, 0) = r[a];
    }
    Z.putScalar(0.0);
    coarse.apply(R, Z);
    std::vector<double> z(nn);
    auto zv = Z.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (std::size_t a = 0; a < nn; ++a) z[a] = zv(a, 0);
    return z;
  };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> r(nn);
  for (double& x : r) x = u(rng);
  const std::vector<double> v = coarseSolve(r);
  const std::vector<double> y = cube.applyL(v);
  const std::vector<double> z = coarseSolve(y);
  const std::vector<double> ly = cube.applyL(z);
  double num = 0, den = 0;
  for (std::size_t a = 0; a < nn; ++a) {
    num += (ly[a] - y[a]) * (ly[a] - y[a]);
    den += y[a] * y[a];
  }
  ASSERT_GT(den, 0);
  EXPECT_LT(std::sqrt(num / den), 1e-6);
}

// One aggregate for the whole body: its four functions are all linear fields (the null space of L), so the
// coarse level must build (no failed factorization of a round-off block) and add nothing.
TEST(LinearCoarseSpace, SingleAggregateAddsNothing) {
  const Cube cube(6);
  ASSERT_LT(cube.diag.failedPoint, 0) << cube.diag.failure;
  hotm::LinearAggregationCoarseSpace coarse;
  coarse.build(cube.d, cube.c, cube.xbar.data(), cube.cinv.data(), 1000.0, 20000);
  ASSERT_EQ(coarse.numAggregates(), 1);
  hotm::mv_t R(cube.d.ownedNodeMap, 3), Z(cube.d.ownedNodeMap, 3);
  R.randomize();
  Z.putScalar(0.0);
  coarse.apply(R, Z);
  Teuchos::Array<double> zn(3);
  Z.normInf(zn());
  for (int k = 0; k < 3; ++k) EXPECT_LT(zn[k], 1e-10) << "column " << k;  // R's entries are of order 1
}

// On a cube of 16 x 16 x 16 cells the two-level CG needs far fewer iterations than Jacobi alone, and both give the
// same corrected gradients to the tolerance's order.
TEST(SymmetricCorrection, TwoLevelNeedsFewerIterations) {
  const Cube cube(16);
  ASSERT_LT(cube.diag.failedPoint, 0) << cube.diag.failure;
  hotm::SymmetricCorrection two(1e-8, 5000, true), jacobi(1e-8, 5000, false);
  const auto s2 = two.compute(cube.d, cube.c), sj = jacobi.compute(cube.d, cube.c);
  EXPECT_TRUE(s2.converged);
  EXPECT_TRUE(sj.converged);
  EXPECT_GT(s2.aggregates, 8);
  EXPECT_EQ(sj.aggregates, 0);
  EXPECT_LT(2 * s2.iterations, sj.iterations) << "two-level " << s2.iterations << ", Jacobi " << sj.iterations;
  double diff = 0, gmax = 0;
  for (std::size_t i = 0; i < two.gradients().size(); ++i) {
    diff = std::max(diff, std::abs(two.gradients()[i] - jacobi.gradients()[i]));
    gmax = std::max(gmax, std::abs(jacobi.gradients()[i]));
  }
  EXPECT_LT(diff, 1e-5 * gmax);
  std::printf("two-level %d iterations (%d aggregates, %.3f s coarse set-up), Jacobi %d\n", s2.iterations,
              s2.aggregates, s2.coarseSeconds, sj.iterations);
}

// The portable and the vector (AVX2) point loops of L give the same corrected gradients (to round-off: the
// same CG, its sums in another order).
TEST(SymmetricCorrection, PortableAndVectorLoopsAgree) {
  if (std::string(hotm::conductionKernelName()) != "avx2") GTEST_SKIP() << "no AVX2 and FMA on this CPU";
  const Cube cube(8);
  ASSERT_LT(cube.diag.failedPoint, 0) << cube.diag.failure;
  hotm::conductionKernelForcePortable(true);
  hotm::SymmetricCorrection portable(1e-10, 5000);
  const auto sp = portable.compute(cube.d, cube.c);
  hotm::conductionKernelForcePortable(false);
  hotm::SymmetricCorrection vector(1e-10, 5000);
  const auto sv = vector.compute(cube.d, cube.c);
  EXPECT_TRUE(sp.converged);
  EXPECT_TRUE(sv.converged);
  double diff = 0, gmax = 0;
  for (std::size_t i = 0; i < portable.gradients().size(); ++i) {
    diff = std::max(diff, std::abs(portable.gradients()[i] - vector.gradients()[i]));
    gmax = std::max(gmax, std::abs(portable.gradients()[i]));
  }
  EXPECT_LT(diff, 1e-8 * gmax) << "kernel " << hotm::conductionKernelName();
  std::printf("portable %d and %s %d iterations; gradients %.1e apart (relative)\n", sp.iterations,
              hotm::conductionKernelName(), sv.iterations, diff / gmax);
}

}  // namespace

// The two-level solve does not depend on where the body is: a cube 1 mm from the origin converges like the one
// at the origin. (With the coarse null space held off by a 1e-9 regularization alone, CG stalled at a residual of
// 3e-3 there; the coarse level now pins one aggregate per component.)
TEST(SymmetricCorrection, TwoLevelIsTranslationInvariant) {
  int its[2] = {0, 0};
  for (int t = 0; t < 2; ++t) {
    Teuchos::RCP<const Teuchos::Comm<int>> self = Teuchos::rcp(new Teuchos::SerialComm<int>());
    hotm::TetMesh m = hotm::test::kuhnCube(5, 1e-5, 0.2);
    for (std::size_t i = 0; i < m.coords.size(); i += 3) m.coords[i] += t * 1e-3;
    hotm::GlobalDiscretization g = hotm::discretize(m);
    std::vector<int> part(static_cast<std::size_t>(g.numNodes()), 0);
    hotm::LocalDiscretization d = hotm::distribute(self, g, part);
    hotm::MeshfreeParameters mp;
    hotm::MeshfreeConnectivity c(mp);
    c.rebuild(d.mpX.data(), d.mpSpacing.data(), d.mpGid.data(), static_cast<std::size_t>(d.numPoints()),
              d.nodeX0.data(), d.nodeGid.data(), static_cast<std::size_t>(d.numOverlapNodes()));
    hotm::SymmetricCorrection sym(1e-10, 3000, true, 4.0);
    const auto st = sym.compute(d, c);
    EXPECT_TRUE(st.converged) << "offset " << t << " mm: residual " << st.finalResidual;
    EXPECT_GT(st.aggregates, 1);
    its[t] = st.iterations;
  }
  EXPECT_LE(std::abs(its[1] - its[0]), 3) << its[0] << " iterations at the origin, " << its[1] << " at 1 mm";
}

// The kept coarse level as restart state: a correction that loads another's saved coarse level and warm start
// computes the next connectivity bit for bit as that one does (what keeps restarts bit-identical), while one that
// builds its own coarse level there agrees only to the tolerance.
TEST(SymmetricCorrection, SavedCoarseLevelReproducesTheNextSolve) {
  hotm::LocalDiscretization d = hotm::test::kuhnCubeAlone(6);
  hotm::MeshfreeParameters mp;
  hotm::MeshfreeConnectivity c1(mp), c2(mp);
  const std::size_t np = static_cast<std::size_t>(d.numPoints()), nn = static_cast<std::size_t>(d.numOverlapNodes());
  c1.rebuild(d.mpX.data(), d.mpSpacing.data(), d.mpGid.data(), np, d.nodeX0.data(), d.nodeGid.data(), nn);
  // The nodes moved by a smooth field of 2% of the spacing.
  std::vector<double> x2(d.nodeX0);
  double h = 0;
  for (double s : d.mpSpacing) h = std::max(h, s);
  for (std::size_t a = 0; a < nn; ++a)
    for (int k = 0; k < 3; ++k) x2[3 * a + k] += 0.02 * h * std::sin(3.0 * d.nodeX0[3 * a + (k + 1) % 3] / (6 * h) + k);
  const auto diag = c2.rebuild(d.mpX.data(), d.mpSpacing.data(), d.mpGid.data(), np, x2.data(), d.nodeGid.data(), nn);
  ASSERT_LT(diag.failedPoint, 0) << diag.failure;
  hotm::SymmetricCorrection a(1e-10, 3000);
  const auto s1 = a.compute(d, c1);
  ASSERT_TRUE(s1.coarseBuilt);
  std::vector<double> global, nodal(hotm::SymmetricCorrection::kCoarseNodal * static_cast<std::size_t>(d.numOwnedNodes));
  a.saveCoarse(global, nodal);
  hotm::SymmetricCorrection b(1e-10, 3000), fresh(1e-10, 3000);
  b.warmStart() = a.warmStart();
  fresh.warmStart() = a.warmStart();
  b.loadCoarse(d, global, nodal);
  const auto sa = a.compute(d, c2), sb = b.compute(d, c2), sf = fresh.compute(d, c2);
  ASSERT_TRUE(sa.solved);
  EXPECT_FALSE(sa.coarseBuilt);  // kept: it still converges at its first rate
  EXPECT_FALSE(sb.coarseBuilt);
  EXPECT_TRUE(sf.coarseBuilt);
  EXPECT_EQ(sa.iterations, sb.iterations);
  EXPECT_TRUE(a.gradients() == b.gradients()) << "the loaded coarse level preconditions differently";
  EXPECT_FALSE(a.gradients() == fresh.gradients()) << "the test cannot tell a loaded coarse level from a new one";
  EXPECT_TRUE(sa.converged && sf.converged);
}

// The extrapolated start on a smoothly accelerating motion (x = X0 + s^2 u(X), one connectivity per step): the
// solves converge, they take fewer CG iterations in all than from the last xi, and a correction given another's
// warm start, xi history and coarse level computes that one's next gradients bit for bit (the restart state).
TEST(SymmetricCorrection, ExtrapolatedStartOnSmoothMotion) {
  hotm::LocalDiscretization d = hotm::test::kuhnCubeAlone(6);
  hotm::MeshfreeParameters mp;
  const std::size_t np = static_cast<std::size_t>(d.numPoints()), nn = static_cast<std::size_t>(d.numOverlapNodes());
  double h = 0;
  for (double s : d.mpSpacing) h = std::max(h, s);
  hotm::SymmetricCorrection ext(1e-6, 3000, true, 4.0, 1500, 0.0, 2), plain(1e-6, 3000, true, 4.0, 1500, 0.0, 0);
  int itsExt = 0, itsPlain = 0;
  const int steps = 10;
  for (int s = 0; s <= steps; ++s) {
    std::vector<double> x(d.nodeX0);
    const double f = 0.002 * s * s;  // 20% of the spacing at the end
    for (std::size_t a = 0; a < nn; ++a)
      for (int k = 0; k < 3; ++k) x[3 * a + k] += f * h * std::sin(3.0 * d.nodeX0[3 * a + (k + 1) % 3] / (6 * h) + k);
    hotm::MeshfreeConnectivity c(mp);
    const auto diag = c.rebuild(d.mpX.data(), d.mpSpacing.data(), d.mpGid.data(), np, x.data(), d.nodeGid.data(), nn);
    ASSERT_LT(diag.failedPoint, 0) << diag.failure;
    if (s == steps) {
      // A copy of ext's state before this call reproduces it.
      hotm::SymmetricCorrection copy(1e-6, 3000, true, 4.0, 1500, 0.0, 2);
      std::vector<double> global, nodal(hotm::SymmetricCorrection::kCoarseNodal * static_cast<std::size_t>(d.numOwnedNodes));
      ext.saveCoarse(global, nodal);
      copy.loadCoarse(d, global, nodal);
      copy.warmStart() = ext.warmStart();
      copy.history() = ext.history();
      ASSERT_GE(ext.history().count, 3);  // the quadratic start is in use
      const auto sc = copy.compute(d, c);
      const auto se = ext.compute(d, c);
      EXPECT_EQ(sc.iterations, se.iterations);
      EXPECT_TRUE(copy.gradients() == ext.gradients()) << "the history does not reproduce the start";
      itsExt += se.iterations;
      EXPECT_TRUE(se.converged) << "step " << s << ": " << se.finalResidual;
    } else {
      const auto se = ext.compute(d, c);
      EXPECT_TRUE(se.converged) << "step " << s << ": " << se.finalResidual;
      itsExt += se.iterations;
    }
    const auto sp = plain.compute(d, c);
    EXPECT_TRUE(sp.converged) << "step " << s << ": " << sp.finalResidual;
    itsPlain += sp.iterations;
  }
  EXPECT_LT(itsExt, itsPlain) << "extrapolated " << itsExt << " CG iterations, plain " << itsPlain;
  std::printf("CG iterations over %d moved steps: extrapolated start %d, last xi %d\n", steps, itsExt, itsPlain);
}
