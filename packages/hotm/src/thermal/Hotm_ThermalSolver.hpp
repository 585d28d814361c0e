#pragma once
// The implicit thermal step (backward Euler or BDF2), in the temperature form, on the LME discretization:
//
//   R_a(T) = (H_a(T_a) - H_a(T_a^n)) / dt + sum_p V_p k_p(T_p) grad N_a(x_p) . sum_b grad N_b(x_p) T_b - Q_a(T_a) = 0
//
// (BDF2 replaces the first term by (c0 H_a(T) + c1 H_a(T^n) + c2 H_a(T^n-1)) / dt, variable-step coefficients),
// with the lumped nodal enthalpy H_a(T) = sum_p N_a(x_p) m_p e_p(T) (e the material's specific enthalpy, latent
// heat included through the apparent heat capacity, eqs. 42-44), T_p = sum_b N_b(x_p) T_b, and Q_a the heat the
// surface fluxes and volumetric sources bring to node a. Summing R_a over all nodes, the conduction term vanishes (sum_a grad N_a = 0),
// so sum_a (H_a(T^n+1) - H_a(T^n)) = dt sum_a Q_a: energy is conserved exactly by each step (docs/thermal.md).
// With the integration correction (the default; thermal/Hotm_IntegrationCorrection) the test gradients grad N_a in
// the conduction term are the corrected ones, which keeps the energy balance exact and passes the linear patch test.
// Newton's method with the Jacobian C_a/dt delta_ab + K_ab + K'_ab - dQ_a/dT_a delta_ab (K' the k'(T) term,
// "Conductivity Derivative") and each linear system solved by Belos, configured from XML, with the Jacobian either
// applied matrix-free through the supports (Jacobi preconditioner; the default; required by the correction and the
// k'(T) term, which make it non-symmetric) or assembled into a Tpetra matrix for an Ifpack2 preconditioner. Prescribed temperatures replace their nodes'
// equations by T_a = T_D (row and column eliminated, so the matrix stays symmetric); the heat they supply is the
// residual of the eliminated equation, reported with the other heat inputs.
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_CrsMatrix.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/Hotm_ParameterSchema.hpp"
#include "core/Hotm_Types.hpp"

namespace Ifpack2 {
template <class S, class L, class G, class N>
class Preconditioner;
}

namespace hotm {

class MatrixFreeJacobian;
class NodalFields;
class RestartState;
class IntegrationCorrection;
// What the matrix-free operator reads ("Matrix-Free Gradients").
enum class MatrixFreeGradients { Compressed, Double };
struct LocalDiscretization;
class MeshfreeConnectivity;
class Material;

struct ThermalStepResult {
  int newtonIterations = 0;
  int linearIterations = 0;  // summed over the Newton iterations
  double residual = 0;       // final relative residual
  bool converged = false;
  std::string failure;
  // The failure was a NaN or infinity (in the residual, the loads or the Krylov solve): the first owned node of
  // this rank whose residual was not finite (global id, -1: none here) and the surface heat there (W).
  bool nonFinite = false;
  long long nonFiniteNode = -1;
  double nonFiniteHeat = 0;
  // This rank's share at the converged state: heat into the body (W: surface heat + volumetric sources + the
  // heat the prescribed temperatures supply) and the largest |T - T^n| of its owned nodes (K).
  double heatInput = 0, maxChange = 0;
  bool patternBuilt = false;  // the matrix pattern was (re)built in this call
  // Size of the Jacobian (global): rows (nodes), stored entries, and support entries (sum over the material
  // points of their support sizes); the same on every rank.
  GO matrixRows = 0, matrixEntries = 0, supportEntries = 0;
  // Wall time of this call by phase (s): pattern build, matrix assembly, preconditioner + Krylov, residuals.
  double patternSeconds = 0, assemblySeconds = 0, solveSeconds = 0, residualSeconds = 0;
  double cpuSeconds[4] = {0, 0, 0, 0};  // the same phases in thread CPU time (s)
  // The integration correction, when it was (re)computed in this call: CG iterations (-1: not computed) and its
  // final relative residual; its wall time is part of patternSeconds.
  int correctionIterations = -1;
  double correctionResidual = 0;
  int correctionAggregates = 0;          // coarse-level aggregates of the correction's CG (0: Jacobi)
  double correctionCoarseSeconds = 0;    // building its coarse level (s, rank 0)
};

class ThermalSolver {
 public:
  using crs_t = Tpetra::CrsMatrix<SC, LO, GO, NT>;
  static ParameterSchema schema();
  explicit ThermalSolver(const Teuchos::ParameterList& validated);
  ~ThermalSolver();

