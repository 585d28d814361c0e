// The matrix-free conduction kernels (thermal/Hotm_ConductionKernels, thermal/Hotm_CompressedGradients): on
// synthetic supports (points in a grid of nodes, ~90 support nodes each, random gradients that sum to zero per
// point like the LME ones), the compressed (32-bit fixed point) operator agrees with the double one to 1e-8 of its
// scale, maps a constant field to zero, is symmetric, has the diagonal of the double one, does not depend on the
// blocking, and its AVX2 and portable kernels agree (a visible skip on a CPU without AVX2 and FMA). Serial: every
// rank runs it alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "thermal/Hotm_CompressedGradients.hpp"
#include "thermal/Hotm_ConductionKernels.hpp"

namespace {

struct Supports {
  int numNodes = 0;
  std::vector<std::int64_t> off{0};
  std::vector<int> nodes;
  std::vector<double> G, w;
};

// n^3 nodes at the integer points, 3 points per cell, support radius 2.8, gradients of size ~1e3 (1/m at h ~ 1 mm).
Supports makeSupports(int n) {
  Supports s;
  s.numNodes = n * n * n;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  const double rc = 2.8;
  for (int c = 0; c < (n - 1) * (n - 1) * (n - 1); ++c)
    for (int k = 0; k < 3; ++k) {
      const double x[3] = {c / ((n - 1) * (n - 1)) + U(rng), (c / (n - 1)) % (n - 1) + U(rng), c % (n - 1) + U(rng)};
      const std::size_t first = s.nodes.size();
      double sum[3] = {0, 0, 0};
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          for (int l = 0; l < n; ++l) {
            const double d2 = (i - x[0]) * (i - x[0]) + (j - x[1]) * (j - x[1]) + (l - x[2]) * (l - x[2]);
            if (d2 >= rc * rc) continue;
            s.nodes.push_back((i * n + j) * n + l);
            for (int q = 0; q < 3; ++q) {
              // LME-like magnitudes: large near the point, tiny in the tail.
              const double g = 1e3 * (U(rng) - 0.5) * std::exp(-1.8 * d2);
              s.G.push_back(g);
              sum[q] += g;
            }
          }
      const std::size_t m = s.nodes.size() - first;
      for (std::size_t e = first; e < s.nodes.size(); ++e)
        for (int q = 0; q < 3; ++q) s.G[3 * e + q] -= sum[q] / static_cast<double>(m);
      s.off.push_back(static_cast<std::int64_t>(s.nodes.size()));
      s.w.push_back(1e-9 * (1 + U(rng)));
    }
  return s;
}

std::vector<double> apply(const Supports& s, const hotm::CompressedGradients* c, const std::vector<double>& x) {
  std::vector<double> y(s.numNodes, 0.0);
  const std::size_t np = s.off.size() - 1;
  if (c)
    c->apply(s.w.data(), x.data(), y.data());
  else
    hotm::conductionApply(s.off.data(), np, s.nodes.data(), s.G.data(), s.w.data(), x.data(), y.data());
  return y;
}

double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double a : v) m = std::max(m, std::abs(a));
  return m;
}

