// Local max-ent shape functions: consistency, accuracy, limits and diagnostics (serial; every MPI rank runs the
// same tests on its own data).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "discretization/Hotm_LmeKernel.hpp"
#include "discretization/Hotm_LmeShapeFunctions.hpp"
#include "discretization/Hotm_NeighborSearch.hpp"

namespace {

using hotm::LmeParameters;
using hotm::LmeResult;
using hotm::LmeStatus;

// m^3 lattice nodes with spacing 1, shifted by offset, each coordinate perturbed by U(-p, p).
std::vector<double> perturbedLattice(int m, double p, unsigned seed, std::array<double, 3> offset = {0, 0, 0}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-p, p);
  std::vector<double> x;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        x.push_back(offset[0] + i + u(rng));
        x.push_back(offset[1] + j + u(rng));
        x.push_back(offset[2] + k + u(rng));
      }
  return x;
}

struct Evaluation {
  LmeResult result;
  std::vector<double> shape, gradient;
  std::array<double, 3> lambda{0, 0, 0};
};

Evaluation evaluate(const std::array<double, 3>& x, double h, const std::vector<double>& nodes,
                    const LmeParameters& params, std::array<double, 3> lambda = {0, 0, 0}) {
  Evaluation e;
  const int n = static_cast<int>(nodes.size() / 3);
  e.shape.assign(n, -1.0);
  e.gradient.assign(3 * n, -1.0);
  e.lambda = lambda;
  e.result = hotm::evaluateLme(x.data(), h, nodes.data(), n, params, e.lambda.data(), e.shape.data(),
                               e.gradient.data());
  return e;
}

bool allFinite(const Evaluation& e) {
  for (double v : e.shape)
    if (!std::isfinite(v)) return false;
  for (double v : e.gradient)
    if (!std::isfinite(v)) return false;
  return std::isfinite(e.lambda[0]) && std::isfinite(e.lambda[1]) && std::isfinite(e.lambda[2]);
}

// Checks partition of unity, sum of gradients, linear reproduction and p >= 0 at one point.
void expectConsistent(const Evaluation& e, const std::array<double, 3>& x, const std::vector<double>& nodes) {
  ASSERT_EQ(e.result.status, LmeStatus::Converged);
  double sum = 0.0, reproduced[3] = {0, 0, 0}, gsum[3] = {0, 0, 0}, identity[3][3] = {};
  const std::size_t n = e.shape.size();
  for (std::size_t a = 0; a < n; ++a) {
    EXPECT_GE(e.shape[a], 0.0);
    sum += e.shape[a];
    for (int i = 0; i < 3; ++i) {
      reproduced[i] += e.shape[a] * nodes[3 * a + i];
      gsum[i] += e.gradient[3 * a + i];
      for (int j = 0; j < 3; ++j) identity[i][j] += nodes[3 * a + i] * e.gradient[3 * a + j];
    }
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(gsum[i], 0.0, 1e-12);
    EXPECT_NEAR(reproduced[i], x[i], 1e-10);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(identity[i][j], i == j ? 1.0 : 0.0, 1e-10) << i << j;
  }
}

}  // namespace

TEST(LmeShapeFunctions, CutoffRadiusMatchesReferenceTable) {
  // verification_formulas.md sec. 1.1: r_c / h = sqrt(-ln Tol0 / gamma).
  const double tol0[4] = {1e-4, 1e-6, 1e-8, 1e-12};
  const double gamma[4] = {0.8, 1.5, 1.8, 4.0};
  const double table[4][4] = {{3.393, 2.478, 2.262, 1.517},
                              {4.156, 3.035, 2.770, 1.858},
                              {4.799, 3.504, 3.199, 2.146},
                              {5.877, 4.292, 3.918, 2.628}};
  for (int t = 0; t < 4; ++t)
    for (int g = 0; g < 4; ++g) {
      LmeParameters p;
      p.supportTolerance = tol0[t];
      p.gamma = gamma[g];
      EXPECT_NEAR(hotm::cutoffRadius(1.0, p), table[t][g], 6e-4) << "Tol0 " << tol0[t] << " gamma " << gamma[g];
      // Dimensional check (catches r_c^2 = -ln(Tol0 / beta)): exp(-beta r_c^2) = Tol0 for any h.
      for (double h : {0.37, 1.0, 25.0}) {
        const double rc = hotm::cutoffRadius(h, p);
        EXPECT_NEAR(rc / h, table[t][g], 6e-4);
        EXPECT_NEAR(std::exp(-hotm::lmeBeta(h, p) * rc * rc) / tol0[t], 1.0, 1e-12);
      }
    }
  LmeParameters keepAll;
  keepAll.supportTolerance = 0.0;
  EXPECT_TRUE(std::isinf(hotm::cutoffRadius(1.0, keepAll)));
}

