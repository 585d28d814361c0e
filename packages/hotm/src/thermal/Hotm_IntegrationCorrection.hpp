#pragma once
// Variationally consistent integration (VCI, after Chen, Hillman & Rueter, IJNME 2013) for the conduction term.
//
// One-point quadrature at the material points does not integrate the LME gradients exactly: the discrete
// divergence theorem
//     sum_p V_p grad N_a(x_p) = b_a            (b_a: node a's outward area vector, zero inside)     (*)
// fails by r_a = b_a - sum_p V_p grad N_a(x_p), and with it the linear patch test (a steady linear temperature
// is not reproduced; docs/thermal.md measures 0.3% at h = 10 um) and second-order convergence near boundaries.
// The correction replaces the test-function gradients (Petrov-Galerkin; the trial gradients, and so the
// temperature gradient, stay the LME ones):
//     grad~ N_a(x_p) = grad N_a(x_p) + N_a(x_p) (xi_a - xibar_p),   xibar_p = sum_b N_b(x_p) xi_b,
// with one vector xi_a per node. Whatever xi is, sum_a grad~ N_a(x_p) = 0, so the conduction term still sums to
// zero over the nodes and every step conserves energy exactly. (*) holds for grad~ N when
//     (M_L - M_C) xi = r,   (M_L - M_C)_ab = sum_p V_p N_a(x_p) (delta_ab - N_b(x_p)),
// a graph Laplacian (symmetric positive semi-definite, null space: constants on each connected set of nodes;
// sum_a r_a = 0 makes it consistent). It is solved by Jacobi-preconditioned CG, three right-hand sides at once,
// once per connectivity. b_a is the tributary area vector the surface loads use, so the corrected scheme is
// exact for linear temperatures with the loads as HOTM applies them.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/Hotm_Types.hpp"
#include "thermal/Hotm_ColumnCg.hpp"
#include "thermal/Hotm_CoarseSpace.hpp"

namespace hotm {

struct LocalDiscretization;
class MeshfreeConnectivity;

struct IntegrationCorrectionStats {
  int iterations = 0;         // CG iterations
  int aggregates = 0;         // coarse-level aggregates (0: Jacobi alone)
  double coarseSeconds = 0;   // building the coarse level (s)
  double initialDefect = 0;   // max over components of |r| (m^2): the uncorrected violation of (*)
  double finalResidual = 0;   // max over components of |r - (M_L - M_C) xi| / |r|
  bool converged = false;
};

class IntegrationCorrection {
 public:
  // twoLevel: CG preconditioned by Jacobi plus the aggregation coarse level (thermal/Hotm_CoarseSpace) with cells
  // of cellFactor nodal spacings; otherwise Jacobi alone.
  IntegrationCorrection(double tolerance, int maxIterations, bool twoLevel = true, double cellFactor = 4.0)
      : tolerance_(tolerance), maxIterations_(maxIterations), twoLevel_(twoLevel), cellFactor_(cellFactor) {}
  // Collective. Solves for xi on the connectivity c (the points' volumes d.mpVolume are the quadrature weights).
  // Starts from the previous xi when the node maps are the same.
  IntegrationCorrectionStats compute(const LocalDiscretization& d, const MeshfreeConnectivity& c);
  // 3 per overlap node (m^-1).
  const std::vector<double>& xi() const { return xi_; }
  // 3 per material point: xibar_p = sum_b N_b(x_p) xi_b (m^-1).
  const std::vector<double>& xibar() const { return xibar_; }
  const IntegrationCorrectionStats& stats() const { return stats_; }
  // The next solve's start (restart saves and restores it).
  WarmStart& warmStart() { return warm_; }

 private:
  double tolerance_;
  int maxIterations_;
  bool twoLevel_;
  double cellFactor_;
  AggregationCoarseSpace coarse_;
  std::vector<double> xi_, xibar_;
  WarmStart warm_;  // the last xi (thermal/Hotm_ColumnCg)
  IntegrationCorrectionStats stats_;
};

// The corrected test gradients at point p, entry e = off[p] .. off[p+1] (for tests and the residual):
// out[3 e + k] = G[3 e + k] + N[e] (xi[3 nodes[e] + k] - xibar[3 p + k]).
void correctedGradients(const std::int64_t* off, std::size_t np, const LO* nodes, const double* N, const double* G,
                        const double* xi, const double* xibar, double* out);

}  // namespace hotm