TEST(ConductionKernels, CompressedMatchesDouble) {
  const Supports s = makeSupports(9);
  EXPECT_GT(s.nodes.size(), 60 * (s.off.size() - 1));  // supports of realistic size
  hotm::CompressedGradients c;
  c.assign(s.off.data(), s.off.size() - 1, s.G.data(), s.nodes.data());
  EXPECT_GT(c.numBlocks(), 1u);
  // Each point's mantissas sum to zero exactly, and they are the gradients to 2^-31 of the point's largest.
  for (std::size_t p = 0; p + 1 < s.off.size(); ++p)
    for (int k = 0; k < 3; ++k) {
      std::int64_t sum = 0;
      double mx = 0;
      for (std::int64_t e = s.off[p]; e < s.off[p + 1]; ++e) mx = std::max(mx, std::abs(s.G[3 * e + k]));
      for (std::int64_t e = s.off[p]; e < s.off[p + 1]; ++e) {
        const std::int32_t q = c.mantissa(p, static_cast<std::size_t>(e - s.off[p]), k);
        sum += q;
        ASSERT_LE(std::abs(q * c.scale(p, k) - s.G[3 * e + k]), 1.01 * std::ldexp(mx, -31) * (s.off[p + 1] - s.off[p]))
            << "point " << p << " component " << k;
      }
      ASSERT_EQ(sum, 0) << "point " << p << " component " << k;
    }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(300, 1300);
  std::vector<double> x(s.numNodes), u(s.numNodes), ones(s.numNodes, 1000.0);
  for (auto& v : x) v = U(rng);
  for (auto& v : u) v = U(rng) - 800;
  const auto yd = apply(s, nullptr, x), yc = apply(s, &c, x);
  const double scale = maxAbs(yd);
  double diff = 0;
  for (int a = 0; a < s.numNodes; ++a) diff = std::max(diff, std::abs(yc[a] - yd[a]));
  EXPECT_LT(diff, 1e-8 * scale);
  EXPECT_GT(diff, 0.0);  // it is a different operator
  // A constant field has no gradient: zero to the round-off of the double sums.
  EXPECT_LT(maxAbs(apply(s, &c, ones)), 1e-13 * scale * 1000.0 / maxAbs(x));
  // Symmetric: u . K x = x . K u.
  const auto yu = apply(s, &c, u);
  double a = 0, b = 0, m = 0;
  for (int i = 0; i < s.numNodes; ++i) {
    a += u[i] * yc[i];
    b += x[i] * yu[i];
    m += std::abs(u[i] * yc[i]);
  }
  EXPECT_LT(std::abs(a - b), 1e-13 * m);
  // The diagonals.
  std::vector<double> dd(s.numNodes, 0.0), dc(s.numNodes, 0.0);
  hotm::conductionDiagonal(s.off.data(), s.off.size() - 1, s.nodes.data(), s.G.data(), s.w.data(), dd.data());
  c.diagonal(s.w.data(), dc.data());
  for (int i = 0; i < s.numNodes; ++i) EXPECT_NEAR(dc[i], dd[i], 1e-8 * dd[i]);
}

// Blocks of 1 point, of 7 and one block for all: the same operator to round-off (only the order in which the
// contributions reach y changes).
TEST(ConductionKernels, BlockingDoesNotChangeTheOperator) {
  const Supports s = makeSupports(8);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> x(s.numNodes);
  for (auto& v : x) v = U(rng);
  std::vector<std::vector<double>> ys;
  for (std::size_t bp : {1u, 7u, 100000u}) {
    hotm::CompressedGradients c;
    c.blockPoints = bp;
    c.assign(s.off.data(), s.off.size() - 1, s.G.data(), s.nodes.data());
    EXPECT_EQ(c.numBlocks(), bp == 1 ? s.off.size() - 1 : bp == 7 ? (s.off.size() + 5) / 7 : 1u);
    ys.push_back(apply(s, &c, x));
  }
  const double scale = maxAbs(ys[0]);
  for (int a = 0; a < s.numNodes; ++a) {
    EXPECT_NEAR(ys[1][a], ys[0][a], 1e-13 * scale);
    EXPECT_NEAR(ys[2][a], ys[0][a], 1e-13 * scale);
  }
}

// True if a vector kernel is there to compare with; otherwise the test skips visibly (the portable kernel
// compared with itself would pass and prove nothing).
bool vectorKernelPresent() { return std::string(hotm::conductionKernelName()) != "portable"; }

const char* const kNoVectorKernel = "no vector (AVX2 + FMA) conduction kernel on this CPU: nothing to compare the "
                                    "portable kernel with";

TEST(ConductionKernels, PortableAndVectorKernelsAgree) {
  if (!vectorKernelPresent()) GTEST_SKIP() << kNoVectorKernel;
  const Supports s = makeSupports(8);
  hotm::CompressedGradients c;
  c.blockPoints = 50;
  c.assign(s.off.data(), s.off.size() - 1, s.G.data(), s.nodes.data());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> x(s.numNodes);
  for (auto& v : x) v = U(rng);
  const auto y1 = apply(s, &c, x);
  hotm::conductionKernelForcePortable(true);
  EXPECT_STREQ(hotm::conductionKernelName(), "portable");
  const auto y2 = apply(s, &c, x);
  hotm::conductionKernelForcePortable(false);
  const double scale = maxAbs(y1);
  // The same sums in the same order; only the rounding of fused multiply-adds differs.
  for (int a = 0; a < s.numNodes; ++a) EXPECT_NEAR(y1[a], y2[a], 1e-12 * scale);
}