TEST(LmeShapeFunctions, ConsistencyOnPerturbedLattice) {
  // Offset coordinates: the identities must not degrade away from the origin.
  const std::array<double, 3> offset = {100.0, -50.0, 20.0};
  const std::vector<double> nodes = perturbedLattice(9, 0.15, 7, offset);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(2.5, 5.5);
  for (double gamma : {0.8, 1.8, 4.0}) {
    LmeParameters p;
    p.gamma = gamma;
    for (int k = 0; k < 20; ++k) {
      const std::array<double, 3> x = {offset[0] + u(rng), offset[1] + u(rng), offset[2] + u(rng)};
      const Evaluation e = evaluate(x, 1.0, nodes, p);
      SCOPED_TRACE("gamma " + std::to_string(gamma) + " point " + std::to_string(k));
      expectConsistent(e, x, nodes);
    }
  }
}

TEST(LmeShapeFunctions, NodesBeyondCutoffAreDropped) {
  const std::vector<double> nodes = perturbedLattice(8, 0.1, 3);
  LmeParameters p;
  const std::array<double, 3> x = {3.4, 3.6, 3.5};
  const double h = 1.0, rc = hotm::cutoffRadius(h, p);
  const Evaluation e = evaluate(x, h, nodes, p);
  ASSERT_EQ(e.result.status, LmeStatus::Converged);
  int active = 0;
  for (std::size_t a = 0; a < e.shape.size(); ++a) {
    const double dx = x[0] - nodes[3 * a], dy = x[1] - nodes[3 * a + 1], dz = x[2] - nodes[3 * a + 2];
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (r > rc * (1 + 1e-12)) {
      EXPECT_EQ(e.shape[a], 0.0);
      EXPECT_EQ(e.gradient[3 * a], 0.0);
    } else {
      EXPECT_GT(e.shape[a], 0.0);
      ++active;
    }
  }
  EXPECT_GT(active, 60);
  EXPECT_LT(active, 110);
}

