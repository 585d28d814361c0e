// The integration correction (thermal/Hotm_IntegrationCorrection) on LME shape functions of a Kuhn-triangulated
// cube (perturbed nodes): the corrected test gradients satisfy the discrete divergence theorem
// sum_p V_p grad~N_a(x_p) = b_a at every node to the solver tolerance (the plain LME gradients miss it by percents
// of the largest b), and they still sum to zero at every point (conservation). Serial (each rank alone).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "discretization/Hotm_GlobalDiscretization.hpp"
#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "mesh/Hotm_TetMesh.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "thermal/Hotm_CoarseSpace.hpp"
#include "thermal/Hotm_IntegrationCorrection.hpp"
#include "../support/Hotm_TestDiscretizations.hpp"

namespace {

using Cube = hotm::test::KuhnCubeConnectivity;

TEST(IntegrationCorrection, DiscreteDivergenceTheoremAndConservation) {
  const Cube cube(6);
  ASSERT_LT(cube.diag.failedPoint, 0) << cube.diag.failure;
  const hotm::LocalDiscretization& d = cube.d;
  const hotm::MeshfreeConnectivity& c = cube.c;
  const std::size_t np = static_cast<std::size_t>(d.numPoints());
  const std::size_t nn = static_cast<std::size_t>(d.numOverlapNodes());
  ASSERT_EQ(nn, static_cast<std::size_t>(d.numOwnedNodes));  // one rank: no ghosts

  hotm::IntegrationCorrection vci(1e-12, 5000);
  const hotm::IntegrationCorrectionStats st = vci.compute(d, c);
  EXPECT_TRUE(st.converged) << st.finalResidual;
  EXPECT_GT(st.iterations, 0);

  const auto& off = c.offsets();
  std::vector<double> Gt(c.gradient().size());
  hotm::correctedGradients(off.data(), np, c.nodes().data(), c.shape().data(), c.gradient().data(), vci.xi().data(),
                           vci.xibar().data(), Gt.data());
  std::vector<double> b(3 * nn, 0.0), plain(3 * nn, 0.0), corrected(3 * nn, 0.0);
  for (std::size_t s = 0; s < d.surfaceNode.size(); ++s)
    for (int k = 0; k < 3; ++k) b[3 * static_cast<std::size_t>(d.surfaceNode[s]) + k] = d.surfaceAreaVector[3 * s + k];
  double bmax = 0;
  for (double v : b) bmax = std::max(bmax, std::abs(v));
  ASSERT_GT(bmax, 0.0);
  for (std::size_t p = 0; p < np; ++p) {
    double sum[3] = {0, 0, 0}, gmax = 0;
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
      for (int k = 0; k < 3; ++k) {
        const std::size_t a = static_cast<std::size_t>(c.nodes()[e]);
        plain[3 * a + k] += d.mpVolume[p] * c.gradient()[3 * e + k];
        corrected[3 * a + k] += d.mpVolume[p] * Gt[3 * e + k];
        sum[k] += Gt[3 * e + k];
        gmax = std::max(gmax, std::abs(Gt[3 * e + k]));
      }
    for (int k = 0; k < 3; ++k) ASSERT_LT(std::abs(sum[k]), 1e-12 * gmax) << "point " << p;  // partition of unity
  }
  double before = 0, after = 0;
  for (std::size_t i = 0; i < 3 * nn; ++i) {
    before = std::max(before, std::abs(plain[i] - b[i]));
    after = std::max(after, std::abs(corrected[i] - b[i]));
  }
  EXPECT_GT(before, 1e-3 * bmax);  // what the one-point quadrature misses
  EXPECT_LT(after, 1e-9 * bmax);
  // A second compute on the same connectivity starts from the solution: (almost) no iterations.
  const hotm::IntegrationCorrectionStats st2 = vci.compute(d, c);
  EXPECT_LE(st2.iterations, 2);
  // Jacobi alone reaches the same constraint (xi itself is defined up to a constant).
  hotm::IntegrationCorrection jacobi(1e-12, 5000, false);
  const hotm::IntegrationCorrectionStats sj = jacobi.compute(d, c);
  EXPECT_TRUE(sj.converged) << sj.finalResidual;
  EXPECT_EQ(sj.aggregates, 0);
  EXPECT_GT(st.aggregates, 1);
  std::vector<double> Gj(c.gradient().size());
  hotm::correctedGradients(off.data(), np, c.nodes().data(), c.shape().data(), c.gradient().data(), jacobi.xi().data(),
                           jacobi.xibar().data(), Gj.data());
  double gscale = 0, gdiff = 0;
  for (std::size_t i = 0; i < Gt.size(); ++i) {
    gscale = std::max(gscale, std::abs(Gt[i]));
    gdiff = std::max(gdiff, std::abs(Gt[i] - Gj[i]));
  }
  EXPECT_LT(gdiff, 1e-8 * gscale);
}

// The coarse level is the Galerkin operator P^T (M_L - M_C) P: for a coarse vector x_c, the fine residual
// R = (M_L - M_C) P x_c is mapped back to P (x_c - mean x_c) exactly (nothing is dropped on this mesh).
TEST(IntegrationCorrection, CoarseLevelInvertsTheGalerkinOperator) {
  const Cube cube(8);
  ASSERT_LT(cube.diag.failedPoint, 0) << cube.diag.failure;
  const hotm::LocalDiscretization& d = cube.d;
  const hotm::MeshfreeConnectivity& c = cube.c;
  const std::size_t np = static_cast<std::size_t>(d.numPoints());
  const std::size_t nn = static_cast<std::size_t>(d.numOverlapNodes());
  hotm::AggregationCoarseSpace coarse;
  coarse.build(d, c, 3.0, 20000);
  const int na = coarse.numAggregates();
  ASSERT_GT(na, 8);
  EXPECT_EQ(coarse.droppedCouplings(), 0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> xc(static_cast<std::size_t>(na));
  double mean = 0;
  for (double& v : xc) {
    v = u(rng);
    mean += v / na;
  }
  const auto& agg = coarse.ownedAggregate();
  std::vector<double> v(nn), y(nn, 0.0);
  for (std::size_t a = 0; a < nn; ++a) v[a] = xc[static_cast<std::size_t>(agg[a])];
  const auto& off = c.offsets();
  for (std::size_t p = 0; p < np; ++p) {
    double vbar = 0;
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) vbar += c.shape()[e] * v[static_cast<std::size_t>(c.nodes()[e])];
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const std::size_t a = static_cast<std::size_t>(c.nodes()[e]);
      y[a] += d.mpVolume[p] * c.shape()[e] * (v[a] - vbar);
    }
  }
  hotm::mv_t R(d.ownedNodeMap, 1), Z(d.ownedNodeMap, 1);
  {
    auto r = R.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (std::size_t a = 0; a < nn; ++a) r(a, 0) = y[a];
  }
  Z.putScalar(0.0);
  coarse.apply(R, Z);
  auto z = Z.getLocalViewHost(Tpetra::Access::ReadOnly);
  double worst = 0;
  for (std::size_t a = 0; a < nn; ++a) worst = std::max(worst, std::abs(z(a, 0) - (v[a] - mean)));
  EXPECT_LT(worst, 1e-8);
}

// On a cube of 16 x 16 x 16 cells the two-level CG needs fewer iterations than Jacobi alone (measured 2026-12-16:
// 32 against 53 to 1e-8, with 64 aggregates); both reach the tolerance.
TEST(IntegrationCorrection, TwoLevelNeedsFewerIterations) {
  const Cube cube(16);
  ASSERT_LT(cube.diag.failedPoint, 0) << cube.diag.failure;
  hotm::IntegrationCorrection two(1e-8, 5000, true), jacobi(1e-8, 5000, false);
  const auto s2 = two.compute(cube.d, cube.c), sj = jacobi.compute(cube.d, cube.c);
  EXPECT_TRUE(s2.converged);
  EXPECT_TRUE(sj.converged);
  EXPECT_LT(s2.iterations, sj.iterations) << "two-level " << s2.iterations << ", Jacobi " << sj.iterations;
  std::printf("two-level %d iterations (%d aggregates), Jacobi %d\n", s2.iterations, s2.aggregates, sj.iterations);
}

}  // namespace