  // Surface heat at the owned surface nodes for the given owned nodal temperatures: adds heat (W) and dheat/dT
  // (W/K) per owned node index (length numOwnedNodes).
  using SurfaceHeat = std::function<void(const double* ownedT, double* heat, double* dHeatdT)>;

  // What drives one step besides the conduction, all at the end of the step.
  struct Loads {
    SurfaceHeat surfaceHeat;                   // owned surface nodes
    const double* pointHeat = nullptr;         // W per local material point (volumetric sources), or null
    const double* fixedTemperature = nullptr;  // K per overlap node, NaN = free, or null (no prescribed nodes)
  };

  // One step from the owned temperatures Tn to T (both owned, in/out T starts as the guess). The connectivity is
  // the current one; the pattern is rebuilt when it changed since the last call. With BDF2 and an accepted
  // previous step, the two-step formula is used; the caller reports an accepted step with accept().
  ThermalStepResult step(double dt, const LocalDiscretization& d, const MeshfreeConnectivity& c,
                         const std::vector<const Material*>& pointMaterial, const mv_t& Tn, mv_t& T,
                         const Loads& loads);
  // The step from Tn with size dt was accepted: Tn becomes BDF2's T^n-1.
  void accept(const mv_t& Tn, double dt);
  // The next step() uses the BDF2 formula (BDF2 chosen and a step accepted since the start or the last rejection).
  bool nextStepIsBdf2() const { return integrator_ == "BDF2" && !previous_.is_null() && previousDt_ > 0; }
  const std::string& integrator() const { return integrator_; }
  // BDF2's T^n-1 (owned), or null: a reconnection carries it over as it does T^n.
  mv_t* history() { return previous_.is_null() ? nullptr : previous_.get(); }
  // Restart (io/Hotm_Checkpoint): registers the solver's state with the run's registries: BDF2's T^n-1 and its
  // step, and the integration correction's warm start. That warm start is saved twice, as it was before and after
  // the last correction solve, with whether the correction was current for the connectivity: a restart solves
  // a current correction again from the "before" copy (the same xi, bit for bit), else keeps the "after" copy as
  // the next solve's start. c: the run's connectivity (its generation tells whether the correction is current).
  void registerRestart(NodalFields& fields, RestartState& state, const LocalDiscretization& d, const MeshfreeConnectivity& c);
  // Collective, after the restart rebuilt the connectivity the checkpoint had: the correction as the interrupted
  // run held it (solved again from the "before" copy if it was current), or the "after" copy as the next start.
  void finishRestart(const LocalDiscretization& d, const MeshfreeConnectivity& c);