TEST(LmeShapeFunctions, GradientMatchesCentralDifferences) {
  const std::vector<double> nodes = perturbedLattice(8, 0.15, 5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(2.5, 4.5);
  for (double gamma : {0.8, 1.8, 4.0}) {
    LmeParameters p;
    p.gamma = gamma;
    const double h = 1.0, eps = 1e-5 * h;   // beta = gamma/h^2 held fixed: the same h at x +- eps
    for (int k = 0; k < 5; ++k) {
      const std::array<double, 3> x = {u(rng), u(rng), u(rng)};
      const Evaluation e = evaluate(x, h, nodes, p);
      ASSERT_EQ(e.result.status, LmeStatus::Converged);
      double gmax = 0.0;
      for (double g : e.gradient) gmax = std::max(gmax, std::abs(g));
      double worst = 0.0;
      for (int i = 0; i < 3; ++i) {
        std::array<double, 3> xp = x, xm = x;
        xp[i] += eps;
        xm[i] -= eps;
        const Evaluation ep = evaluate(xp, h, nodes, p, e.lambda), em = evaluate(xm, h, nodes, p, e.lambda);
        ASSERT_EQ(ep.result.status, LmeStatus::Converged);
        ASSERT_EQ(em.result.status, LmeStatus::Converged);
        for (std::size_t a = 0; a < e.shape.size(); ++a) {
          const double fd = (ep.shape[a] - em.shape[a]) / (2 * eps);
          worst = std::max(worst, std::abs(fd - e.gradient[3 * a + i]) / gmax);
        }
      }
      EXPECT_LT(worst, 1e-6) << "gamma " << gamma << " point " << k;
    }
  }
}

TEST(LmeShapeFunctions, FourVerticesGiveBarycentricCoordinates) {
  // With exactly 4 affinely independent nodes the constraints fix p = barycentric coordinates for any gamma.
  const std::vector<double> tet = {0.1, 0.0, 0.0, 1.2, 0.1, 0.0, 0.3, 1.1, 0.2, 0.4, 0.3, 0.9};
  const double bary[4] = {0.1, 0.2, 0.3, 0.4};
  std::array<double, 3> x{0, 0, 0};
  for (int a = 0; a < 4; ++a)
    for (int i = 0; i < 3; ++i) x[i] += bary[a] * tet[3 * a + i];
  for (double gamma : {0.8, 4.0, 30.0}) {
    LmeParameters p;
    p.gamma = gamma;
    p.supportTolerance = 0.0;
    const Evaluation e = evaluate(x, 1.0, tet, p);
    ASSERT_EQ(e.result.status, LmeStatus::Converged);
    for (int a = 0; a < 4; ++a) EXPECT_NEAR(e.shape[a], bary[a], 1e-11);
  }
}

TEST(LmeShapeFunctions, LargeGammaApproachesDelaunayInterpolant) {
  // Regular tetrahedron plus the mirror image of each vertex in its opposite face: the central tetrahedron is a
  // Delaunay simplex (the mirrors lie outside its circumsphere), so as gamma grows the LME shape functions inside
  // it tend to its barycentric coordinates and the mirror nodes' weights to zero.
  const double s = 1.0;
  const double v[4][3] = {{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}};   // edge 2 sqrt(2)
  std::vector<double> nodes;
  for (const auto& a : v) nodes.insert(nodes.end(), a, a + 3);
  for (int a = 0; a < 4; ++a) {
    // Opposite face centroid c = -v_a / 3; mirror = v_a + 2 (c - v_a) (the face normal is along v_a).
    for (int i = 0; i < 3; ++i) nodes.push_back(v[a][i] + 2.0 * (-v[a][i] / 3.0 - v[a][i]));
  }
  LmeParameters p;
  p.gamma = 30.0;
  p.supportTolerance = 0.0;   // keep all 8 nodes: the cut-off at gamma = 30 is only 0.68 h
  const double h = 2.0 * std::sqrt(2.0);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 50; ++k) {
    double b[4], sum = 0.0;
    for (double& bi : b) sum += (bi = 0.1 + u(rng));
    std::array<double, 3> x{0, 0, 0};
    for (int a = 0; a < 4; ++a) {
      b[a] /= sum;
      for (int i = 0; i < 3; ++i) x[i] += b[a] * v[a][i];
    }
    const Evaluation e = evaluate(x, h, nodes, p);
    ASSERT_EQ(e.result.status, LmeStatus::Converged);
    for (int a = 0; a < 4; ++a) worst = std::max(worst, std::abs(e.shape[a] - b[a]));
    for (int a = 4; a < 8; ++a) worst = std::max(worst, e.shape[a]);
  }
  EXPECT_LT(worst, 1e-3);
  ::testing::Test::RecordProperty("maxDeviationFromBarycentric", std::to_string(worst));
}

TEST(LmeShapeFunctions, WeakKroneckerDeltaOnBoundaryFace) {
  // Lattice whose bottom layer lies exactly in z = 0 (a face of the convex hull); interior layers perturbed.
  std::vector<double> nodes = perturbedLattice(6, 0.12, 9);
  for (std::size_t a = 0; a < nodes.size() / 3; ++a)
    if (a < 36) nodes[3 * a + 2] = 0.0;
  LmeParameters p;
  for (const std::array<double, 3>& x : {std::array<double, 3>{2.3, 1.8, 0.0}, std::array<double, 3>{3.1, 2.7, 0.0}}) {
    const Evaluation e = evaluate(x, 1.0, nodes, p);
    EXPECT_EQ(e.result.status, LmeStatus::Converged);
    EXPECT_TRUE(allFinite(e));
    double faceSum = 0.0;
    for (std::size_t a = 0; a < e.shape.size(); ++a) {
      if (a < 36) faceSum += e.shape[a];
      else EXPECT_LT(e.shape[a], 1e-8) << "interior node " << a;
    }
    EXPECT_NEAR(faceSum, 1.0, 1e-8);
  }
}

TEST(LmeShapeFunctions, NewtonConvergesQuicklyForInteriorPoints) {
  std::printf("[ LME      ] Newton iterations from lambda = 0, perturbed lattice (0.15 h), interior points:\n");
  for (double gamma : {0.8, 1.5, 1.8, 4.0}) {
    LmeParameters p;
    p.gamma = gamma;
    const double rc = hotm::cutoffRadius(1.0, p);
    const int m = 2 * static_cast<int>(std::ceil(rc)) + 4;
    const std::vector<double> nodes = perturbedLattice(m, 0.15, 21);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(rc + 0.5, m - 1.5 - rc);
    int maxIt = 0, total = 0;
    const int count = 100;
    for (int k = 0; k < count; ++k) {
      const std::array<double, 3> x = {u(rng), u(rng), u(rng)};
      const Evaluation e = evaluate(x, 1.0, nodes, p);
      ASSERT_EQ(e.result.status, LmeStatus::Converged);
      maxIt = std::max(maxIt, e.result.iterations);
      total += e.result.iterations;
    }
    std::printf("[ LME      ]   gamma %.1f: mean %.2f, max %d\n", gamma, double(total) / count, maxIt);
    EXPECT_LE(maxIt, 10) << "gamma " << gamma;
  }
}

