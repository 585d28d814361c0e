// The factored copy of the LME gradients (thermal/Hotm_FactoredGradients) on the LME shape functions of a
// perturbed Kuhn-triangulated cube: every gradient is found to be N times an affine function of the node position
// (to 1e-12), the copy holds N exactly, its products (symmetric, corrected test gradients, k'(T) term) and
// diagonals agree with the double kernels to 1e-12 of their scale whatever the blocking and the kernel (portable,
// AVX2, AVX-512), and gradients that are not of that form are refused. Serial (each rank alone).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "discretization/Hotm_GlobalDiscretization.hpp"
#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "thermal/Hotm_CompressedGradients.hpp"
#include "thermal/Hotm_ConductionKernels.hpp"
#include "thermal/Hotm_FactoredGradients.hpp"
#include "../support/Hotm_TestDiscretizations.hpp"

namespace {

// A perturbed Kuhn cube with its connectivity, weights w_p = V_p k, a random xi per node, its point averages
// xibar, and sigma.
struct Case {
  hotm::LocalDiscretization d;
  hotm::MeshfreeParameters mp;
  hotm::MeshfreeConnectivity c;
  std::size_t np = 0, nn = 0;
  std::vector<double> w, xi, xibar, sigma, x;
  explicit Case(int n) : d(hotm::test::kuhnCubeAlone(n)), c(mp) {
    const auto diag = c.rebuild(d.mpX.data(), d.mpSpacing.data(), d.mpGid.data(), static_cast<std::size_t>(d.numPoints()),
                                d.nodeX0.data(), d.nodeGid.data(), static_cast<std::size_t>(d.numOverlapNodes()));
    EXPECT_LT(diag.failedPoint, 0) << diag.failure;
    np = static_cast<std::size_t>(d.numPoints());
    nn = static_cast<std::size_t>(d.numOverlapNodes());
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-0.5, 0.5);
    w.resize(np);
    for (std::size_t p = 0; p < np; ++p) w[p] = d.mpVolume[p] * 7.0 * (1.5 + U(rng));
    xi.resize(3 * nn);
    for (auto& v : xi) v = 1e4 * U(rng);  // 1/m: the size of 1/h
    xibar.assign(3 * np, 0.0);
    sigma.resize(3 * np);
    for (std::size_t p = 0; p < np; ++p) {
      for (std::int64_t e = c.offsets()[p]; e < c.offsets()[p + 1]; ++e)
        for (int k = 0; k < 3; ++k) xibar[3 * p + k] += c.shape()[e] * xi[3 * static_cast<std::size_t>(c.nodes()[e]) + k];
      for (int k = 0; k < 3; ++k) sigma[3 * p + k] = d.mpVolume[p] * 1e6 * U(rng);  // V k' grad T, W/K
    }
    x.resize(nn);
    for (auto& v : x) v = 300 + 100 * U(rng);
  }
  hotm::JacobianExtras extras(bool corrected, bool withSigma) const {
    hotm::JacobianExtras ex;
    ex.N = c.shape().data();
    if (corrected) {
      ex.xi = xi.data();
      ex.xibar = xibar.data();
    }
    if (withSigma) ex.sigma = sigma.data();
    return ex;
  }
  std::vector<double> reference(const hotm::JacobianExtras& ex) const {
    std::vector<double> y(nn, 0.0);
    hotm::conductionApplyGeneral(c.offsets().data(), np, c.nodes().data(), c.gradient().data(), w.data(), ex, x.data(), y.data());
    return y;
  }
  bool assign(hotm::FactoredGradients& f) const {
    return f.assign(c.offsets().data(), np, c.gradient().data(), c.shape().data(), c.nodes().data(), c.nodePositions().data());
  }
};

double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double a : v) m = std::max(m, std::abs(a));
  return m;
}
double maxDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