// The non-symmetric Jacobian (integration correction and k'(T) term): the compressed kernel agrees with the
// double one, both kernels of the compressed one agree, a constant field still maps to zero (without the k'(T)
// term), and the columns sum to zero (conservation: sum_a grad~N_a = 0 for any xi), on both versions.
// Inputs of the non-symmetric kernels on the supports s: positive shape functions summing to one per point, a
// random xi per node and its point averages, sigma, and a temperature field x.
struct GeneralInputs {
  std::vector<double> N, xi, xibar, sigma, x;
};

GeneralInputs makeGeneralInputs(const Supports& s) {
  const std::size_t np = s.off.size() - 1;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  GeneralInputs g;
  g.N.resize(s.nodes.size());
  g.xi.resize(3 * static_cast<std::size_t>(s.numNodes));
  g.xibar.assign(3 * np, 0.0);
  g.sigma.resize(3 * np);
  for (std::size_t p = 0; p < np; ++p) {
    double sum = 0;
    for (std::int64_t e = s.off[p]; e < s.off[p + 1]; ++e) sum += (g.N[e] = 0.05 + U(rng));
    for (std::int64_t e = s.off[p]; e < s.off[p + 1]; ++e) g.N[e] /= sum;
  }
  for (auto& v : g.xi) v = 1e3 * (U(rng) - 0.5);
  for (std::size_t p = 0; p < np; ++p)
    for (std::int64_t e = s.off[p]; e < s.off[p + 1]; ++e)
      for (int k = 0; k < 3; ++k) g.xibar[3 * p + k] += g.N[e] * g.xi[3 * static_cast<std::size_t>(s.nodes[e]) + k];
  for (std::size_t p = 0; p < np; ++p)
    for (int k = 0; k < 3; ++k) g.sigma[3 * p + k] = 1e-9 * (U(rng) - 0.5) * 1e3;
  g.x.resize(s.numNodes);
  for (auto& v : g.x) v = 300 + 1000 * U(rng);
  return g;
}

void assignCorrected(const Supports& s, const GeneralInputs& g, hotm::CompressedGradients& c) {
  hotm::CompressedGradients::Correction corr;
  corr.N = g.N.data();
  corr.xi = g.xi.data();
  corr.xibar = g.xibar.data();
  c.blockPoints = 200;
  c.assign(s.off.data(), s.off.size() - 1, s.G.data(), s.nodes.data(), &corr, g.N.data());
}

hotm::JacobianExtras extras(const GeneralInputs& g, bool withSigma) {
  hotm::JacobianExtras ex;
  ex.N = g.N.data();
  ex.xi = g.xi.data();
  ex.xibar = g.xibar.data();
  ex.sigma = withSigma ? g.sigma.data() : nullptr;
  return ex;
}