TEST(LmeShapeFunctions, WarmStartAfterSmallMotionNeedsFewIterations) {
  const std::vector<double> nodes = perturbedLattice(8, 0.15, 4);
  LmeParameters p;
  const std::array<double, 3> x = {3.3, 3.7, 3.4};
  const Evaluation cold = evaluate(x, 1.0, nodes, p);
  ASSERT_EQ(cold.result.status, LmeStatus::Converged);
  const Evaluation same = evaluate(x, 1.0, nodes, p, cold.lambda);
  EXPECT_EQ(same.result.status, LmeStatus::Converged);
  EXPECT_EQ(same.result.iterations, 0);
  const std::array<double, 3> moved = {x[0] + 1e-3, x[1] - 2e-3, x[2] + 1e-3};
  const Evaluation warm = evaluate(moved, 1.0, nodes, p, cold.lambda);
  EXPECT_EQ(warm.result.status, LmeStatus::Converged);
  EXPECT_LE(warm.result.iterations, 3);
  expectConsistent(warm, moved, nodes);
}

TEST(LmeShapeFunctions, OutsideConvexHullIsDiagnosed) {
  const std::vector<double> nodes = perturbedLattice(4, 0.0, 1);   // hull [0,3]^3
  LmeParameters p;
  for (const std::array<double, 3>& x : {std::array<double, 3>{-0.5, 1.5, 1.5}, std::array<double, 3>{1.5, 3.05, 1.2},
                                         std::array<double, 3>{-0.3, -0.3, -0.3}}) {
    const Evaluation e = evaluate(x, 1.0, nodes, p, {0.3, 0.1, -0.2});
    EXPECT_EQ(e.result.status, LmeStatus::OutsideConvexHull) << hotm::toString(e.result.status);
    EXPECT_TRUE(allFinite(e));
    double sum = 0.0;
    for (double v : e.shape) {
      EXPECT_GE(v, 0.0);
      sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    for (double g : e.gradient) EXPECT_EQ(g, 0.0);
    EXPECT_EQ(e.lambda[0], 0.0);
  }
}

TEST(LmeShapeFunctions, DegenerateNodeSetsAreDiagnosed) {
  // Coplanar nodes: a point off the plane is outside their (flat) hull; a point in it has a singular J.
  std::vector<double> plane;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) plane.insert(plane.end(), {double(i), double(j), 0.0});
  LmeParameters p;
  const Evaluation off = evaluate({1.4, 1.6, 0.2}, 1.0, plane, p);
  EXPECT_EQ(off.result.status, LmeStatus::OutsideConvexHull) << hotm::toString(off.result.status);
  EXPECT_TRUE(allFinite(off));
  const Evaluation in = evaluate({1.4, 1.6, 0.0}, 1.0, plane, p);
  EXPECT_EQ(in.result.status, LmeStatus::SingularHessian) << hotm::toString(in.result.status);
  EXPECT_TRUE(allFinite(in));
  double sum = 0.0;
  for (double v : in.shape) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-12);   // the in-plane shape functions are still valid 2D LME functions
}

TEST(LmeShapeFunctions, TooFewNeighborsIsDiagnosed) {
  LmeParameters p;
  const std::vector<double> three = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const Evaluation e = evaluate({0.2, 0.2, 0.0}, 1.0, three, p);
  EXPECT_EQ(e.result.status, LmeStatus::TooFewNeighbors);
  EXPECT_TRUE(allFinite(e));
  for (double v : e.shape) EXPECT_EQ(v, 0.0);
  // Enough nodes in the list, but only 3 within the cut-off radius.
  std::vector<double> far = three;
  for (int a = 0; a < 5; ++a) far.insert(far.end(), {10.0 + a, 10.0, 10.0});
  const Evaluation f = evaluate({0.2, 0.2, 0.0}, 1.0, far, p);
  EXPECT_EQ(f.result.status, LmeStatus::TooFewNeighbors);
  EXPECT_TRUE(allFinite(f));
  const Evaluation none = evaluate({0.2, 0.2, 0.0}, 1.0, {}, p);
  EXPECT_EQ(none.result.status, LmeStatus::TooFewNeighbors);
}

