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
// Newton's method with the Jacobian C_a/dt delta_ab + K_ab - dQ_a/dT_a delta_ab (the k'(T) term is left out: a
// quasi-Newton step; it converges to the same solution) and each linear system solved by Belos with an Ifpack2
// preconditioner, both configured from XML. Prescribed temperatures replace their nodes' equations by T_a = T_D
// (row and column eliminated, so the matrix stays symmetric); the heat they supply is the residual of the
// eliminated equation, reported with the other heat inputs.
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_FECrsGraph.hpp>
#include <Tpetra_FECrsMatrix.hpp>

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

struct LocalDiscretization;
class MeshfreeConnectivity;
class Material;

struct ThermalStepResult {
  int newtonIterations = 0;
  int linearIterations = 0;  // summed over the Newton iterations
  double residual = 0;       // final relative residual
  bool converged = false;
  std::string failure;
  // This rank's share at the converged state: heat into the body (W: surface heat + volumetric sources + the
  // heat the prescribed temperatures supply) and the largest |T - T^n| of its owned nodes (K).
  double heatInput = 0, maxChange = 0;
  bool patternBuilt = false;  // the matrix pattern was (re)built in this call
  // Wall time of this call by phase (s): pattern build, matrix assembly, preconditioner + Krylov, residuals.
  double patternSeconds = 0, assemblySeconds = 0, solveSeconds = 0, residualSeconds = 0;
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
  const std::string& integrator() const { return integrator_; }


 private:
  void buildPattern(const LocalDiscretization& d, const MeshfreeConnectivity& c);
  double tolerance_;
  int maxIterations_;
  std::string integrator_;
  Teuchos::RCP<mv_t> previous_;  // T^n-1 (owned) for BDF2
  double previousDt_ = 0;
  std::string solverType_, precType_;
  Teuchos::ParameterList solverParams_, precParams_;
  // Pattern state.
  std::vector<std::int64_t> lastOffsets_;
  std::vector<LO> lastNodes_;
  std::vector<std::int64_t> rowStart_;  // per overlap row: start of its point list
  std::vector<std::int64_t> rowEntry_;  // the connectivity entry (p, a) of each (row a, point p) pair
  std::vector<LO> rowPoint_;
  std::vector<std::int64_t> colStart_;  // per overlap row: its columns (overlap-local) in colIndex_
  std::vector<LO> colIndex_;
  Teuchos::RCP<Tpetra::FECrsGraph<LO, GO, NT>> graph_;
  Teuchos::RCP<Tpetra::FECrsMatrix<SC, LO, GO, NT>> matrix_;
  Teuchos::RCP<Ifpack2::Preconditioner<SC, LO, GO, NT>> prec_;
  Teuchos::RCP<const map_t> overlapMap_;
};

}  // namespace hotm
