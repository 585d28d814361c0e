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
// three right-hand sides at once. The defect of the last xi on a new connectivity, R = r - L xi =
// b - sum_p V_p G^_a, comes with forming G^ (no operator application): xi is reused while it stays below a reuse
// tolerance, and CG (warm-started from xi, moved toward its extrapolation from the last solves: see compute)
// runs to the solve tolerance once it exceeds it. G^ keeps (i) and (ii)
// exactly for any xi; only (iii), the patch test, holds to the defect. L acts like a fourth-order operator
// (Jacobi-CG needs O((L/h)^2) iterations); the two-level preconditioner adds a piecewise-linear coarse level on
// aggregates (thermal/Hotm_LinearCoarseSpace), kept across solves while CG converges at least half as fast as on
// the first solve with it. docs/thermal.md derives it; docs/mechanics.md (Speed) measures the reuse.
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
  int iterations = 0;          // CG iterations
  int aggregates = 0;          // coarse-level aggregates (0: Jacobi alone)
  bool coarseBuilt = false;    // whether this call built the coarse level (else the kept one served, or none)
  double coarseSeconds = 0;    // building it (s)
  double initialResidual = 0;  // max over components of |r - L xi| / |r| with the xi of the last call
  double finalResidual = 0;    // the same with the xi returned (the divergence-theorem defect of G^)
  bool solved = false;         // whether CG ran (initialResidual above the reuse tolerance)
  bool converged = false;      // finalResidual <= the tolerance after a solve, <= the reuse tolerance without
};

// Per point: xbar_p (3) and C_p^-1 (9, row-major), on the last connectivity.
struct SymmetricCorrectionFrames {
  std::vector<double> xbar, cinv;
};

class SymmetricCorrection {
 public:
  // tolerance: the relative defect |r - L xi| / |r| (per component) a solve goes down to; reuseTolerance (taken
  // as at least tolerance): the largest defect with which the last xi is reused without a solve. twoLevel: CG
  // preconditioned by Jacobi plus the piecewise-linear coarse level with cells of cellFactor nodal spacings (at
  // most maxAggregates); otherwise Jacobi alone. (Cells of 3 spacings took 35% fewer iterations on the
  // mechanics benchmark but broke the static droplet's 1-vs-2-rank agreement: docs/mechanics.md, Speed.)
  // extrapolation: the order (0, 1 or 2) of the start's extrapolation from the last calls' xi (see compute);
  // off by default: with it the static droplet's and the Marangoni layer's 1-vs-2-rank agreement fell to 7e-6
  // and 3e-8 (verify_droplet b, e; docs/mechanics.md, Speed).
  SymmetricCorrection(double tolerance, int maxIterations, bool twoLevel = true, double cellFactor = 4.0,
                      int maxAggregates = 1500, double reuseTolerance = 0.0, int extrapolation = 0);
  ~SymmetricCorrection();  // both out of line: the coarse level's type is complete only there
  // Collective. Forms the corrected gradients on the connectivity c (current node positions c.nodePositions(),
  // weights d.mpVolume) with the last xi extrapolated from the history (the warm start, zero when the owned nodes
  // changed), and solves for a new xi only if their defect exceeds the reuse tolerance. replay: a restart redoing the checkpoint's last call
  // with the coarse level as saved after it (loadCoarse): the kept coarse level is used as it is, neither
  // rebuilt nor judged.
  SymmetricCorrectionStats compute(const LocalDiscretization& d, const MeshfreeConnectivity& c, bool replay = false);
  // G^, 3 per support entry of the connectivity last computed.
  const std::vector<double>& gradients() const { return gradients_; }
  // The next call's start (restart saves and restores it).
  WarmStart& warmStart() { return warm_; }
  // The xi of the two calls before the warm start's (x1 the later) on the warm start's owned nodes, the number of
  // calls in a row up to the last that solved (at most 3), and the number of support components at the last
  // call: with the warm start, the next call's start (restart state).
  struct XiHistory {
    std::vector<double> x1, x2;
    int count = 0;
    int components = -1;
  };
  XiHistory& history() { return history_; }
  // The kept coarse level and its rebuild criterion, as restart state: `global` the same on every rank, `nodal`
  // kCoarseNodal values per owned node. Bit for bit: a loaded coarse level preconditions as the saved one did.
  static constexpr int kCoarseNodal = 4;
  void saveCoarse(std::vector<double>& global, std::vector<double>& nodal) const;
  void loadCoarse(const LocalDiscretization& d, const std::vector<double>& global, const std::vector<double>& nodal);
  // Incremented whenever the coarse level or its criterion changes (the caller re-saves the global part then).
  long long coarseVersion() const { return coarseVersion_; }

 private:
  double tolerance_, reuseTolerance_;
  int maxIterations_;
  bool twoLevel_;
  double cellFactor_;
  int maxAggregates_;
  int extrapolation_;
  std::unique_ptr<LinearAggregationCoarseSpace> coarse_;  // built at the first two-level solve, kept while it works
  double coarseRate_ = 0;     // CG's log residual reduction per iteration on the first solve with coarse_
  bool coarseStale_ = false;  // a later solve converged at less than half that rate: rebuild at the next
  long long coarseVersion_ = 0;
  std::vector<double> gradients_;
  SymmetricCorrectionFrames frames_;
  struct Work;  // scratch kept between calls
  std::unique_ptr<Work> work_;
  WarmStart warm_;  // the last xi (thermal/Hotm_ColumnCg)
  XiHistory history_;
};

}  // namespace hotm