TEST(LmeShapeFunctions, InvalidInputIsDiagnosed) {
  const std::vector<double> nodes = perturbedLattice(4, 0.1, 2);
  LmeParameters p;
  EXPECT_EQ(evaluate({1.5, 1.5, 1.5}, 0.0, nodes, p).result.status, LmeStatus::InvalidInput);
  EXPECT_EQ(evaluate({1.5, NAN, 1.5}, 1.0, nodes, p).result.status, LmeStatus::InvalidInput);
  std::vector<double> bad = nodes;
  bad[7] = NAN;
  const Evaluation e = evaluate({1.5, 1.5, 1.5}, 1.0, bad, p);
  EXPECT_EQ(e.result.status, LmeStatus::InvalidInput);
  EXPECT_TRUE(allFinite(e));
  // A non-finite warm start is ignored, not propagated.
  const Evaluation w = evaluate({1.5, 1.5, 1.5}, 1.0, nodes, p, {NAN, 0.0, 0.0});
  EXPECT_EQ(w.result.status, LmeStatus::Converged);
  LmeParameters wrong;
  wrong.gamma = -1.0;
  EXPECT_THROW(hotm::validate(wrong), std::invalid_argument);
}

TEST(LmeShapeFunctions, BatchMatchesPointwiseEvaluation) {
  const std::vector<double> nodes = perturbedLattice(7, 0.12, 8);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.3, 5.7);
  const std::size_t numPoints = 200;
  std::vector<double> points;
  for (std::size_t q = 0; q < 3 * numPoints; ++q) points.push_back(u(rng));
  std::vector<double> h(numPoints);
  hotm::computeLmeSpacing(points.data(), numPoints, nodes.data(), nodes.size() / 3, h.data());
  LmeParameters p;
  std::vector<double> radii(numPoints);
  for (std::size_t q = 0; q < numPoints; ++q) radii[q] = hotm::cutoffRadius(h[q], p);
  const hotm::NeighborLists lists = hotm::findNeighborsWithinRadius(
      hotm::NeighborSearchMethod::CellGrid, points.data(), numPoints, radii.data(), nodes.data(), nodes.size() / 3);
  const std::size_t entries = lists.indices.size();
  std::vector<double> lambda(3 * numPoints, 0.0), shape(entries), gradient(3 * entries);
  std::vector<int> iterations(numPoints);
  std::vector<LmeStatus> status(numPoints);
  const hotm::LmeBatchStatistics stats =
      hotm::evaluateLmeBatch(p, numPoints, points.data(), h.data(), nodes.data(), lists.offsets.data(),
                             lists.indices.data(), lambda.data(), shape.data(), gradient.data(), iterations.data(),
                             status.data());
  EXPECT_EQ(stats.numPoints, static_cast<std::int64_t>(numPoints));
  EXPECT_EQ(stats.converged + stats.notConverged + stats.outsideConvexHull + stats.tooFewNeighbors +
                stats.singularHessian + stats.invalidInput,
            stats.numPoints);
  EXPECT_GT(stats.converged, static_cast<std::int64_t>(numPoints * 9 / 10));   // a few may be outside the hull

  hotm::LmeWorkspace ws;
  for (std::size_t q = 0; q < numPoints; ++q) {
    const std::int64_t b = lists.offsets[q];
    const int n = static_cast<int>(lists.count(q));
    std::vector<double> local;
    for (int a = 0; a < n; ++a)
      for (int i = 0; i < 3; ++i) local.push_back(nodes[3 * static_cast<std::size_t>(lists.indices[b + a]) + i]);
    double lam[3] = {0, 0, 0};
    std::vector<double> s(n), g(3 * n);
    const LmeResult r = hotm::evaluateLme(&points[3 * q], h[q], local.data(), n, p, lam, s.data(), g.data(), ws);
    EXPECT_EQ(r.status, status[q]);
    EXPECT_EQ(r.iterations, iterations[q]);
    for (int a = 0; a < n; ++a) {
      EXPECT_EQ(s[a], shape[b + a]);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(g[3 * a + i], gradient[3 * (b + a) + i]);
    }
  }
  // Warm start from the batch's own lambda: converged points need no Newton step.
  const hotm::LmeBatchStatistics warm =
      hotm::evaluateLmeBatch(p, numPoints, points.data(), h.data(), nodes.data(), lists.offsets.data(),
                             lists.indices.data(), lambda.data(), shape.data(), nullptr);
  EXPECT_EQ(warm.converged, stats.converged);
  EXPECT_LE(warm.maxIterations, 1);
}