TEST(FactoredGradients, LmeGradientsAreOfTheFactoredForm) {
  const Case k(5);
  hotm::FactoredGradients f;
  ASSERT_TRUE(k.assign(f)) << "fit error " << f.fitError() << " at point " << f.worstPoint();
  EXPECT_LT(f.fitError(), 1e-12);
  EXPECT_EQ(f.numPoints(), k.np);
  const auto& off = k.c.offsets();
  double worst = 0;
  for (std::size_t p = 0; p < k.np; ++p) {
    double gmax = 0;
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
      for (int c = 0; c < 3; ++c) gmax = std::max(gmax, std::abs(k.c.gradient()[3 * e + c]));
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const auto i = static_cast<std::size_t>(e - off[p]);
      ASSERT_EQ(f.shape(p, i), k.c.shape()[e]);  // N is kept as it is
      double g[3];
      f.gradient(p, i, g);
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(g[c] - k.c.gradient()[3 * e + c]) / gmax);
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(FactoredGradients, ProductsAndDiagonalsMatchTheDoubleKernels) {
  const Case k(5);
  for (std::size_t bp : {std::size_t(1), std::size_t(7), std::size_t(1024)}) {
    hotm::FactoredGradients f;
    f.blockPoints = bp;
    ASSERT_TRUE(k.assign(f));
    for (int variant = 0; variant < 4; ++variant) {
      const bool corrected = variant & 1, withSigma = variant & 2;
      const hotm::JacobianExtras ex = k.extras(corrected, withSigma);
      const std::vector<double> ref = k.reference(ex);
      const double scale = maxAbs(ref);
      ASSERT_GT(scale, 0.0);
      std::vector<double> y(k.nn, 0.0);
      if (variant == 0)
        f.apply(k.w.data(), k.x.data(), y.data());
      else
        f.applyGeneral(k.w.data(), ex, k.x.data(), y.data());
      EXPECT_LT(maxDiff(y, ref), 1e-12 * scale) << "blocks of " << bp << ", corrected " << corrected << ", sigma " << withSigma;
      std::vector<double> dref(k.nn, 0.0), dval(k.nn, 0.0);
      hotm::conductionDiagonalGeneral(k.c.offsets().data(), k.np, k.c.nodes().data(), k.c.gradient().data(), k.w.data(), ex,
                                      dref.data());
      f.diagonalGeneral(k.w.data(), ex, dval.data());
      EXPECT_LT(maxDiff(dval, dref), 1e-12 * maxAbs(dref)) << "diagonal, blocks of " << bp << ", variant " << variant;
    }
  }
}

TEST(FactoredGradients, KernelsAgree) {
  const Case k(5);
  hotm::FactoredGradients f;
  f.blockPoints = 7;  // many blocks
  ASSERT_TRUE(k.assign(f));
  EXPECT_GT(f.numBlocks(), 10u);
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  const bool avx512 = __builtin_cpu_supports("avx512f");
#else
  const bool avx512 = false;
#endif
  std::cout << "[ info     ] kernels compared: portable, " << hotm::conductionKernelName() << " and, for the corrected "
            << "product, " << (avx512 ? "AVX-512" : "no AVX-512 (not on this CPU)") << "\n";
  for (int variant = 0; variant < 4; ++variant) {
    const hotm::JacobianExtras ex = k.extras(variant & 1, variant & 2);
    std::vector<double> best(k.nn, 0.0), avx2(k.nn, 0.0), portable(k.nn, 0.0);
    f.applyGeneral(k.w.data(), ex, k.x.data(), best.data());
    hotm::FactoredGradients::allowAvx512 = false;
    f.applyGeneral(k.w.data(), ex, k.x.data(), avx2.data());
    hotm::FactoredGradients::allowAvx512 = true;
    hotm::conductionKernelForcePortable(true);
    f.applyGeneral(k.w.data(), ex, k.x.data(), portable.data());
    hotm::conductionKernelForcePortable(false);
    const double scale = maxAbs(portable);
    EXPECT_LT(maxDiff(best, portable), 1e-13 * scale) << "variant " << variant;
    EXPECT_LT(maxDiff(avx2, portable), 1e-13 * scale) << "variant " << variant;
  }
}

TEST(FactoredGradients, RefusesGradientsOfAnotherForm) {
  const Case k(4);
  std::vector<double> G = k.c.gradient();
  std::int64_t big = 0;  // point 0's largest gradient entry, moved off its point's affine form by 0.1%
  for (std::int64_t e = 0; e < k.c.offsets()[1]; ++e)
    if (std::abs(G[3 * e]) > std::abs(G[3 * big])) big = e;
  G[3 * big] *= 1.001;
  hotm::FactoredGradients f;
  EXPECT_FALSE(f.assign(k.c.offsets().data(), k.np, G.data(), k.c.shape().data(), k.c.nodes().data(),
                        k.c.nodePositions().data()));
  EXPECT_TRUE(f.empty());
  EXPECT_GT(f.fitError(), 1e-6);
  // The same copy object takes the true gradients afterwards.
  EXPECT_TRUE(k.assign(f));
  EXPECT_FALSE(f.empty());
}

}  // namespace
