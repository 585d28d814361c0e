// The connected components of the meshfree supports (discretization/Hotm_SupportComponents) and the gradient
// corrections on two bodies far apart. Each body is a component of its own, numbered alike on any number of
// ranks; and when one body's area vectors do not close its surface (as after nodes moved), the corrections'
// right-hand sides are made consistent body by body, so CG converges. Removing the null-space part once over all
// nodes left the inconsistency in each body and CG diverged (residual 8e7 on two balls at the first step).
#include <gtest/gtest.h>

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>

#include <cmath>
#include <set>

#include "discretization/Hotm_GlobalDiscretization.hpp"
#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "discretization/Hotm_SupportComponents.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "parallel/Hotm_GhostLayer.hpp"
#include "parallel/Hotm_NodalFields.hpp"
#include "parallel/Hotm_Partitioner.hpp"
#include "thermal/Hotm_IntegrationCorrection.hpp"
#include "thermal/Hotm_SymmetricCorrection.hpp"
#include "../support/Hotm_TestDiscretizations.hpp"

namespace {

// Two jittered Kuhn cubes of n^3 cells (10 um), the second moved 1 mm along x: two bodies, no support shared.
hotm::TetMesh twoCubes(int n) {
  hotm::TetMesh a = hotm::test::kuhnCube(n, 1e-5, 0.2), b = a;
  for (std::size_t i = 0; i < b.coords.size(); i += 3) b.coords[i] += 1e-3;
  a.append(b);
  return a;
}

struct Connected {
  hotm::LocalDiscretization d;
  hotm::MeshfreeParameters mp;
  hotm::MeshfreeConnectivity c{mp};
  hotm::ConnectivityDiagnostics diag;
  void connect() {
    diag = c.rebuild(d.mpX.data(), d.mpSpacing.data(), d.mpGid.data(), static_cast<std::size_t>(d.numPoints()),
                     overlapX.data(), d.nodeGid.data(), static_cast<std::size_t>(d.numOverlapNodes()));
  }
  std::vector<double> overlapX;
};

}  // namespace

TEST(SupportComponents, OneComponentPerSeparateBodyOnAnyRanks) {
  Teuchos::RCP<const Teuchos::Comm<int>> comm = Tpetra::getDefaultComm();
  hotm::GlobalDiscretization g = hotm::discretize(twoCubes(4));
  std::vector<int> part;
  if (comm->getRank() == 0) part = hotm::partitionNodes(g.numNodes(), g.mpNodes, comm->getSize());
  Connected s;
  s.d = hotm::distribute(comm, g, part);
  hotm::NodalFields fields(s.d);
  fields.add("position", 3);
  {
    auto x = fields.owned("position").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (hotm::LO a = 0; a < s.d.numOwnedNodes; ++a)
      for (int k = 0; k < 3; ++k) x(a, k) = s.d.nodeX0[3 * a + k];
  }
  hotm::rebuildGhostLayer(s.d, fields, 5e-5);
  fields.updateGhosts("position");
  {
    auto x = fields.overlap("position").getLocalViewHost(Tpetra::Access::ReadOnly);
    s.overlapX.resize(3 * static_cast<std::size_t>(s.d.numOverlapNodes()));
    for (hotm::LO a = 0; a < s.d.numOverlapNodes(); ++a)
      for (int k = 0; k < 3; ++k) s.overlapX[3 * a + k] = x(a, k);
  }
  s.connect();
  ASSERT_LT(s.diag.failedPoint, 0) << s.diag.failure;
  const hotm::SupportComponents sc = hotm::supportComponents(s.d, s.c);
  EXPECT_EQ(sc.count, 2);
  // The numbering follows the largest global id, so the first cube (the smaller ids) is component 0 on any ranks.
  for (hotm::LO a = 0; a < s.d.numOwnedNodes; ++a) ASSERT_EQ(sc.ofNode[a], s.d.nodeBody[a]) << "node " << s.d.nodeGid[a];
  // Ghosts carry their owner's component: the support of every point lies in one component.
  for (std::size_t p = 0; p < s.c.numPoints(); ++p)
    for (std::int64_t e = s.c.offsets()[p]; e < s.c.offsets()[p + 1]; ++e)
      ASSERT_EQ(sc.ofNode[s.c.nodes()[e]], s.d.mpBody[p]) << "point " << s.d.mpGid[p];

  // removeComponentPolynomials: a field linear on each body, different per body, vanishes; a field orthogonal to
  // them is kept.
  hotm::mv_t b(s.d.ownedNodeMap, 2);
  {
    auto v = b.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (hotm::LO a = 0; a < s.d.numOwnedNodes; ++a) {
      const double* x = &s.d.nodeX0[3 * a];
      v(a, 0) = s.d.nodeBody[a] == 0 ? 1.0 + 2e5 * x[0] - 3e5 * x[2] : -4.0 + 7e4 * x[1];
      v(a, 1) = v(a, 0) + (x[0] * x[0] + x[1] * x[2]) * 1e10;  // plus a quadratic part, which stays (in part)
    }
  }
  hotm::removeComponentPolynomials(s.d, sc, s.overlapX.data(), b, 1);
  Teuchos::Array<double> n(2);
  b.normInf(n());
  EXPECT_LT(n[0], 1e-12);
  EXPECT_GT(n[1], 0.1);
}