TEST(LmeShapeFunctions, SpacingIsTheLatticeSpacing) {
  std::vector<double> nodes = perturbedLattice(6, 0.0, 1);
  for (double& c : nodes) c *= 0.25;   // spacing 0.25, box [0, 1.25]^3
  const std::vector<double> points = {0.6, 0.65, 0.55, 0.02, 0.03, 0.01};
  double h[2];
  hotm::computeLmeSpacing(points.data(), 2, nodes.data(), nodes.size() / 3, h);
  EXPECT_NEAR(h[0], 0.25, 1e-12);   // interior: the 6 nearest nodes of each node are at one spacing
  EXPECT_GT(h[1], 0.25 * 1.01);     // corner: nodes with fewer than 6 neighbours at one spacing
  EXPECT_LT(h[1], 0.25 * 1.3);
}

namespace {

// Selects a kernel variant for the scope of a test and restores the automatic choice afterwards.
class KernelScope {
 public:
  explicit KernelScope(hotm::LmeKernelVariant v) : ok_(hotm::selectLmeKernel(v)) {}
  ~KernelScope() { hotm::selectLmeKernel(hotm::LmeKernelVariant::Auto); }
  bool ok() const { return ok_; }

 private:
  bool ok_;
};

std::vector<hotm::LmeKernelVariant> availableKernels() {
  std::vector<hotm::LmeKernelVariant> v = {hotm::LmeKernelVariant::Baseline};
  if (hotm::lmeKernelAvailable(hotm::LmeKernelVariant::Avx2)) v.push_back(hotm::LmeKernelVariant::Avx2);
  return v;
}

// A batch over tet-like points of a perturbed lattice: support lists from the cell grid.
struct BatchCase {
  std::vector<double> nodes, points, h;
  hotm::NeighborLists lists;
};

BatchCase makeBatchCase(const LmeParameters& p, std::size_t numPoints, unsigned seed) {
  BatchCase c;
  c.nodes = perturbedLattice(9, 0.12, seed);
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<double> u(2.8, 5.2);   // interior: inside the hull of every support
  for (std::size_t q = 0; q < 3 * numPoints; ++q) c.points.push_back(u(rng));
  c.h.resize(numPoints);
  hotm::computeLmeSpacing(c.points.data(), numPoints, c.nodes.data(), c.nodes.size() / 3, c.h.data());
  std::vector<double> radii(numPoints);
  for (std::size_t q = 0; q < numPoints; ++q) radii[q] = hotm::cutoffRadius(c.h[q], p);
  c.lists = hotm::findNeighborsWithinRadius(hotm::NeighborSearchMethod::CellGrid, c.points.data(), numPoints,
                                            radii.data(), c.nodes.data(), c.nodes.size() / 3);
  return c;
}

}  // namespace

TEST(LmeShapeFunctions, KernelSelection) {
  EXPECT_TRUE(hotm::lmeKernelAvailable(hotm::LmeKernelVariant::Baseline));
  EXPECT_TRUE(hotm::lmeKernelAvailable(hotm::LmeKernelVariant::Auto));
  const hotm::LmeKernelVariant automatic = hotm::selectedLmeKernel();
  EXPECT_NE(automatic, hotm::LmeKernelVariant::Auto);
  std::printf("[ LME      ] kernel in use: %s (%d lanes); AVX2 kernel available: %s\n", hotm::toString(automatic),
              hotm::lmeVectorLanes(), hotm::lmeKernelAvailable(hotm::LmeKernelVariant::Avx2) ? "yes" : "no");
  {
    KernelScope scope(hotm::LmeKernelVariant::Baseline);
    ASSERT_TRUE(scope.ok());
    EXPECT_EQ(hotm::selectedLmeKernel(), hotm::LmeKernelVariant::Baseline);
  }
  if (hotm::lmeKernelAvailable(hotm::LmeKernelVariant::Avx2)) {
    KernelScope scope(hotm::LmeKernelVariant::Avx2);
    ASSERT_TRUE(scope.ok());
    EXPECT_EQ(hotm::selectedLmeKernel(), hotm::LmeKernelVariant::Avx2);
    EXPECT_EQ(hotm::lmeVectorLanes(), 4);
  } else {
    EXPECT_FALSE(hotm::selectLmeKernel(hotm::LmeKernelVariant::Avx2));
  }
  EXPECT_EQ(hotm::selectedLmeKernel(), automatic);   // the scope restored the automatic choice
}

