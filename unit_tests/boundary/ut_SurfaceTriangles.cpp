// The surface geometry recomputed from the boundary triangles (boundary/Hotm_SurfaceTriangles): under an affine
// motion x -> A x every triangle's area vector maps exactly by cof(A) = det(A) A^-T (Nanson), so the nodes' b_a
// must equal cof(A) b_a,0 to round-off, and sum_a b_a = 0 (a closed surface). Serial: every rank runs the same.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "boundary/Hotm_SurfaceTriangles.hpp"
#include "discretization/Hotm_GlobalDiscretization.hpp"
#include "mesh/Hotm_GmshGenerator.hpp"

TEST(SurfaceTriangles, AffineMotionMatchesNansonAndTheSurfaceCloses) {
  const double c[3] = {0, 0, 0};
  const hotm::GlobalDiscretization g = hotm::discretize(hotm::generateFilletedCube(c, 1e-3, 1.2e-4, 2e-4, "cube"));
  hotm::LocalDiscretization d;
  const hotm::LO n = static_cast<hotm::LO>(g.numNodes());
  d.numOwnedNodes = n;
  for (hotm::LO i = 0; i < n; ++i) d.nodeGid.push_back(i);
  for (std::int64_t s : g.surfaceNode) d.surfaceNode.push_back(static_cast<hotm::LO>(s));
  d.surfaceArea = g.surfaceArea;
  d.surfaceNormal = g.surfaceNormal;
  d.surfaceAreaVector = g.surfaceAreaVector;
  for (std::int64_t v : g.surfaceTriangles) d.surfaceTriangles.push_back(v);
  const double A[9] = {1.3, 0.2, -0.1, 0.05, 0.8, 0.3, -0.2, 0.1, 1.1};
  const double cof[9] = {A[4] * A[8] - A[5] * A[7], A[5] * A[6] - A[3] * A[8], A[3] * A[7] - A[4] * A[6],
                         A[2] * A[7] - A[1] * A[8], A[0] * A[8] - A[2] * A[6], A[1] * A[6] - A[0] * A[7],
                         A[1] * A[5] - A[2] * A[4], A[2] * A[3] - A[0] * A[5], A[0] * A[4] - A[1] * A[3]};
  std::vector<double> x(3 * static_cast<std::size_t>(n));
  for (hotm::LO i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r)
      x[3 * i + r] = A[3 * r] * g.nodeX[3 * i] + A[3 * r + 1] * g.nodeX[3 * i + 1] + A[3 * r + 2] * g.nodeX[3 * i + 2];
  EXPECT_EQ(hotm::updateSurfaceFromTriangles(d, x.data()), 0);
  double worst = 0, scale = 0, sum[3] = {0, 0, 0};
  for (std::size_t k = 0; k < d.surfaceNode.size(); ++k) {
    const double* b0 = &g.surfaceAreaVector[3 * k];
    for (int r = 0; r < 3; ++r) {
      const double e = cof[3 * r] * b0[0] + cof[3 * r + 1] * b0[1] + cof[3 * r + 2] * b0[2];
      worst = std::max(worst, std::abs(d.surfaceAreaVector[3 * k + r] - e));
      scale = std::max(scale, std::abs(e));
      sum[r] += d.surfaceAreaVector[3 * k + r];
    }
    const double* b = &d.surfaceAreaVector[3 * k];
    const double len = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    EXPECT_NEAR(d.surfaceNormal[3 * k] * len, b[0], 1e-12 * len);
    EXPECT_GE(d.surfaceArea[k], len * (1 - 1e-12));  // |b| <= area: equal on flat faces, less at edges
  }
  EXPECT_LT(worst, 1e-12 * scale);
  for (int r = 0; r < 3; ++r) EXPECT_LT(std::abs(sum[r]), 1e-12 * scale);
}
