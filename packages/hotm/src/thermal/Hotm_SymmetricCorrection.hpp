#pragma once
// A symmetric integration correction: corrected gradients used as test *and* trial functions. The mechanics uses
// them ("Mechanics" "Corrected Gradients") for the strain increment and the internal forces alike, which keeps the
// stiffness symmetric and passes the mechanical patch test. (The thermal step used it as "Integration Correction"
// "Consistent Symmetric" until its moving-node benchmark, run before the right-hand side's null-space part was
// removed, diverged; bench/thermal_history.md.) The gradients
//   (i)   sums to zero over the nodes at each point (energy is conserved exactly),
//   (ii)  reproduces linear fields exactly: sum_a G^_a(x_p) x_a^T = I (the temperature gradient of a linear field),
//   (iii) satisfies the discrete divergence theorem sum_p V_p G^_a(x_p) = b_a (the linear patch test).
// With the LME gradients g, shape functions N, xbar_p = sum_a N_a x_a and C_p = sum_a N_a (x_a - xbar_p)(x_a -
// xbar_p)^T at each point, and one vector xi_a per node:
//   G^_a(x_p) = g_a(x_p) + N_a(x_p) [ (xi_a - xibar_p) - E_p^T C_p^-1 (x_a - xbar_p) ],
//   xibar_p = sum_b N_b xi_b,   E_p = sum_b N_b (x_b - xbar_p)(xi_b - xibar_p)^T:
// the variationally consistent correction (thermal/Hotm_IntegrationCorrection) with its part linear in x
// removed at each point, which gives (i) and (ii) for any xi. (iii) is then, per component, the linear system
//   L xi = r,   r_a = b_a - sum_p V_p g_a(x_p),
//   L_ab = sum_p V_p [ N_a delta_ab - N_a N_b - N_a (x_a - xbar_p)^T C_p^-1 (x_b - xbar_p) N_b ],
// symmetric positive semi-definite (per point: diag(N)^1/2 (I - Q_p) diag(N)^1/2, Q_p the projector on the
// point's constants and linear functions), whose null space holds the linear fields; r is orthogonal to them
// (sum_a r_a = 0 and sum_a r_a x_a^T = 0, both exact), so it is consistent. Solved by preconditioned CG,
// three right-hand sides at once, once per connectivity. L acts like a fourth-order operator (Jacobi-CG needs
// O((L/h)^2) iterations); the two-level preconditioner adds a piecewise-linear coarse level on aggregates
// (thermal/Hotm_LinearCoarseSpace). docs/thermal.md derives it.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/Hotm_Types.hpp"
#include "thermal/Hotm_ColumnCg.hpp"

namespace hotm {

struct LocalDiscretization;
class MeshfreeConnectivity;
class LinearAggregationCoarseSpace;

struct SymmetricCorrectionStats {
  int iterations = 0;        // CG iterations
  int aggregates = 0;        // coarse-level aggregates (0: Jacobi alone)
  double coarseSeconds = 0;  // building the coarse level (s)
  double finalResidual = 0;  // max over components of |r - L xi| / |r|
  bool converged = false;
};

class SymmetricCorrection {
 public:
  // twoLevel: CG preconditioned by Jacobi plus the piecewise-linear coarse level with cells of cellFactor nodal
  // spacings (at most maxAggregates); otherwise Jacobi alone.
  SymmetricCorrection(double tolerance, int maxIterations, bool twoLevel = true, double cellFactor = 4.0,
                      int maxAggregates = 1500);
  ~SymmetricCorrection();  // both out of line: the coarse level's type is complete only there
  // Collective. Solves for xi on the connectivity c (current node positions c.nodePositions(), weights
  // d.mpVolume) and forms the corrected gradients. Starts from the previous xi when the owned nodes are the same.
  SymmetricCorrectionStats compute(const LocalDiscretization& d, const MeshfreeConnectivity& c);
  // G^, 3 per support entry of the connectivity last computed.
  const std::vector<double>& gradients() const { return gradients_; }
  // The next solve's start (restart saves and restores it).
  WarmStart& warmStart() { return warm_; }

 private:
  double tolerance_;
  int maxIterations_;
  bool twoLevel_;
  double cellFactor_;
  int maxAggregates_;
  std::unique_ptr<LinearAggregationCoarseSpace> coarse_;  // built at the first two-level solve
  std::vector<double> gradients_;
  WarmStart warm_;  // the last xi (thermal/Hotm_ColumnCg)
};

}  // namespace hotm