// Every compiled kernel: consistency identities and central-difference gradients (the other tests run the
// automatically chosen one only).
TEST(LmeShapeFunctions, EveryKernelVariantIsConsistentAndAccurate) {
  const std::array<double, 3> offset = {100.0, -50.0, 20.0};
  const std::vector<double> nodes = perturbedLattice(9, 0.15, 7, offset);
  for (hotm::LmeKernelVariant v : availableKernels()) {
    KernelScope scope(v);
    ASSERT_TRUE(scope.ok());
    SCOPED_TRACE(std::string("kernel ") + hotm::toString(v));
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(2.5, 5.5);
    for (double gamma : {0.8, 1.8, 4.0}) {
      LmeParameters p;
      p.gamma = gamma;
      for (int k = 0; k < 10; ++k) {
        const std::array<double, 3> x = {offset[0] + u(rng), offset[1] + u(rng), offset[2] + u(rng)};
        const Evaluation e = evaluate(x, 1.0, nodes, p);
        expectConsistent(e, x, nodes);
        // Central differences of p_a (each from a cold start, converged to 1e-12).
        const double step = 1e-5;
        for (int i = 0; i < 3; ++i) {
          std::array<double, 3> xp = x, xm = x;
          xp[i] += step;
          xm[i] -= step;
          const Evaluation ep = evaluate(xp, 1.0, nodes, p), em = evaluate(xm, 1.0, nodes, p);
          ASSERT_EQ(ep.result.status, LmeStatus::Converged);
          ASSERT_EQ(em.result.status, LmeStatus::Converged);
          for (std::size_t a = 0; a < e.shape.size(); ++a)
            EXPECT_NEAR(e.gradient[3 * a + i], (ep.shape[a] - em.shape[a]) / (2 * step), 1e-6);
        }
      }
    }
  }
}

// The vectorised exp of the kernels against std::exp: from the returned lambda, p_a = exp(-beta |d_a|^2 +
// lambda . d_a) / Z recomputed with std::exp must agree to a few ulp, including points close to a face of the
// hull, where |lambda| is large and the exponents cover a wide range.
TEST(LmeShapeFunctions, ShapeFunctionsMatchStdExp) {
  const std::vector<double> nodes = perturbedLattice(8, 0.1, 3);
  const int n = static_cast<int>(nodes.size() / 3);
  LmeParameters p;
  p.supportTolerance = 0.0;   // every node: exponents down to about -90 and beyond
  const std::vector<std::array<double, 3>> xs = {{3.3, 3.7, 3.4}, {0.4, 3.5, 3.5}, {0.12, 0.2, 3.1}, {6.8, 6.7, 6.9}};
  for (hotm::LmeKernelVariant v : availableKernels()) {
    KernelScope scope(v);
    ASSERT_TRUE(scope.ok());
    for (const auto& x : xs) {
      SCOPED_TRACE(std::string("kernel ") + hotm::toString(v) + " x " + std::to_string(x[0]));
      const Evaluation e = evaluate(x, 1.0, nodes, p);
      ASSERT_EQ(e.result.status, LmeStatus::Converged);
      std::vector<double> f(n);
      double fmax = -1e300;
      for (int a = 0; a < n; ++a) {
        double d2 = 0.0, ld = 0.0;
        for (int i = 0; i < 3; ++i) {
          const double d = x[i] - nodes[3 * a + i];
          d2 += d * d;
          ld += e.lambda[i] * d;
        }
        f[a] = -p.gamma * d2 + ld;
        fmax = std::max(fmax, f[a]);
      }
      double z = 0.0;
      for (int a = 0; a < n; ++a) z += std::exp(f[a] - fmax);
      double worst = 0.0;
      for (int a = 0; a < n; ++a) {
        const double ref = std::exp(f[a] - fmax) / z;
        if (ref > 1e-300) worst = std::max(worst, std::abs(e.shape[a] - ref) / ref);
      }
      // The exponents themselves carry round-off of about 1e-16 |f|, |f| up to ~100 here.
      std::printf("[ LME      ] %s kernel, x = (%.2f, %.2f, %.2f): max relative difference to std::exp %.1e\n",
                  hotm::toString(v), x[0], x[1], x[2], worst);
      EXPECT_LT(worst, 5e-13);
    }
  }
}