TEST(ConductionKernels, GeneralKernelsAgreeAndConserve) {
  const Supports s = makeSupports(8);
  const std::size_t np = s.off.size() - 1;
  const GeneralInputs g = makeGeneralInputs(s);
  const std::vector<double>& x = g.x;
  const std::vector<double> ones(s.numNodes, 1000.0);
  hotm::CompressedGradients c;
  assignCorrected(s, g, c);
  ASSERT_TRUE(c.hasCorrected());
  ASSERT_TRUE(c.hasShape());
  for (int withSigma = 0; withSigma < 2; ++withSigma) {
    const hotm::JacobianExtras ex = extras(g, withSigma != 0);
    const auto run = [&](bool compressed, const std::vector<double>& in) {
      std::vector<double> y(s.numNodes, 0.0);
      if (compressed)
        c.applyGeneral(s.w.data(), ex, in.data(), y.data());
      else
        hotm::conductionApplyGeneral(s.off.data(), np, s.nodes.data(), s.G.data(), s.w.data(), ex, in.data(), y.data());
      return y;
    };
    const auto yd = run(false, x), yc = run(true, x);
    const double scale = maxAbs(yd);
    ASSERT_GT(scale, 0.0);
    double diff = 0, sd = 0, sc = 0, ad = 0;
    for (int a = 0; a < s.numNodes; ++a) {
      diff = std::max(diff, std::abs(yc[a] - yd[a]));
      sd += yd[a];
      sc += yc[a];
      ad += std::abs(yd[a]);
    }
    // Fixed point to 2^-31 of the largest entry; the k'(T) term's single-precision N: ~1e-7 relative.
    EXPECT_LT(diff, (withSigma ? 1e-6 : 1e-8) * scale) << "sigma " << withSigma;
    EXPECT_GT(diff, 0.0);
    // The columns sum to zero, on both versions (the corrected mantissas sum to zero per point).
    EXPECT_LT(std::abs(sd), 1e-12 * ad) << "sigma " << withSigma;
    EXPECT_LT(std::abs(sc), 1e-12 * ad) << "sigma " << withSigma;
    // Without the k'(T) term a constant field has no flux.
    if (!withSigma) {
      EXPECT_LT(maxAbs(run(false, ones)), 1e-12 * scale * 1000.0 / maxAbs(x));
    }
    // The correction changes the operator: compare with the plain one.
    std::vector<double> yp(s.numNodes, 0.0);
    hotm::conductionApply(s.off.data(), np, s.nodes.data(), s.G.data(), s.w.data(), x.data(), yp.data());
    double dp = 0;
    for (int a = 0; a < s.numNodes; ++a) dp = std::max(dp, std::abs(yp[a] - yd[a]));
    EXPECT_GT(dp, 1e-3 * scale);
    // The double diagonal is the operator's: e_a . J e_a for a few nodes.
    std::vector<double> dg(s.numNodes, 0.0);
    hotm::conductionDiagonalGeneral(s.off.data(), np, s.nodes.data(), s.G.data(), s.w.data(), ex, dg.data());
    std::vector<double> dgc(s.numNodes, 0.0);
    c.diagonalGeneral(s.w.data(), ex, dgc.data());
    for (int a : {0, s.numNodes / 3, s.numNodes / 2}) {
      std::vector<double> ea(s.numNodes, 0.0);
      ea[a] = 1.0;
      const auto ya = run(false, ea), yca = run(true, ea);
      EXPECT_NEAR(dg[a], ya[a], 1e-12 * std::abs(ya[a]) + 1e-300);
      EXPECT_NEAR(dgc[a], yca[a], 1e-12 * std::abs(yca[a]) + 1e-300);  // the compressed one is its operator's
    }
    // Without the corrected gradients in the copy, the corrected product is refused.
    hotm::CompressedGradients plain;
    plain.assign(s.off.data(), np, s.G.data(), s.nodes.data());
    std::vector<double> yr(s.numNodes, 0.0);
    EXPECT_THROW(plain.applyGeneral(s.w.data(), ex, x.data(), yr.data()), std::invalid_argument);
  }
}

// The portable and vector kernels of the compressed non-symmetric product agree (with and without the k'(T) term).
TEST(ConductionKernels, GeneralPortableAndVectorKernelsAgree) {
  if (!vectorKernelPresent()) GTEST_SKIP() << kNoVectorKernel;
  const Supports s = makeSupports(8);
  const GeneralInputs g = makeGeneralInputs(s);
  hotm::CompressedGradients c;
  assignCorrected(s, g, c);
  for (int withSigma = 0; withSigma < 2; ++withSigma) {
    const hotm::JacobianExtras ex = extras(g, withSigma != 0);
    std::vector<double> yv(s.numNodes, 0.0), yp(s.numNodes, 0.0);
    c.applyGeneral(s.w.data(), ex, g.x.data(), yv.data());
    hotm::conductionKernelForcePortable(true);
    EXPECT_STREQ(hotm::conductionKernelName(), "portable");
    c.applyGeneral(s.w.data(), ex, g.x.data(), yp.data());
    hotm::conductionKernelForcePortable(false);
    const double scale = maxAbs(yv);
    ASSERT_GT(scale, 0.0);
    for (int a = 0; a < s.numNodes; ++a) EXPECT_NEAR(yp[a], yv[a], 1e-12 * scale) << "sigma " << withSigma;
  }
}

}  // namespace