 private:
  // The Jacobian's pattern, rebuilt when the connectivity changes (see buildPattern in the .cpp). The local
  // pattern has one row per overlap node: the owned rows are those of matrix_ (whose columns may include nodes
  // only other ranks' points couple them to), the ghost rows live in ghostValues_ and are added into their
  // owners after each assembly.
  void buildPattern(const LocalDiscretization& d, const MeshfreeConnectivity& c);
  // Throws std::invalid_argument for a "Solver Parameters" name the Belos solver does not know, or "Preconditioner
  // Parameters" Ifpack2 rejects (ls: the "Linear Solver" list).
  void validatePassThrough(const Teuchos::ParameterList& ls) const;
  // w: V_p k_p per point; addToDiagonal adds the capacity and surface-heat terms of row a to its diagonal.
  void assemble(const MeshfreeConnectivity& c, const double* w, const double* fixedT, LO numOwned,
                const std::function<void(LO, double&)>& addToDiagonal);
  double tolerance_;
  int maxIterations_;
  std::string integrator_;
  bool enthalpyUpdate_ = true;
  bool correction_ = true;              // variationally consistent integration (thermal/Hotm_IntegrationCorrection)
  bool conductivityDerivative_ = true;  // the k'(T) term in the Jacobian
  double correctionTolerance_ = 1e-4;
  bool correctionTwoLevel_ = true;     // the correction's CG with the coarse level (thermal/Hotm_CoarseSpace)
  std::unique_ptr<IntegrationCorrection> vci_;
  std::vector<double> vciWarmIn_;  // the correction's warm start before its last solve (owned nodes, 3 each)
  std::vector<double> vciWarmLoaded_[2];  // restart: the loaded "before" and "after" copies
  bool vciCurrentLoaded_ = false;
  std::uint64_t vciGeneration_ = 0;
  const LocalDiscretization* vciDisc_ = nullptr;
  Teuchos::RCP<mv_t> previous_;  // T^n-1 (owned) for BDF2
  double previousDt_ = 0;
  std::string solverType_, precType_;
  bool automaticSolver_ = false;  // "Automatic": CG for a symmetric Jacobian, GMRES otherwise (decided per step)
  Teuchos::ParameterList solverParams_, precParams_;
  bool matrixFree_ = false;  // the "Operator" chosen is matrix-free: Belos applies the Jacobian through the supports
  MatrixFreeGradients gradients_ = MatrixFreeGradients::Compressed;  // what the matrix-free operator reads
  bool adaptiveTolerance_ = true;  // no "Convergence Tolerance" given: set per Newton iteration (inexact Newton)
  Teuchos::RCP<MatrixFreeJacobian> mfJacobian_;
  bool report_ = false;  // HOTM_THERMAL_REPORT set: rank 0 prints the size and phase times of every step
  // Connectivity the pattern was built for.
  std::vector<std::int64_t> lastOffsets_;
  std::vector<LO> lastNodes_;
  // Node -> point transpose: for overlap row a, the points p whose support holds a (increasing p) and a's slot
  // in that support.
  std::vector<std::int64_t> rowStart_;
  std::vector<LO> rowPoint_;
  std::vector<std::uint16_t> rowSlot_;
  // Local pattern, nl rows: entries [rowPtr_[a], rowPtr_[a+1]) of the concatenation (matrix_ values of the owned
  // rows | ghostValues_), columns sorted by local index (overlap-local; columns >= nl are nodes outside the
  // overlap map, in owned rows only). mirror_[j] of the entry (a, b), gid b < gid a, coupled by a local point:
  // the offset of (b, a) in row b (the value is copied from there); kNone or kExtra (the .cpp) otherwise.
  std::vector<std::int64_t> rowPtr_;
  std::vector<LO> ghostCols_;
  std::vector<double> ghostValues_;
  std::vector<std::uint16_t> mirror_;
  std::vector<int> diagonal_;  // offset of (a, a) in row a
  std::vector<int> pos_;       // assembly scratch
  // Pattern-build scratch (support words, full local rows), kept so that a rebuild reuses the pages: first-touching
  // memory is expensive (measured 25 us per 4 KiB page on the benchmark machine).
  std::vector<std::size_t> maskStart_;  // per point: its support as (word, bits) pairs, 64 nodes a word
  std::vector<LO> maskWord_;
  std::vector<std::uint64_t> maskBits_;
  std::vector<std::int64_t> fullStart_;  // the local rows
  std::vector<LO> fullCol_;
  std::int64_t ownedEntries_ = 0;
  // Ghost rows to their owners: per neighbour rank, the ghost rows sent (in order) and the positions in the
  // owned values where the received entries are added.
  std::vector<int> sendRanks_, recvRanks_;
  std::vector<std::vector<LO>> sendRows_;
  std::vector<std::vector<std::int64_t>> recvPos_;
  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  GO globalRows_ = 0, globalEntries_ = 0, globalSupport_ = 0;
  struct Scratch {  // step()'s arrays, kept between calls
    std::vector<int> pointMat;
    std::vector<double> lumped, ownedLumped, oldH, Tp, kp, gradT, heat, dheat, wp, capOv, ownedT, sigma;
  } scratch_;
  Teuchos::RCP<crs_t> matrix_;
  Teuchos::RCP<Ifpack2::Preconditioner<SC, LO, GO, NT>> prec_;
  Teuchos::RCP<const map_t> overlapMap_;
};

}  // namespace hotm