// The variants agree to round-off on a batch: same statuses and iteration counts, shape functions and gradients
// within 1e-13 (they differ only by fused multiply-adds and the order of the partial sums).
TEST(LmeShapeFunctions, KernelVariantsAgree) {
  if (!hotm::lmeKernelAvailable(hotm::LmeKernelVariant::Avx2)) GTEST_SKIP() << "no AVX2 kernel on this machine";
  LmeParameters p;
  const std::size_t numPoints = 300;
  const BatchCase c = makeBatchCase(p, numPoints, 17);
  const std::size_t entries = c.lists.indices.size();
  struct Out {
    std::vector<double> lambda, shape, gradient;
    std::vector<int> iterations;
    std::vector<LmeStatus> status;
  };
  Out out[2];
  const hotm::LmeKernelVariant variants[2] = {hotm::LmeKernelVariant::Baseline, hotm::LmeKernelVariant::Avx2};
  for (int k = 0; k < 2; ++k) {
    KernelScope scope(variants[k]);
    ASSERT_TRUE(scope.ok());
    Out& o = out[k];
    o.lambda.assign(3 * numPoints, 0.0);
    o.shape.assign(entries, 0.0);
    o.gradient.assign(3 * entries, 0.0);
    o.iterations.assign(numPoints, -1);
    o.status.assign(numPoints, LmeStatus::InvalidInput);
    const hotm::LmeBatchStatistics s = hotm::evaluateLmeBatch(
        p, numPoints, c.points.data(), c.h.data(), c.nodes.data(), c.lists.offsets.data(), c.lists.indices.data(),
        o.lambda.data(), o.shape.data(), o.gradient.data(), o.iterations.data(), o.status.data());
    EXPECT_TRUE(s.allConverged());
  }
  double dShape = 0.0, dGrad = 0.0;
  for (std::size_t q = 0; q < numPoints; ++q) {
    EXPECT_EQ(out[0].status[q], out[1].status[q]);
    EXPECT_EQ(out[0].iterations[q], out[1].iterations[q]);
  }
  for (std::size_t e = 0; e < entries; ++e) {
    dShape = std::max(dShape, std::abs(out[0].shape[e] - out[1].shape[e]));
    for (int i = 0; i < 3; ++i)
      dGrad = std::max(dGrad, std::abs(out[0].gradient[3 * e + i] - out[1].gradient[3 * e + i]));
  }
  std::printf("[ LME      ] baseline vs AVX2 kernel: max |dp| %.1e, max |d grad p| %.1e\n", dShape, dGrad);
  EXPECT_LT(dShape, 1e-13);
  EXPECT_LT(dGrad, 1e-12);
}

// The kernels' vectorised exp against std::exp: relative error below 1e-15 (documented: < 6e-16) over the whole
// range the kernel uses, exactly 0 below -708.
TEST(LmeShapeFunctions, VectorisedExpMatchesStdExp) {
  std::mt19937 rng(3);
  std::vector<double> x;
  std::uniform_real_distribution<double> wide(-707.0, 709.0), narrow(-30.0, 5.0), tiny(-1e-3, 1e-3);
  for (int i = 0; i < 20000; ++i) x.push_back(wide(rng));
  for (int i = 0; i < 20000; ++i) x.push_back(narrow(rng));
  for (int i = 0; i < 2000; ++i) x.push_back(tiny(rng));
  for (double v : {0.0, -0.0, 1.0, -1.0, 0.5 * std::log(2.0), -0.5 * std::log(2.0), std::log(2.0), -13.815510557964274,
                   -707.9, 708.5})
    x.push_back(v);
  x.push_back(-708.5);   // below the flush limit
  x.push_back(-1e300);   // a masked node's exponent
  using Fn = void (*)(const double*, double*, std::size_t);
  std::vector<std::pair<const char*, Fn>> kernels = {{"baseline", &hotm::lme_baseline::expForTesting}};
  if (hotm::lmeKernelAvailable(hotm::LmeKernelVariant::Avx2))
    kernels.push_back({"avx2", &hotm::lme_avx2::expForTesting});
  for (const auto& k : kernels) {
    std::vector<double> y(x.size(), -1.0);
    k.second(x.data(), y.data(), x.size() - 1);   // odd length: the tail path too
    k.second(x.data() + x.size() - 1, y.data() + x.size() - 1, 1);
    double worst = 0.0;
    for (std::size_t i = 0; i + 2 < x.size(); ++i) {
      const double ref = std::exp(x[i]);
      worst = std::max(worst, std::abs(y[i] - ref) / ref);
    }
    std::printf("[ LME      ] %s exp: max relative error %.2e over %zu arguments in [-708, 709]\n", k.first, worst,
                x.size() - 2);
    EXPECT_LT(worst, 1e-15) << k.first;
    EXPECT_EQ(y[x.size() - 2], 0.0) << k.first;
    EXPECT_EQ(y[x.size() - 1], 0.0) << k.first;
  }
}