// One body's surface area vectors shifted by a constant (they no longer close its surface), the other's intact:
// the symmetric and the variationally consistent corrections both converge, and the intact body keeps its exact
// divergence theorem.
TEST(SupportComponents, CorrectionsConvergeWhenOneBodyIsInconsistent) {
  Connected s;
  {
    Teuchos::RCP<const Teuchos::Comm<int>> self = Teuchos::rcp(new Teuchos::SerialComm<int>());
    hotm::GlobalDiscretization g = hotm::discretize(twoCubes(5));
    std::vector<int> part(static_cast<std::size_t>(g.numNodes()), 0);
    s.d = hotm::distribute(self, g, part);
  }
  s.overlapX = s.d.nodeX0;
  s.connect();
  ASSERT_LT(s.diag.failedPoint, 0) << s.diag.failure;
  double amax = 0;
  for (double v : s.d.surfaceAreaVector) amax = std::max(amax, std::abs(v));
  for (std::size_t i = 0; i < s.d.surfaceNode.size(); ++i)
    if (s.d.nodeBody[s.d.surfaceNode[i]] == 1) s.d.surfaceAreaVector[3 * i] += 0.01 * amax;
  hotm::SymmetricCorrection sym(1e-10, 3000);
  const auto st = sym.compute(s.d, s.c);
  EXPECT_TRUE(st.converged) << "residual " << st.finalResidual << " after " << st.iterations;
  hotm::IntegrationCorrection vc(1e-10, 3000);
  const auto sv = vc.compute(s.d, s.c);
  EXPECT_TRUE(sv.converged) << "residual " << sv.finalResidual;
  // Body 0: sum_p V_p G^_a(x_p) = b_a exactly (to the tolerance's order).
  const std::size_t nn = static_cast<std::size_t>(s.d.numOverlapNodes());
  std::vector<double> lhs(3 * nn, 0.0), rhs(3 * nn, 0.0);
  for (std::size_t i = 0; i < s.d.surfaceNode.size(); ++i)
    for (int k = 0; k < 3; ++k) rhs[3 * s.d.surfaceNode[i] + k] = s.d.surfaceAreaVector[3 * i + k];
  for (std::size_t p = 0; p < s.c.numPoints(); ++p)
    for (std::int64_t e = s.c.offsets()[p]; e < s.c.offsets()[p + 1]; ++e)
      for (int k = 0; k < 3; ++k) lhs[3 * s.c.nodes()[e] + k] += s.d.mpVolume[p] * sym.gradients()[3 * e + k];
  double err = 0;
  for (std::size_t a = 0; a < nn; ++a)
    if (s.d.nodeBody[a] == 0)
      for (int k = 0; k < 3; ++k) err = std::max(err, std::abs(lhs[3 * a + k] - rhs[3 * a + k]));
  EXPECT_LT(err, 1e-8 * amax);  // amax: the largest area-vector component (m^2)
}
