#include "thermal/Hotm_ThermalSolver.hpp"
#include "core/Hotm_Error.hpp"

#include <BelosLinearProblem.hpp>
#include <BelosTpetraAdapter.hpp>
#include <BelosSolverFactory.hpp>
#include <Ifpack2_AdditiveSchwarz_decl.hpp>
#include <Ifpack2_Factory.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultSerialComm.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <iterator>
#include <type_traits>


#include "core/Hotm_HugePages.hpp"
#include "core/Hotm_ParameterSchema.hpp"
#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "materials/Hotm_Material.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "thermal/Hotm_CompressedGradients.hpp"
#include "thermal/Hotm_ConductionKernels.hpp"
#include "thermal/Hotm_IntegrationCorrection.hpp"
#include "io/Hotm_Checkpoint.hpp"
#include "parallel/Hotm_NodalFields.hpp"

// Belos' solver registry is a function-local static of SolverFactoryParent whose type holds std::string: Clang
// mangles it with an ABI tag GCC does not give it, so a Clang-built libhotm instantiating the factory's members
// would get a second, empty registry beside the one the (GCC-built) Belos library fills. The members that read
// the registry are therefore taken from the library's instantiation (libtrilinos_belostpetra exports them).
using HotmBelosFactory = Belos::Impl::SolverFactoryParent<hotm::SC, hotm::mv_t,
                                                          Tpetra::Operator<hotm::SC, hotm::LO, hotm::GO, hotm::NT>>;
extern template Teuchos::RCP<HotmBelosFactory::solver_base_type> HotmBelosFactory::getSolver(
    const std::string&, const Teuchos::RCP<Teuchos::ParameterList>&);
extern template Teuchos::RCP<HotmBelosFactory::solver_base_type> HotmBelosFactory::create(
    const std::string&, const Teuchos::RCP<Teuchos::ParameterList>&);
extern template int HotmBelosFactory::numSupportedSolvers() const;
extern template Teuchos::Array<std::string> HotmBelosFactory::supportedSolverNames() const;
extern template bool HotmBelosFactory::isSupported(const std::string&) const;
extern template std::string HotmBelosFactory::description() const;
extern template void HotmBelosFactory::describe(Teuchos::FancyOStream&, const Teuchos::EVerbosityLevel) const;

namespace hotm {

using op_t = Tpetra::Operator<SC, LO, GO, NT>;
static_assert(std::is_same<LO, int>::value, "the conduction kernels take int node indices");

namespace {
// Message tags of the ghost-row exchange.
constexpr int kTagSizes = 7401, kTagPattern = 7402, kTagValues = 7403;
constexpr int kPrefetch = 4;  // (row, point) pairs ahead
// mirror_ entries that copy nothing: couplings formed in their own row (upper part, diagonal), and columns only
// other ranks couple to the row.
constexpr std::uint16_t kNone = 0xFFFF, kExtra = 0xFFFE;

std::string sci3(double v) {  // 1.234e-05: small residuals stay readable (std::to_string gives 0.000000)
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

// Belos' solvers for symmetric operators only, whatever the spelling Belos accepts ("cg", "Pseudo Block CG",
// "PSEUDOBLOCKCG", ...): the CG family (not BiCGStab), MINRES and PCPG.
bool needsSymmetricOperator(const std::string& name) {
  std::string c;
  for (char ch : name)
    if (ch != ' ' && ch != '-' && ch != '_') c += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return (c.find("CG") != std::string::npos && c.find("BICG") == std::string::npos) || c == "MINRES" || c == "PCPG";
}

}  // namespace

// The Jacobian applied without a matrix (the "Matrix-Free" operator):
//   J x = sum_p w_p grad N(x_p)^T (grad N(x_p) . x) + (C / dt - dQ/dT) x,   w_p = V_p k_p,
// with the rows and columns of prescribed nodes those of the identity, as in the assembled matrix. One product
// reads each support once: the point's gradients are gathered against x and, still in L1, scattered back. With
// "Matrix-Free Gradients" = "Compressed" (the default) it reads a packed 32-bit fixed-point copy of the gradients
// (thermal/Hotm_CompressedGradients: 14 instead of 28 bytes per support entry, 26 with the corrected test
// gradients; the product is bound by memory bandwidth), made again only when the shape functions change; with
// "Double" the connectivity's gradients (thermal/Hotm_ConductionKernels). Newton's residual stays in double, so
// the converged temperatures meet the same Newton tolerance. The ghost contributions reach their owners by the node Import in reverse (ADD). Its inverse
// diagonal (Jacobi) is the preconditioner. With the integration correction or the k'(T) term (setExtras) the test
// gradients are the corrected ones and the product adds the k'(T) column term: non-symmetric, for GMRES.
class MatrixFreeJacobian : public op_t {
 public:
  MatrixFreeJacobian(const LocalDiscretization& d, MatrixFreeGradients kind)
      : owned_(d.ownedNodeMap), overlap_(d.overlapNodeMap), importer_(d.nodeImporter), xOv_(d.overlapNodeMap, 1),
        yOv_(d.overlapNodeMap, 2), y_(d.ownedNodeMap, 2), shift_(d.ownedNodeMap, 1),
        inverseDiagonal_(Teuchos::rcp(new Diagonal(d.ownedNodeMap))),
        compressed_(kind != MatrixFreeGradients::Double) {}
  bool sameMaps(const LocalDiscretization& d) const {
    return owned_.get() == d.ownedNodeMap.get() && overlap_.get() == d.overlapNodeMap.get() &&
           importer_.get() == d.nodeImporter.get();
  }
  // The connectivity of this step (its gradients are copied in fixed point, if compressed). The copy is remade
  // only when the shape functions changed (another connectivity or a rebuild of it): the correction's xi, which
  // the copy's corrected gradients hold, is computed once per connectivity too.
  void setConnectivity(const MeshfreeConnectivity& c) {
    G_ = c.gradient().data();
    if (c_ == &c && generation_ == c.generation()) return;
    c_ = &c;
    generation_ = c.generation();
    copyPending_ = compressed_;  // made by the next update()
  }
  std::size_t copyBytes() const { return compressed_ ? copy_.bytes() : 0; }
  // The integration correction and/or the k'(T) term: the non-symmetric kernels (on the compressed copy, with its
  // corrected test gradients and, for the k'(T) term, its single-precision shape functions; or on the double
  // gradients). Call before update().
  void setExtras(const JacobianExtras& ex) {
    ex_ = ex;
    general_ = ex.sigma || (ex.xi && ex.xibar);
  }
  // w: V_p k_p per point; capacity: C_a / dt per overlap node (this rank's points only); dheat: dQ/dT per owned
  // node; fixedT: prescribed temperature per overlap node (NaN = free) or null.
  void update(const double* w, const double* capacity, const double* dheat, const double* fixedT) {
    w_ = w;
    fixedT_ = fixedT;
    const LO nl = static_cast<LO>(overlap_->getNodeNumElements()), no = static_cast<LO>(owned_->getNodeNumElements());
    {
      // Column 0: capacity, column 1: capacity + conduction diagonal, then summed into the owners.
      auto y = yOv_.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (LO a = 0; a < nl; ++a) y(a, 0) = y(a, 1) = capacity[a];
      double* d1 = y.data() + y.stride(1);
      const bool corrected = ex_.xi && ex_.xibar;
      if (compressed_ && (copyPending_ || (corrected && !copy_.hasCorrected()))) {
        CompressedGradients::Correction corr;
        corr.N = c_->shape().data();
        corr.xi = ex_.xi;
        corr.xibar = ex_.xibar;
        copy_.assign(c_->offsets().data(), c_->numPoints(), G_, c_->nodes().data(),
                     corrected ? &corr : nullptr, ex_.sigma ? c_->shape().data() : nullptr);
        copyPending_ = false;
      }
      if (compressed_ && ex_.sigma && !copy_.hasShape()) copy_.assignShape(c_->shape().data());
      if (general_ && compressed_)
        copy_.diagonalGeneral(w, ex_, d1);
      else if (general_)
        conductionDiagonalGeneral(c_->offsets().data(), c_->numPoints(), c_->nodes().data(), G_, w,
                                  ex_, d1);
      else if (compressed_)
        copy_.diagonal(w, d1);
      else
        conductionDiagonal(c_->offsets().data(), c_->numPoints(), c_->nodes().data(), G_, w, d1);
    }
    y_.putScalar(0.0);
    y_.doExport(yOv_, *importer_, Tpetra::ADD);
    auto y = y_.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto s = shift_.getLocalViewHost(Tpetra::Access::OverwriteAll);
    auto di = inverseDiagonal_->values().getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO a = 0; a < no; ++a) {
      const bool fixed = fixedT && !std::isnan(fixedT[a]);
      s(a, 0) = y(a, 0) - dheat[a];
      di(a, 0) = fixed ? 1.0 : 1.0 / (y(a, 1) - dheat[a]);
    }
  }
  Teuchos::RCP<const op_t> inverseDiagonal() const { return inverseDiagonal_; }
  Teuchos::RCP<const map_t> getDomainMap() const override { return owned_; }
  Teuchos::RCP<const map_t> getRangeMap() const override { return owned_; }
  // Y = alpha J X + beta Y.
  void apply(const mv_t& X, mv_t& Y, Teuchos::ETransp = Teuchos::NO_TRANS, SC alpha = 1, SC beta = 0) const override {
    const LO nl = static_cast<LO>(overlap_->getNodeNumElements()), no = static_cast<LO>(owned_->getNodeNumElements());
    const auto isFixed = [&](LO a) { return fixedT_ && !std::isnan(fixedT_[a]); };
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t j = 0; j < X.getNumVectors(); ++j) {
      auto Xj = X.getVector(j);
      auto Yj = Y.getVectorNonConst(j);
      xOv_.doImport(*Xj, *importer_, Tpetra::INSERT);
      {
        auto x = xOv_.getLocalViewHost(Tpetra::Access::ReadWrite);
        auto y = yOv_.getLocalViewHost(Tpetra::Access::OverwriteAll);
        for (LO a = 0; a < nl; ++a) {
          if (isFixed(a)) x(a, 0) = 0.0;  // no column entries for prescribed nodes
          y(a, 0) = 0.0;
        }
        if (general_ && compressed_)
          copy_.applyGeneral(w_, ex_, x.data(), y.data());
        else if (general_)
          conductionApplyGeneral(c_->offsets().data(), c_->numPoints(), c_->nodes().data(), G_, w_,
                                 ex_, x.data(), y.data());
        else if (compressed_)
          copy_.apply(w_, x.data(), y.data());
        else
          conductionApply(c_->offsets().data(), c_->numPoints(), c_->nodes().data(), G_, w_,
                          x.data(), y.data());
      }
      auto k = y_.getVectorNonConst(0);
      k->putScalar(0.0);
      k->doExport(*yOv_.getVector(0), *importer_, Tpetra::ADD);
      auto kv = k->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto xv = Xj->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto sv = shift_.getLocalViewHost(Tpetra::Access::ReadOnly);
      auto yv = Yj->getLocalViewHost(Tpetra::Access::ReadWrite);
      for (LO a = 0; a < no; ++a) {
        const double jx = isFixed(a) ? xv(a, 0) : kv(a, 0) + sv(a, 0) * xv(a, 0);
        yv(a, 0) = beta == 0.0 ? alpha * jx : alpha * jx + beta * yv(a, 0);
      }
    }
    applySeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // Wall time spent in apply() since the last call (s).
  double takeApplySeconds() {
    const double t = applySeconds_;
    applySeconds_ = 0;
    return t;
  }

 private:
  // Y = alpha D^-1 X + beta Y.
  class Diagonal : public op_t {
   public:
    explicit Diagonal(const Teuchos::RCP<const map_t>& m) : map_(m), d_(m, 1) {}
    mv_t& values() { return d_; }
    Teuchos::RCP<const map_t> getDomainMap() const override { return map_; }
    Teuchos::RCP<const map_t> getRangeMap() const override { return map_; }
    void apply(const mv_t& X, mv_t& Y, Teuchos::ETransp = Teuchos::NO_TRANS, SC alpha = 1, SC beta = 0) const override {
      Y.elementWiseMultiply(alpha, *d_.getVector(0), X, beta);
    }

   private:
    Teuchos::RCP<const map_t> map_;
    mv_t d_;
  };
  Teuchos::RCP<const map_t> owned_, overlap_;
  Teuchos::RCP<const import_t> importer_;
  mutable mv_t xOv_, yOv_, y_;
  mv_t shift_;
  Teuchos::RCP<Diagonal> inverseDiagonal_;
  bool compressed_;  // reads the copy copy_, not the connectivity's double gradients
  bool copyPending_ = false;
  bool general_ = false;  // non-symmetric kernels with ex_
  std::uint64_t generation_ = 0;  // of the connectivity c_ whose copy copy_ holds
  JacobianExtras ex_;
  mutable double applySeconds_ = 0;
  CompressedGradients copy_;  // kept between steps: fresh memory is first touched page by page, which is slow
  const MeshfreeConnectivity* c_ = nullptr;
  const double* G_ = nullptr;  // the gradients the products read
  const double* w_ = nullptr;
  const double* fixedT_ = nullptr;
};

ParameterSchema ThermalSolver::schema() {
  ParameterSchema s("The implicit thermal step (backward Euler or BDF2, Newton, Belos). Present = heat conduction on.");
  s.addDouble("Newton Tolerance", 1e-8, "Newton stops when the residual norm has dropped by this factor (relative to "
                                        "the first residual of the step) or the update is below it times the temperature scale.", "-")
      .positive().lessThan(1);
  s.addInt("Maximum Newton Iterations", 25, "Newton iterations per step before the step counts as failed.").positive();
  s.addString("Time Integrator", "Backward Euler",
              "'Backward Euler' (first order; conserves the lumped enthalpy exactly: each step's enthalpy change is "
              "dt times the heat input at the end of the step) or 'BDF2' (second order, variable step; the first "
              "step and the first after a rejected one are backward Euler; energy is conserved to second order).")
      .oneOf({"Backward Euler", "BDF2"});
  s.addBool("Enthalpy Update", true,
            "Apply each Newton update to the nodal enthalpy rather than to the temperature (Nedjar 2002): the new "
            "temperature of node a solves H_a(T) = H_a(T_k) + C_a(T_k) dT_a, with H_a the node's lumped enthalpy "
            "and C_a its derivative. An update that crosses the latent-heat peak then stops inside it instead of "
            "overshooting. The converged solution is the same; melting and solidifying take fewer Newton "
            "iterations (docs/thermal.md).");
  s.addString("Integration Correction", "Variationally Consistent",
              "Makes the one-point quadrature at the material points satisfy the discrete divergence theorem "
              "sum_p V_p grad N_a(x_p) = b_a (b_a the node's outward area vector), which makes the scheme exact for "
              "linear temperatures and restores second-order convergence at boundaries (after Chen, Hillman & "
              "Rueter 2013; docs/thermal.md). Energy stays exactly conserved with either choice. 'Variationally "
              "Consistent' (the default): the test-function gradients are corrected (Petrov-Galerkin), once per "
              "connectivity; the Jacobian is non-symmetric (GMRES) and needs 'Operator' 'Matrix-Free'. 'None': the "
              "plain one-point quadrature (symmetric: CG for a constant conductivity, also 'Operator' 'Assembled').")
      .oneOf({"Variationally Consistent", "None"});
  s.addDouble("Integration Correction Tolerance", 1e-4,
              "Relative residual at which the correction's CG stops. The linear patch test then holds to about this "
              "times the uncorrected error (case h: 3e-6 of the rise at 1e-4, 2e-8 at 1e-6, 1e-12 at 1e-12); the "
              "accuracy of smooth solutions is the same from 1e-2 on (case a), and every value conserves energy "
              "exactly. Smaller values cost more CG iterations once per connectivity.", "-")
      .positive().lessThan(1);
  s.addString("Integration Correction Preconditioner", "Two-Level",
              "The preconditioner of the correction's CG: 'Two-Level' (Jacobi plus a coarse level of piecewise "
              "constants on aggregates of about 4 x 4 x 4 node spacings, at most 8,000, factored on every rank; the "
              "iteration count then no longer grows with L/h; docs/thermal.md) or 'Jacobi' alone.")
      .oneOf({"Two-Level", "Jacobi"});
  s.addBool("Conductivity Derivative", true,
            "Newton's Jacobian includes the term of dk/dT (the conduction flux's change with the temperature): full "
            "Newton, quadratic convergence where k depends on T. It makes the Jacobian non-symmetric (GMRES); the "
            "assembled operator ('Operator' 'Assembled') leaves it out. false: the term is left out (a quasi-Newton iteration converging to the same "
            "solution). For a constant conductivity the term is zero and the setting changes nothing.");
  auto ls = std::make_shared<ParameterSchema>("The linear solver of each Newton iteration.");
  ls->addString("Solver Type", "Automatic",
                "A Belos solver name: 'CG' (for a symmetric Jacobian: 'Integration Correction' 'None' and no k'(T) "
                "term), 'GMRES', 'BICGSTAB', 'MINRES', ... (any name Belos' SolverFactory knows), or 'Automatic': CG "
                "when the Jacobian is symmetric, GMRES otherwise.").nonEmpty();
  ls->addString("Operator", "Automatic",
                "How the Jacobian reaches Belos. 'Matrix-Free': applied through the material points' supports (no "
                "pattern, no matrix), preconditioned by its diagonal (Jacobi); 'Assembled': assembled into a Tpetra "
                "matrix (the pattern is rebuilt when the connectivity changes) for an Ifpack2 preconditioner; "
                "'Automatic': Matrix-Free unless 'Preconditioner Type' names an Ifpack2 preconditioner other than "
                "'DIAGONAL'. At gamma = 1.8 the matrix-free step measured 2 to 7 times cheaper (docs/thermal.md, "
                "Benchmark).")
      .oneOf({"Automatic", "Matrix-Free", "Assembled"});
  ls->addString("Preconditioner Type",
                "With the assembled Jacobian, an Ifpack2 preconditioner (default 'RELAXATION', symmetric Gauss-Seidel); "
                "with the matrix-free one, 'DIAGONAL' (Jacobi, the default) only.")
      .oneOf({"RELAXATION", "RILUK", "ILUT", "CHEBYSHEV", "DIAGONAL", "SCHWARZ"});
  ls->addString("Matrix-Free Gradients", "Compressed",
                "What the matrix-free operator reads inside the Krylov solver (the residual and Newton's convergence "
                "test are in double either way, so the result meets the same Newton tolerance). 'Compressed' (the "
                "default, the fastest measured): the three gradient components in 32-bit fixed point with 16-bit "
                "block-local node indices, 14 bytes per support entry (26 with the integration correction's test "
                "gradients), exact to 2^-31 of each point's largest; made when the shape functions change. "
                "'Double': the connectivity's own gradients, 28 bytes per entry, no copy.")
      .oneOf({"Compressed", "Double"});
  ls->addPassThroughSublist("Solver Parameters",
                            "passed to the Belos solver (e.g. \"Convergence Tolerance\", \"Maximum Iterations\"). "
                            "Without \"Convergence Tolerance\", each Newton iteration solves to the relative "
                            "tolerance 0.1 Newton Tolerance |R_0| / |R| (|R_0| the step's first residual, |R| the "
                            "current one), within [1e-10, 0.1]: just what the Newton test needs. A name the Belos solver does "
                            "not know (for 'Automatic', neither CG nor GMRES) is an error before the run.");
  ls->addPassThroughSublist("Preconditioner Parameters",
                            "passed to Ifpack2 (e.g. \"relaxation: sweeps\" = 2), with the assembled operator only. They "
                            "are set on a trial preconditioner before the run: what Ifpack2 rejects, and a name RELAXATION, "
                            "RILUK, ILUT or CHEBYSHEV does not read, or a top-level name SCHWARZ does not know, is an error "
                            "then (the parameters of SCHWARZ's inner solver are not checked).");
  s.addSublist("Linear Solver", ls);
  return s;
}

ThermalSolver::ThermalSolver(const Teuchos::ParameterList& p)
    : tolerance_(p.get<double>("Newton Tolerance")),
      maxIterations_(p.get<int>("Maximum Newton Iterations")),
      integrator_(p.get<std::string>("Time Integrator")),
      enthalpyUpdate_(p.get<bool>("Enthalpy Update")) {
  // A benchmark hook (bench/run_thermal_bench.sh): one line per step on stderr with the matrix size and times.
  const char* rep = std::getenv("HOTM_THERMAL_REPORT");
  report_ = rep && *rep && std::string(rep) != "0";
  const Teuchos::ParameterList& ls = p.sublist("Linear Solver");
  solverType_ = ls.get<std::string>("Solver Type");
  correction_ = p.get<std::string>("Integration Correction") == "Variationally Consistent";
  correctionTolerance_ = p.get<double>("Integration Correction Tolerance");
  correctionTwoLevel_ = p.get<std::string>("Integration Correction Preconditioner") == "Two-Level";
  conductivityDerivative_ = p.get<bool>("Conductivity Derivative");
  const std::string op = ls.get<std::string>("Operator");
  precType_ = ls.isParameter("Preconditioner Type") ? ls.get<std::string>("Preconditioner Type") : std::string();
  matrixFree_ = op == "Matrix-Free" || (op == "Automatic" && (precType_.empty() || precType_ == "DIAGONAL"));
  if (precType_.empty()) precType_ = matrixFree_ ? "DIAGONAL" : "RELAXATION";
  const std::string grad = ls.get<std::string>("Matrix-Free Gradients");
  gradients_ = grad == "Compressed" ? MatrixFreeGradients::Compressed : MatrixFreeGradients::Double;
  if (matrixFree_ && precType_ != "DIAGONAL")
    throw std::invalid_argument("'Operator' 'Matrix-Free' has no matrix for the Ifpack2 preconditioner '" + precType_ +
                                "'; set 'Preconditioner Type' to 'DIAGONAL' (Jacobi), or use 'Operator' 'Assembled'");
  if (!matrixFree_ && correction_)
    throw std::invalid_argument("'Integration Correction' 'Variationally Consistent' needs 'Operator' 'Matrix-Free' "
                                "(the assembled Jacobian is symmetric only); set 'Integration Correction' to 'None' to use "
                                "the Ifpack2 preconditioner '" + precType_ + "'");
  if (!matrixFree_) conductivityDerivative_ = false;  // the assembled Jacobian has no k'(T) term (documented)
  const bool symmetric = !correction_ && !conductivityDerivative_;
  if (solverType_ == "Automatic") automaticSolver_ = true;
  else if (!symmetric && needsSymmetricOperator(solverType_))
    throw std::invalid_argument("'Solver Type' '" + solverType_ + "' needs a symmetric Jacobian, and this one is not (" +
                                std::string(correction_ ? "'Integration Correction' 'Variationally Consistent'" : "") +
                                (correction_ && conductivityDerivative_ ? " and " : "") +
                                (conductivityDerivative_ ? "'Conductivity Derivative' true" : "") +
                                "); use 'GMRES' (or 'Automatic'), or turn those off");
  if (ls.isSublist("Solver Parameters")) solverParams_ = ls.sublist("Solver Parameters");
  if (ls.isSublist("Preconditioner Parameters")) precParams_ = ls.sublist("Preconditioner Parameters");
  adaptiveTolerance_ = !solverParams_.isParameter("Convergence Tolerance");
  if (adaptiveTolerance_) solverParams_.set("Convergence Tolerance", 1e-10);
  if (!solverParams_.isParameter("Maximum Iterations")) solverParams_.set("Maximum Iterations", 2000);
  if (precType_ == "RELAXATION" && !precParams_.isParameter("relaxation: type"))
    precParams_.set("relaxation: type", std::string("Symmetric Gauss-Seidel"));
  validatePassThrough(ls);
  Belos::SolverFactory<SC, mv_t, op_t> factory;
  if (!automaticSolver_ && !factory.isSupported(solverType_)) {
    std::string names;
    std::vector<std::string> known;
    for (const auto& n : factory.supportedSolverNames())
      if (std::find(known.begin(), known.end(), n) == known.end()) known.push_back(n);
    for (const auto& n : known) names += (names.empty() ? "'" : ", '") + n + "'";
    throw std::invalid_argument("'Solver Type' '" + solverType_ + "' is not a Belos solver; Belos knows " + names);
  }
}

// The pass-through sublists are checked here, before the run: Belos ignores names it does not know and Ifpack2
// rejects them only when the preconditioner is first built (in the first step).
void ThermalSolver::validatePassThrough(const Teuchos::ParameterList& ls) const {
  const auto firstLines = [](const std::string& what) {  // Teuchos' messages carry a long list dump
    std::string out;
    std::size_t start = 0;
    for (int line = 0; line < 4 && start < what.size(); ++line) {
      std::size_t end = what.find('\n', start);
      if (end == std::string::npos) end = what.size();
      const std::string l = what.substr(start, end - start);
      if (!l.empty() && l.find_first_not_of(" \t") != std::string::npos) out += (out.empty() ? "" : " ") + l;
      start = end + 1;
    }
    return out;
  };
  if (ls.isSublist("Solver Parameters")) {
    Belos::SolverFactory<SC, mv_t, op_t> factory;
    std::vector<std::string> types;
    if (automaticSolver_) types = {"CG", "GMRES"};
    else if (factory.isSupported(solverType_)) types = {solverType_};
    std::vector<Teuchos::RCP<const Teuchos::ParameterList>> valid;
    for (const auto& t : types) valid.push_back(factory.create(t, Teuchos::null)->getValidParameters());
    const Teuchos::ParameterList& user = ls.sublist("Solver Parameters");
    for (auto it = user.begin(); it != user.end(); ++it) {
      const std::string& name = user.name(it);
      bool known = valid.empty();
      for (const auto& v : valid) known = known || v->isParameter(name);
      if (known) continue;
      std::vector<std::string> names;
      for (const auto& v : valid)
        for (auto vt = v->begin(); vt != v->end(); ++vt)
          if (std::find(names.begin(), names.end(), v->name(vt)) == names.end()) names.push_back(v->name(vt));
      std::string allowed;
      for (const auto& n : names) allowed += (allowed.empty() ? "'" : ", '") + n + "'";
      const std::string hint = closestMatch(name, names);
      throw std::invalid_argument("'Solver Parameters' has '" + name + "'" +
                                  (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + ", which the Belos solver " +
                                  (automaticSolver_ ? std::string("(CG or GMRES, 'Solver Type' 'Automatic')")
                                                    : "'" + solverType_ + "'") +
                                  " does not know; it knows " + allowed);
    }
  }
  if (!ls.isSublist("Preconditioner Parameters")) return;
  if (matrixFree_)
    throw std::invalid_argument("'Preconditioner Parameters' is given, but the matrix-free operator's preconditioner "
                                "(Jacobi, 'Preconditioner Type' 'DIAGONAL') takes none; remove the list, or use "
                                "'Operator' 'Assembled' with an Ifpack2 preconditioner");
  // Ifpack2 checks its parameters when they are set: set them on a preconditioner of a 1 x 1 matrix.
  auto comm = Teuchos::rcp(new Teuchos::SerialComm<int>());
  auto map = Teuchos::rcp(new map_t(1, 0, comm));
  auto A = Teuchos::rcp(new crs_t(map, 1));
  const GO row = 0;
  const SC one = 1.0;
  A->insertGlobalValues(row, 1, &one, &row);
  A->fillComplete();
  Teuchos::ParameterList pp = precParams_;
  auto prec = Ifpack2::Factory::create<crs_t>(precType_, Teuchos::RCP<const crs_t>(A));
  try {
    prec->setParameters(pp);
  } catch (const std::exception& e) {
    // Name the closest valid parameter where the preconditioner lists them (Relaxation, Chebyshev, ...).
    std::string hint;
    Teuchos::ParameterList defaults;
    try {
      auto fresh = Ifpack2::Factory::create<crs_t>(precType_, Teuchos::RCP<const crs_t>(A));
      fresh->setParameters(defaults);  // writes its defaults back where it does
    } catch (const std::exception&) {
    }
    std::vector<std::string> names;
    for (auto it = defaults.begin(); it != defaults.end(); ++it) names.push_back(defaults.name(it));
    const Teuchos::ParameterList& user = ls.sublist("Preconditioner Parameters");
    for (auto it = user.begin(); it != user.end() && hint.empty(); ++it)
      if (!defaults.isParameter(user.name(it))) {
        const std::string h = closestMatch(user.name(it), names);
        if (!h.empty()) hint = " (for '" + user.name(it) + "', did you mean '" + h + "'?)";
      }
    throw std::invalid_argument("'Preconditioner Parameters' were rejected by the Ifpack2 preconditioner '" + precType_ +
                                "'" + hint + ": " + firstLines(e.what()));
  }
  const Teuchos::ParameterList& user = ls.sublist("Preconditioner Parameters");
  // SCHWARZ (13.2) validates nothing and reads its parameters later, at initialize(). Its top-level names are those
  // of its getValidParameters() and the inner solver's name and sublist, which that list leaves out; the inner
  // solver's own parameters are not checked.
  if (precType_ == "SCHWARZ") {
    std::vector<std::string> names = {"schwarz: inner preconditioner name", "schwarz: inner preconditioner parameters",
                                      "inner preconditioner name", "inner preconditioner parameters",
                                      "schwarz: subdomain solver name", "schwarz: subdomain solver parameters",
                                      "subdomain solver name", "subdomain solver parameters"};
    using schwarz_t = Ifpack2::AdditiveSchwarz<Tpetra::RowMatrix<SC, LO, GO, NT>>;
    if (const auto* as = dynamic_cast<const schwarz_t*>(prec.get())) {
      const auto valid = as->getValidParameters();
      for (auto it = valid->begin(); it != valid->end(); ++it) names.push_back(valid->name(it));
    }
    for (auto it = user.begin(); it != user.end(); ++it) {
      const std::string& name = user.name(it);
      if (std::find(names.begin(), names.end(), name) != names.end()) continue;
      const std::string h = closestMatch(name, names);
      throw std::invalid_argument("'Preconditioner Parameters' has '" + name + "', which the Ifpack2 preconditioner "
                                  "'SCHWARZ' does not know" + (h.empty() ? std::string() : " (did you mean '" + h + "'?)") +
                                  "; Ifpack2's documentation lists its parameters");
    }
    return;
  }
  // RILUK, ILUT and CHEBYSHEV (Debian's 13.2) do not validate, but they read the names they know while setting
  // them, which Teuchos marks as used: a name they did not read is one they do not know.
  if (precType_ != "RILUK" && precType_ != "ILUT" && precType_ != "CHEBYSHEV") return;
  for (auto it = user.begin(); it != user.end(); ++it) {
    const std::string& name = user.name(it);
    if (pp.isSublist(name) || !pp.isParameter(name) || pp.getEntry(name).isUsed()) continue;
    throw std::invalid_argument("'Preconditioner Parameters' has '" + name + "', which the Ifpack2 preconditioner '" +
                                precType_ + "' does not read (a misspelt name?); Ifpack2's documentation lists its "
                                "parameters");
  }
}

ThermalSolver::~ThermalSolver() = default;

void ThermalSolver::registerRestart(NodalFields& fields, RestartState& state, const LocalDiscretization& d,
                                    const MeshfreeConnectivity& c) {
  state.addDouble("thermal_previous_dt", &previousDt_);
  const std::size_t no = static_cast<std::size_t>(d.numOwnedNodes);
  fields.addState({"thermal_previous_temperature", 1,
                   [this, no](std::vector<double>& out) {
                     out.assign(no, 0.0);
                     if (previous_.is_null()) return;
                     auto v = previous_->getLocalViewHost(Tpetra::Access::ReadOnly);
                     for (std::size_t i = 0; i < no; ++i) out[i] = v(i, 0);
                   },
                   [this, &d, no](const std::vector<double>& in) {
                     previous_ = Teuchos::rcp(new mv_t(d.ownedNodeMap, 1));
                     auto v = previous_->getLocalViewHost(Tpetra::Access::OverwriteAll);
                     for (std::size_t i = 0; i < no; ++i) v(i, 0) = in[i];
                   }});
  state.addText("thermal_correction_current",
                [this, &d, &c] { return vci_ && vciGeneration_ == c.generation() && vciDisc_ == &d ? "1" : "0"; },
                [this](const std::string& s) { vciCurrentLoaded_ = s == "1"; });
  for (int k = 0; k < 2; ++k)
    fields.addState({k == 0 ? "thermal_correction_warm_start_before" : "thermal_correction_warm_start_after", 3,
                     [this, k, no](std::vector<double>& out) {
                       const std::vector<double>* src = k == 0 ? &vciWarmIn_ : (vci_ ? &vci_->warmStart().x : nullptr);
                       if (src && src->size() == 3 * no) out = *src;
                       else out.assign(3 * no, 0.0);
                     },
                     [this, k](const std::vector<double>& in) { vciWarmLoaded_[k] = in; }});
}

void ThermalSolver::finishRestart(const LocalDiscretization& d, const MeshfreeConnectivity& c) {
  if (!correction_ || vciWarmLoaded_[1].empty()) return;
  if (!vci_) vci_ = std::make_unique<IntegrationCorrection>(correctionTolerance_, 5000, correctionTwoLevel_);
  WarmStart& w = vci_->warmStart();
  w.gid.assign(d.nodeGid.begin(), d.nodeGid.begin() + d.numOwnedNodes);
  if (vciCurrentLoaded_) {
    // The correction the interrupted run held, solved again from the same start on the same connectivity.
    w.x = vciWarmLoaded_[0];
    vciWarmIn_ = w.x;
    vci_->compute(d, c);
    vciGeneration_ = c.generation();
    vciDisc_ = &d;
  } else {
    w.x = vciWarmLoaded_[1];  // what the next solve starts from
    vciGeneration_ = 0;
  }
}

void ThermalSolver::accept(const mv_t& Tn, double dt) {
  if (integrator_ != "BDF2") return;
  if (previous_.is_null() || !previous_->getMap()->isSameAs(*Tn.getMap()))
    previous_ = Teuchos::rcp(new mv_t(Tn.getMap(), 1));
  previous_->assign(Tn);
  previousDt_ = dt;
}

// The pattern: row a couples to every node of every support that holds a. Cost and memory matter here: at
// gamma = 1.8 a node lies in ~500 supports of ~90 nodes, so a row is the union of ~45,000 support entries into
// ~650 columns. Tpetra's own insertion (insertLocalIndices, and FECrsGraph's export of the ghost rows) searches
// every row for duplicates (linearly up to 400 entries, through a hash map beyond), which cost more than
// everything else together; here the CSR arrays are built directly and handed to a fill-complete CrsGraph, and
// the ghost rows travel to their owners by point-to-point messages whose layout is fixed per pattern.
void ThermalSolver::buildPattern(const LocalDiscretization& d, const MeshfreeConnectivity& c) {
  const LO nl = d.numOverlapNodes(), no = d.numOwnedNodes;
  const std::size_t np = c.numPoints();
  const auto& off = c.offsets();
  const auto& nodes = c.nodes();
  const std::vector<GO>& gid = d.nodeGid;
  const auto comm = d.ownedNodeMap->getComm();
  comm_ = comm;
  // Node -> (point, slot) transpose, points in increasing order (the order of every sum over a row).
  rowStart_.assign(static_cast<std::size_t>(nl) + 1, 0);
  for (LO n : nodes) ++rowStart_[static_cast<std::size_t>(n) + 1];
  for (LO i = 0; i < nl; ++i) rowStart_[i + 1] += rowStart_[i];
  reserveHuge(rowPoint_, nodes.size());
  reserveHuge(rowSlot_, nodes.size());
  rowPoint_.resize(nodes.size());
  rowSlot_.resize(nodes.size());
  {
    std::vector<std::int64_t> fill(rowStart_.begin(), rowStart_.end() - 1);
    for (std::size_t p = 0; p < np; ++p) {
      if (off[p + 1] - off[p] > 65535) throw std::runtime_error("ThermalSolver: a support of more than 65535 nodes");
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
        const std::int64_t k = fill[static_cast<std::size_t>(nodes[e])]++;
        rowPoint_[k] = static_cast<LO>(p);
        rowSlot_[k] = static_cast<std::uint16_t>(e - off[p]);
      }
    }
  }
  // Each point's support as (word, bits) pairs over the overlap-local node numbering, 64 nodes a word. Nodes
  // close in space are close in the numbering (Z-order), so a support of ~90 nodes fills ~15-25 words, and a
  // row, the union of ~500 supports, is the OR of ~10,000 words instead of ~45,000 node entries. The words
  // touched, sorted, give the row sorted.
  maskStart_.assign(np + 1, 0);
  maskWord_.clear();
  maskBits_.clear();
  reserveHuge(maskWord_, nodes.size() / 2);
  reserveHuge(maskBits_, nodes.size() / 2);
  for (std::size_t p = 0; p < np; ++p) {
    const std::size_t first = maskWord_.size();
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const LO w = nodes[e] >> 6;
      const std::uint64_t bit = std::uint64_t(1) << (nodes[e] & 63);
      std::size_t q = maskWord_.size();
      while (q > first && maskWord_[q - 1] != w) --q;  // from the back: consecutive nodes mostly share a word
      if (q == first) {
        maskWord_.push_back(w);
        maskBits_.push_back(bit);
      } else {
        maskBits_[q - 1] |= bit;
      }
    }
    maskStart_[p + 1] = maskWord_.size();
  }
  // Full local rows, sorted by local index; a row without points keeps its diagonal (no empty rows).
  fullStart_.assign(static_cast<std::size_t>(nl) + 1, 0);
  fullCol_.clear();
  reserveHuge(fullCol_, 2 * nodes.size());  // virtual until touched; rows hold ~1.2 entries per support entry
  {
    std::vector<std::uint64_t> bits((static_cast<std::size_t>(nl) + 63) / 64, 0);
    std::vector<LO> words;
    const std::size_t* startP = maskStart_.data();
    const LO* wordP = maskWord_.data();
    const std::uint64_t* bitsP = maskBits_.data();
    const LO* pointP = rowPoint_.data();
    std::uint64_t* rowBits = bits.data();
    for (LO a = 0; a < nl; ++a) {
      words.clear();
      for (std::int64_t k = rowStart_[a]; k < rowStart_[a + 1]; ++k) {
        const LO p = pointP[k];
        for (std::size_t q = startP[p]; q < startP[p + 1]; ++q) {
          std::uint64_t& x = rowBits[wordP[q]];
          if (!x) words.push_back(wordP[q]);
          x |= bitsP[q];
        }
      }
      if (words.empty()) {
        words.push_back(a >> 6);
        rowBits[a >> 6] = std::uint64_t(1) << (a & 63);
      }
      std::sort(words.begin(), words.end());
      for (LO wi : words) {
        std::uint64_t x = rowBits[wi];
        rowBits[wi] = 0;
        for (; x; x &= x - 1) fullCol_.push_back(wi * 64 + __builtin_ctzll(x));
      }
      fullStart_[a + 1] = static_cast<std::int64_t>(fullCol_.size());
    }
  }
  // Ghost rows -> owners: their columns (global ids) tell each owner which couplings other ranks add to its
  // rows, some of them to nodes outside its overlap map ("extra" columns, numbered nl, nl + 1, ... in the
  // column map).
  sendRanks_.clear();
  recvRanks_.clear();
  sendRows_.clear();
  recvPos_.clear();
  std::vector<std::vector<LO>> addCols(static_cast<std::size_t>(no));  // per owned row: remote-only columns
  std::vector<GO> extras;
  std::vector<std::vector<GO>> received;      // per receive rank: (row gid, count, column gids...)*
  std::vector<std::vector<LO>> receivedCols;  // the same columns in the column map
  if (comm->getSize() > 1) {
    Teuchos::Array<int> owner(nl - no);
    d.ownedNodeMap->getRemoteIndexList(Teuchos::ArrayView<const GO>(gid.data() + no, nl - no), owner());
    for (LO g = no; g < nl; ++g) {
      const int r = owner[g - no];
      auto it = std::find(sendRanks_.begin(), sendRanks_.end(), r);
      if (it == sendRanks_.end()) {
        sendRanks_.push_back(r);
        sendRows_.emplace_back();
        it = sendRanks_.end() - 1;
      }
      sendRows_[it - sendRanks_.begin()].push_back(g);
    }
    for (int r : d.nodeImporter->getExportPIDs())
      if (std::find(recvRanks_.begin(), recvRanks_.end(), r) == recvRanks_.end()) recvRanks_.push_back(r);
    std::vector<Teuchos::ArrayRCP<GO>> sendBuf(sendRanks_.size());
    for (std::size_t i = 0; i < sendRanks_.size(); ++i) {
      std::vector<GO> msg;
      for (LO g : sendRows_[i]) {
        msg.push_back(gid[g]);
        msg.push_back(fullStart_[g + 1] - fullStart_[g]);
        for (std::int64_t j = fullStart_[g]; j < fullStart_[g + 1]; ++j) msg.push_back(gid[fullCol_[j]]);
      }
      sendBuf[i] = Teuchos::arcp<GO>(static_cast<Teuchos::ArrayRCP<GO>::size_type>(msg.size()));
      std::copy(msg.begin(), msg.end(), sendBuf[i].begin());
    }
    // Sizes first, then the rows.
    std::vector<Teuchos::ArrayRCP<GO>> sizeIn(recvRanks_.size()), sizeOut(sendRanks_.size());
    std::vector<Teuchos::RCP<Teuchos::CommRequest<int>>> req;
    for (std::size_t i = 0; i < recvRanks_.size(); ++i) {
      sizeIn[i] = Teuchos::arcp<GO>(1);
      req.push_back(Teuchos::ireceive<int, GO>(sizeIn[i], recvRanks_[i], kTagSizes, *comm));
    }
    for (std::size_t i = 0; i < sendRanks_.size(); ++i) {
      sizeOut[i] = Teuchos::arcp<GO>(1);
      sizeOut[i][0] = sendBuf[i].size();
      req.push_back(Teuchos::isend<int, GO>(sizeOut[i].getConst(), sendRanks_[i], kTagSizes, *comm));
    }
    Teuchos::waitAll(*comm, Teuchos::arrayViewFromVector(req));
    req.clear();
    std::vector<Teuchos::ArrayRCP<GO>> recvBuf(recvRanks_.size());
    for (std::size_t i = 0; i < recvRanks_.size(); ++i) {
      recvBuf[i] = Teuchos::arcp<GO>(sizeIn[i][0]);
      req.push_back(Teuchos::ireceive<int, GO>(recvBuf[i], recvRanks_[i], kTagPattern, *comm));
    }
    for (std::size_t i = 0; i < sendRanks_.size(); ++i)
      req.push_back(Teuchos::isend<int, GO>(sendBuf[i].getConst(), sendRanks_[i], kTagPattern, *comm));
    Teuchos::waitAll(*comm, Teuchos::arrayViewFromVector(req));
    for (const auto& buf : recvBuf) received.emplace_back(buf.begin(), buf.end());
    // Columns in the column map: overlap-local, or an extra column.
    const auto invalid = Teuchos::OrdinalTraits<LO>::invalid();
    for (const auto& msg : received)
      for (std::size_t i = 0; i < msg.size(); i += 2 + msg[i + 1])
        for (GO j = 0; j < msg[i + 1]; ++j)
          if (d.overlapNodeMap->getLocalElement(msg[i + 2 + j]) == invalid) extras.push_back(msg[i + 2 + j]);
    std::sort(extras.begin(), extras.end());
    extras.erase(std::unique(extras.begin(), extras.end()), extras.end());
    for (const auto& msg : received) {
      receivedCols.emplace_back();
      for (std::size_t i = 0; i < msg.size(); i += 2 + msg[i + 1]) {
        const LO a = d.ownedNodeMap->getLocalElement(msg[i]);
        if (a == invalid) throw std::logic_error("ThermalSolver: a ghost row arrived at a rank that does not own it");
        for (GO j = 0; j < msg[i + 1]; ++j) {
          const GO cg = msg[i + 2 + j];
          LO lc = d.overlapNodeMap->getLocalElement(cg);
          if (lc == invalid) lc = nl + static_cast<LO>(std::lower_bound(extras.begin(), extras.end(), cg) - extras.begin());
          receivedCols.back().push_back(lc);
          addCols[a].push_back(lc);
        }
      }
    }
    // Keep the remote columns absent from the local row.
    std::vector<LO> only;
    for (LO a = 0; a < no; ++a) {
      auto& add = addCols[a];
      if (add.empty()) continue;
      std::sort(add.begin(), add.end());
      add.erase(std::unique(add.begin(), add.end()), add.end());
      only.clear();
      for (LO b : add) {
        if (!std::binary_search(fullCol_.begin() + fullStart_[a], fullCol_.begin() + fullStart_[a + 1], b)) only.push_back(b);
      }
      add.swap(only);
    }
  }
  // The final rows: owned rows = local row + remote-only columns, in matrix_'s CSR arrays;
  // ghost rows = ghostCols_. The entries only other ranks couple are flagged kExtra in mirror_.
  rowPtr_.assign(static_cast<std::size_t>(nl) + 1, 0);
  std::size_t maxRow = 0;
  for (LO a = 0; a < nl; ++a)
    rowPtr_[a + 1] = rowPtr_[a] + (fullStart_[a + 1] - fullStart_[a]) + (a < no ? static_cast<std::int64_t>(addCols[a].size()) : 0);
  ownedEntries_ = rowPtr_[no];
  for (LO a = 0; a < nl; ++a) maxRow = std::max(maxRow, static_cast<std::size_t>(rowPtr_[a + 1] - rowPtr_[a]));
  if (maxRow >= kExtra) throw std::runtime_error("ThermalSolver: a matrix row of more than 65533 entries");
  reserveHuge(mirror_, static_cast<std::size_t>(rowPtr_[nl]));
  mirror_.assign(static_cast<std::size_t>(rowPtr_[nl]), kNone);
  using graph_t = Tpetra::CrsGraph<LO, GO, NT>;
  using local_graph_t = typename graph_t::local_graph_device_type;
  typename local_graph_t::row_map_type::non_const_type ptr("thermal row pointers", static_cast<std::size_t>(no) + 1);
  typename local_graph_t::entries_type::non_const_type ind(Kokkos::view_alloc(Kokkos::WithoutInitializing, "thermal columns"),
                                                           static_cast<std::size_t>(ownedEntries_));
  adviseHuge(ind.data(), ind.size() * sizeof(LO));
  LO* ownedCols = ind.data();
  for (LO a = 0; a < no; ++a) {
    ptr(a + 1) = static_cast<std::size_t>(rowPtr_[a + 1]);
    const auto& add = addCols[a];
    if (add.empty()) {
      std::copy(fullCol_.begin() + fullStart_[a], fullCol_.begin() + fullStart_[a + 1], ownedCols + rowPtr_[a]);
      continue;
    }
    std::merge(fullCol_.begin() + fullStart_[a], fullCol_.begin() + fullStart_[a + 1], add.begin(), add.end(), ownedCols + rowPtr_[a]);
    for (std::int64_t j = rowPtr_[a]; j < rowPtr_[a + 1]; ++j)
      if (std::binary_search(add.begin(), add.end(), ownedCols[j])) mirror_[j] = kExtra;
  }
  ghostCols_.assign(fullCol_.begin() + fullStart_[no], fullCol_.begin() + fullStart_[nl]);
  std::vector<std::vector<LO>>().swap(addCols);
  const auto col = [&](std::int64_t j) { return j < ownedEntries_ ? ownedCols[j] : ghostCols_[j - ownedEntries_]; };
  // Where each received entry is added: its position in the owned row.
  for (std::size_t i = 0; i < received.size(); ++i) {
    recvPos_.emplace_back();
    const auto& msg = received[i];
    std::size_t k = 0;
    for (std::size_t m = 0; m < msg.size(); m += 2 + msg[m + 1]) {
      const LO a = d.ownedNodeMap->getLocalElement(msg[m]);
      const LO* b = ownedCols + rowPtr_[a];
      const LO* e = ownedCols + rowPtr_[a + 1];
      for (GO j = 0; j < msg[m + 1]; ++j, ++k)
        recvPos_.back().push_back(rowPtr_[a] + (std::lower_bound(b, e, receivedCols[i][k]) - b));
    }
  }
  // mirror_: visiting the rows b in increasing local index, each upper entry (b, a) (gid a > gid b, coupled by a
  // local point) is the next lower entry of row a (whose lower entries are sorted by local index too).
  {
    std::vector<std::int64_t> cursor(rowPtr_.begin(), rowPtr_.end() - 1);
    const auto localLower = [&](std::int64_t k, LO a) {
      const LO cb = col(k);
      return cb < nl && mirror_[k] != kExtra && gid[cb] < gid[a];
    };
    for (LO b = 0; b < nl; ++b)
      for (std::int64_t j = rowPtr_[b]; j < rowPtr_[b + 1]; ++j) {
        const LO a = col(j);
        if (a >= nl || a == b || mirror_[j] == kExtra || gid[a] < gid[b]) continue;
        std::int64_t k = cursor[a];
        while (k < rowPtr_[a + 1] && !localLower(k, a)) ++k;
        if (k == rowPtr_[a + 1] || col(k) != b) throw std::logic_error("ThermalSolver: the local pattern is not symmetric");
        mirror_[k] = static_cast<std::uint16_t>(j - rowPtr_[b]);
        cursor[a] = k + 1;
      }
  }
  diagonal_.resize(static_cast<std::size_t>(nl));
  for (LO a = 0; a < nl; ++a) {
    std::int64_t j = rowPtr_[a];
    while (col(j) != a) ++j;  // every row holds its diagonal
    diagonal_[a] = static_cast<int>(j - rowPtr_[a]);
  }
  ghostValues_.assign(static_cast<std::size_t>(rowPtr_[nl] - ownedEntries_), 0.0);
  // Column map: the overlap nodes, then the extra columns.
  std::vector<GO> colGids(gid.begin(), gid.end());
  colGids.insert(colGids.end(), extras.begin(), extras.end());
  const auto colMap = Teuchos::rcp(new map_t(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(),
                                             Teuchos::ArrayView<const GO>(colGids), 0, comm));
  auto graph = Teuchos::rcp(new graph_t(local_graph_t(ind, ptr), d.ownedNodeMap, colMap, d.ownedNodeMap, d.ownedNodeMap));
  typename crs_t::local_matrix_device_type::values_type values(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, "thermal values"), static_cast<std::size_t>(ownedEntries_));
  adviseHuge(values.data(), values.size() * sizeof(double));
  std::fill(values.data(), values.data() + values.size(), 0.0);
  matrix_ = Teuchos::null;  // the old matrix's memory first
  prec_ = Teuchos::null;
  matrix_ = Teuchos::rcp(new crs_t(graph, values));
  matrix_->fillComplete();
  overlapMap_ = d.overlapNodeMap;
  lastOffsets_ = off;
  reserveHuge(lastNodes_, nodes.size());
  lastNodes_ = nodes;
  GO local[3] = {static_cast<GO>(nodes.size()), 0, 0}, global[3] = {0, 0, 0};
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, 1, local, global);
  globalSupport_ = global[0];
  globalRows_ = static_cast<GO>(matrix_->getGlobalNumRows());
  globalEntries_ = static_cast<GO>(matrix_->getGlobalNumEntries());
}

// The Jacobian's values: conduction K_ab = sum_p w_p grad N_a(x_p) . grad N_b(x_p) (w_p = V_p k_p), each
// coupling computed once in the row of the smaller global id and copied into the other (every term and the
// order of the sum over p are those of a row-by-row assembly, so the matrix is the same to the bit); then the
// diagonal terms and the prescribed temperatures; then the ghost rows are added into their owners.
void ThermalSolver::assemble(const MeshfreeConnectivity& c, const double* w, const double* fixedT, LO no,
                             const std::function<void(LO, double&)>& addToDiagonal) {
  const LO nl = static_cast<LO>(diagonal_.size());
  const std::int64_t* off = c.offsets().data();
  const LO* nodes = c.nodes().data();
  const double* G = c.gradient().data();
  const LO* rowPoint = rowPoint_.data();
  const std::uint16_t* rowSlot = rowSlot_.data();
  auto lcl = matrix_->getLocalMatrixHost();
  double* ownedVals = lcl.values.data();
  const LO* ownedCols = lcl.graph.entries.data();
  const auto rowVals = [&](LO a) { return a < no ? ownedVals + rowPtr_[a] : ghostValues_.data() + (rowPtr_[a] - ownedEntries_); };
  const auto rowCols = [&](LO a) { return a < no ? ownedCols + rowPtr_[a] : ghostCols_.data() + (rowPtr_[a] - ownedEntries_); };
  const auto isFixed = [&](LO a) { return fixedT && a < nl && !std::isnan(fixedT[a]); };
  pos_.resize(static_cast<std::size_t>(nl));
  int* pos = pos_.data();
  // Upper part: for each point of row a, its support from a on (gid b >= gid a). pos maps a column to its offset
  // in the current row; only the row's own columns are read.
  for (LO a = 0; a < nl; ++a) {
    double* v = rowVals(a);
    const LO* cols = rowCols(a);
    const int nc = static_cast<int>(rowPtr_[a + 1] - rowPtr_[a]);
    std::fill(v, v + nc, 0.0);
    if (isFixed(a)) continue;
    for (int j = 0; j < nc; ++j)
      if (cols[j] < nl) pos[cols[j]] = j;
    const std::int64_t kEnd = rowStart_[a + 1];
    for (std::int64_t k = rowStart_[a]; k < kEnd; ++k) {
      if (k + kPrefetch < kEnd) {  // the next tails start in cold cache lines
        const std::int64_t en = off[rowPoint[k + kPrefetch]] + rowSlot[k + kPrefetch];
        __builtin_prefetch(G + 3 * en);
        __builtin_prefetch(nodes + en);
      }
      const LO p = rowPoint[k];
      const std::int64_t ea = off[p] + rowSlot[k], end = off[p + 1];
      const double ga0 = G[3 * ea], ga1 = G[3 * ea + 1], ga2 = G[3 * ea + 2], wp = w[p];
      for (std::int64_t e = ea; e < end; ++e) {
        const double* gb = G + 3 * e;
        v[pos[nodes[e]]] += wp * (ga0 * gb[0] + ga1 * gb[1] + ga2 * gb[2]);
      }
    }
  }
  // Lower part, diagonal terms, prescribed temperatures (identity row on the owner, no column entries).
  for (LO a = 0; a < nl; ++a) {
    double* v = rowVals(a);
    const LO* cols = rowCols(a);
    const std::uint16_t* mir = mirror_.data() + rowPtr_[a];
    const int nc = static_cast<int>(rowPtr_[a + 1] - rowPtr_[a]);
    if (isFixed(a)) {
      if (a < no) v[diagonal_[a]] = 1.0;
      continue;
    }
    for (int j = 0; j < nc; ++j)
      if (mir[j] < kExtra) v[j] = rowVals(cols[j])[mir[j]];
    addToDiagonal(a, v[diagonal_[a]]);
    if (fixedT)
      for (int j = 0; j < nc; ++j)
        if (isFixed(cols[j])) v[j] = 0.0;
  }
  // Ghost rows into their owners.
  if (sendRanks_.empty() && recvRanks_.empty()) return;
  std::vector<Teuchos::ArrayRCP<double>> in(recvRanks_.size()), out(sendRanks_.size());
  std::vector<Teuchos::RCP<Teuchos::CommRequest<int>>> req;
  for (std::size_t i = 0; i < recvRanks_.size(); ++i) {
    in[i] = Teuchos::arcp<double>(static_cast<Teuchos::ArrayRCP<double>::size_type>(recvPos_[i].size()));
    req.push_back(Teuchos::ireceive<int, double>(in[i], recvRanks_[i], kTagValues, *comm_));
  }
  for (std::size_t i = 0; i < sendRanks_.size(); ++i) {
    std::size_t n = 0;
    for (LO g : sendRows_[i]) n += static_cast<std::size_t>(rowPtr_[g + 1] - rowPtr_[g]);
    out[i] = Teuchos::arcp<double>(static_cast<Teuchos::ArrayRCP<double>::size_type>(n));
    double* o = out[i].getRawPtr();
    for (LO g : sendRows_[i]) o = std::copy(rowVals(g), rowVals(g) + (rowPtr_[g + 1] - rowPtr_[g]), o);
    req.push_back(Teuchos::isend<int, double>(out[i].getConst(), sendRanks_[i], kTagValues, *comm_));
  }
  Teuchos::waitAll(*comm_, Teuchos::arrayViewFromVector(req));
  for (std::size_t i = 0; i < recvRanks_.size(); ++i)
    for (std::size_t k = 0; k < recvPos_[i].size(); ++k) ownedVals[recvPos_[i][k]] += in[i][k];
}

ThermalStepResult ThermalSolver::step(double dt, const LocalDiscretization& d, const MeshfreeConnectivity& c,
                                      const std::vector<const Material*>& mat, const mv_t& Tn, mv_t& T,
                                      const Loads& loads) {
  using clock = std::chrono::steady_clock;
  const auto since = [](clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); };
  const auto cpuNow = [] {  // thread CPU time: unlike the wall time, not inflated when the cores are shared
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  ThermalStepResult res;
  if (matrixFree_) {  // nothing to build; the operator follows the overlap map
    const auto t0 = clock::now();
    const double cpu0 = cpuNow();
    if (mfJacobian_.is_null() || !mfJacobian_->sameMaps(d)) mfJacobian_ = Teuchos::rcp(new MatrixFreeJacobian(d, gradients_));
    res.patternSeconds = since(t0);
    res.cpuSeconds[0] = cpuNow() - cpu0;
    GO local[3] = {static_cast<GO>(c.nodes().size()), 0, 0}, global[3] = {0, 0, 0};
    Teuchos::reduceAll(*d.ownedNodeMap->getComm(), Teuchos::REDUCE_SUM, 1, local, global);
    globalSupport_ = global[0];
    globalRows_ = static_cast<GO>(d.ownedNodeMap->getGlobalNumElements());
    globalEntries_ = 0;
  } else {
    const auto t0 = clock::now();
    const double cpu0 = cpuNow();
    // Collective (isSameAs reduces over the ranks); a new but identical overlap map keeps the pattern.
    const bool sameMap = !overlapMap_.is_null() && (overlapMap_.get() == d.overlapNodeMap.get() ||
                                                     overlapMap_->isSameAs(*d.overlapNodeMap));
    int changed = !sameMap || lastOffsets_ != c.offsets() || lastNodes_ != c.nodes() ? 1 : 0, any = 0;
    Teuchos::reduceAll(*d.ownedNodeMap->getComm(), Teuchos::REDUCE_MAX, changed, Teuchos::outArg(any));
    if (any) {
      buildPattern(d, c);
      res.patternBuilt = true;
    }
    res.patternSeconds = since(t0);
    res.cpuSeconds[0] = cpuNow() - cpu0;
  }
  // The integration correction, once per connectivity (its cost counts with the pattern): xi and xibar for the
  // test gradients.
  const double* xi = nullptr;
  const double* xibar = nullptr;
  const double* G = c.gradient().data();
  if (correction_) {
    const auto t0 = clock::now();
    const double cpu0 = cpuNow();
    if (!vci_) vci_ = std::make_unique<IntegrationCorrection>(correctionTolerance_, 5000, correctionTwoLevel_);
    if (vciGeneration_ != c.generation() || vciDisc_ != &d) {
      vciWarmIn_ = vci_->warmStart().x;  // for a checkpoint: this solve can be redone exactly
      IntegrationCorrectionStats st;
      try {
        st = vci_->compute(d, c);
      } catch (const std::runtime_error& e) {
        // The coarse operator is reduced over all ranks, so every rank fails alike: a set-up problem of the
        // mesh (slivers, nearly detached parts), not a bug.
        throw Error(ExitCode::Mesh,
                    formatFileError("mesh", "the bodies' mesh", std::string("the integration correction failed: ") + e.what() +
                                        " (a mesh with slivers or nearly detached parts: --check prints the worst element)",
                                    "a mesh of better elements (raise Geometry / \"Minimum Element Quality\"), or Thermal Solver / "
                                    "\"Integration Correction Preconditioner\" 'Jacobi', or \"Integration Correction\" 'None'"));
      }
      res.correctionIterations = st.iterations;
      res.correctionResidual = st.finalResidual;
      res.correctionAggregates = st.aggregates;
      res.correctionCoarseSeconds = st.coarseSeconds;
      const bool converged = st.converged;
      vciGeneration_ = c.generation();
      vciDisc_ = &d;
      // Any xi keeps the energy balance exact; an unconverged one only satisfies the constraint less well.
      if (!converged && d.ownedNodeMap->getComm()->getRank() == 0)
        std::fprintf(stderr, "hotm: warning: the integration correction reached a relative residual of %.2e in %d CG "
                             "iterations (asked %.1e); the linear patch test then holds to about that level\n",
                     res.correctionResidual, res.correctionIterations, correctionTolerance_);
    }
    xi = vci_->xi().data();
    xibar = vci_->xibar().data();
    res.patternSeconds += since(t0);
    res.cpuSeconds[0] += cpuNow() - cpu0;
  }
  const LO nl = d.numOverlapNodes(), no = d.numOwnedNodes;
  const std::size_t np = c.numPoints();
  const auto& off = c.offsets();
  const auto& nodes = c.nodes();
  const auto& N = c.shape();

  // Time-discrete capacity term (c0 H(T) + c1 H(T^n) + c2 H(T^n-1)) / dt; BDF2 with step ratio w = dt / dt_prev:
  // c0 = (1 + 2w) / (1 + w), c1 = -(1 + w), c2 = w^2 / (1 + w) (backward Euler: 1, -1, 0).
  double c0 = 1, c1 = -1, c2 = 0;
  const bool bdf2 = integrator_ == "BDF2" && !previous_.is_null() && previousDt_ > 0;
  if (bdf2) {
    const double w = dt / previousDt_;
    c0 = (1 + 2 * w) / (1 + w);
    c1 = -(1 + w);
    c2 = w * w / (1 + w);
  }
  mv_t Tov(d.overlapNodeMap, 1), Tnov(d.overlapNodeMap, 1), Tmov(d.overlapNodeMap, 1), rOv(d.overlapNodeMap, 1),
      rhs(d.ownedNodeMap, 1), dT(d.ownedNodeMap, 1);
  Tnov.doImport(Tn, *d.nodeImporter, Tpetra::INSERT);
  if (bdf2) Tmov.doImport(*previous_, *d.nodeImporter, Tpetra::INSERT);
  const double* fixedT = loads.fixedTemperature;
  const auto isFixed = [&](LO a) { return fixedT && !std::isnan(fixedT[a]); };
  if (fixedT) {  // the prescribed values are the start of the iteration and stay
    auto tv = T.getLocalViewHost(Tpetra::Access::ReadWrite);
    for (LO i = 0; i < no; ++i)
      if (isFixed(i)) tv(i, 0) = fixedT[i];
  }
  // Lumped mass per node and material, M_am = sum_p N_a(x_p) m_p over the points of material m: the capacity term
  // sum_p N_a m_p e_p(T_a) is then sum_m M_am e_m(T_a), one enthalpy evaluation per node and material instead of
  // one per support entry.
  std::vector<const Material*> mats;
  // The per-step arrays live in scratch_ (reused: fresh memory is first touched page by page, which is slow).
  auto& sc = scratch_;
  std::vector<int>& pointMat = sc.pointMat;
  pointMat.assign(np, 0);
  for (std::size_t p = 0; p < np; ++p) {
    auto it = std::find(mats.begin(), mats.end(), mat[p]);
    if (it == mats.end()) it = mats.insert(mats.end(), mat[p]);
    pointMat[p] = static_cast<int>(it - mats.begin());
  }
  const std::size_t nm = mats.size();
  std::vector<double>& lumped = sc.lumped;
  lumped.assign(static_cast<std::size_t>(nl) * nm, 0.0);
  for (std::size_t p = 0; p < np; ++p)
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
      lumped[static_cast<std::size_t>(nodes[e]) * nm + pointMat[p]] += N[e] * d.mpMass[p];
  // For the enthalpy update: the whole lumped mass per owned node and material (all ranks' points summed).
  std::vector<double>& ownedLumped = sc.ownedLumped;
  if (enthalpyUpdate_) {
    mv_t mOv(d.overlapNodeMap, nm), mOwn(d.ownedNodeMap, nm);
    {
      auto v = mOv.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (LO a = 0; a < nl; ++a)
        for (std::size_t m = 0; m < nm; ++m) v(a, m) = lumped[static_cast<std::size_t>(a) * nm + m];
    }
    mOwn.putScalar(0.0);
    mOwn.doExport(mOv, *d.nodeImporter, Tpetra::ADD);
    auto v = mOwn.getLocalViewHost(Tpetra::Access::ReadOnly);
    ownedLumped.assign(static_cast<std::size_t>(no) * nm, 0.0);
    for (LO a = 0; a < no; ++a)
      for (std::size_t m = 0; m < nm; ++m) ownedLumped[static_cast<std::size_t>(a) * nm + m] = v(a, m);
  }
  // T_a with H_a(T_a) = H_a(T0_a) + alpha C_a(T0_a) dT_a (H_a = sum_m M_am e_m, increasing): bracketed,
  // safeguarded Newton. Where C is constant it returns T0 + alpha dT (to round-off).
  const auto enthalpyStep = [&](LO a, double T0a, double step) {
    const double* M = &ownedLumped[static_cast<std::size_t>(a) * nm];
    const auto H = [&](double t) {
      double h = 0;
      for (std::size_t m = 0; m < nm; ++m)
        if (M[m] != 0) h += M[m] * mats[m]->enthalpy(t);
      return h;
    };
    const auto C = [&](double t) {
      double c = 0;
      for (std::size_t m = 0; m < nm; ++m)
        if (M[m] != 0) c += M[m] * mats[m]->apparentHeatCapacity(t);
      return c;
    };
    const double target = H(T0a) + C(T0a) * step;
    double lo = std::min(T0a, T0a + step), hi = std::max(T0a, T0a + step);
    double width = std::max(std::abs(step), 1e-3);
    for (int k = 0; k < 60 && H(lo) > target; ++k, width *= 2) lo -= width;
    for (int k = 0; k < 60 && H(hi) < target; ++k, width *= 2) hi += width;
    double t = std::min(hi, std::max(lo, T0a + step));
    for (int k = 0; k < 100; ++k) {
      const double g = H(t) - target;
      if (g > 0) hi = t;
      else lo = t;
      const double c = C(t);
      double next = c > 0 ? t - g / c : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - t) <= 1e-13 * std::max(1.0, std::abs(t)) || hi - lo <= 1e-13 * std::max(1.0, std::abs(t))) {
        t = next;
        break;
      }
      t = next;
    }
    return t;
  };
  // The old levels' enthalpy part, constant over the Newton iterations: c1 H(T^n) + c2 H(T^n-1) per overlap node.
  std::vector<double>& oldH = sc.oldH;
  oldH.assign(static_cast<std::size_t>(nl), 0.0);
  {
    auto tnv = Tnov.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto tmv = Tmov.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO a = 0; a < nl; ++a)
      for (std::size_t m = 0; m < nm; ++m) {
        const double M = lumped[static_cast<std::size_t>(a) * nm + m];
        if (M == 0) continue;
        oldH[a] += M * (c1 * mats[m]->enthalpy(tnv(a, 0)) + (bdf2 ? c2 * mats[m]->enthalpy(tmv(a, 0)) : 0.0));
      }
  }
  std::vector<double> &Tp = sc.Tp, &kp = sc.kp, &gradT = sc.gradT, &heat = sc.heat, &dheat = sc.dheat, &wp = sc.wp,
                      &capOv = sc.capOv, &Town = sc.ownedT;
  Tp.assign(np, 0.0);
  kp.assign(np, 0.0);
  gradT.assign(3 * np, 0.0);
  heat.assign(static_cast<std::size_t>(no), 0.0);
  dheat.assign(static_cast<std::size_t>(no), 0.0);
  wp.assign(np, 0.0);
  capOv.assign(matrixFree_ ? static_cast<std::size_t>(nl) : 0, 0.0);
  double pointHeatSum = 0;
  if (loads.pointHeat)
    for (std::size_t p = 0; p < np; ++p) pointHeatSum += loads.pointHeat[p];
  // Residual b = -R(Tcur) into rhs (owned), with the point temperatures, conductivities and gradients and the
  // surface heat (and its derivative) of Tcur left in Tp, kp, gradT, heat, dheat and Tov; returns |R| and leaves
  // the heat into the body in res.heatInput.
  auto residual = [&](const mv_t& Tcur) {
    const auto t0 = clock::now();
    const double cpu0 = cpuNow();
    Tov.doImport(Tcur, *d.nodeImporter, Tpetra::INSERT);
    auto tv = Tov.getLocalViewHost(Tpetra::Access::ReadOnly);
    // Residual on the overlap copy (partial sums), then into the owners: the capacity term, then per point its
    // temperature, gradient and conductivity and, while the support is in cache, its conduction and source terms.
    {
      auto r = rOv.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (LO a = 0; a < nl; ++a) {
        double H = 0;
        for (std::size_t m = 0; m < nm; ++m) {
          const double M = lumped[static_cast<std::size_t>(a) * nm + m];
          if (M != 0) H += M * mats[m]->enthalpy(tv(a, 0));
        }
        r(a, 0) = (c0 * H + oldH[a]) / dt;
      }
      for (std::size_t p = 0; p < np; ++p) {
        double t = 0, g[3] = {0, 0, 0};
        for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
          const double Ta = tv(nodes[e], 0);
          t += N[e] * Ta;
          for (int k = 0; k < 3; ++k) g[k] += G[3 * e + k] * Ta;
        }
        Tp[p] = t;
        kp[p] = mat[p]->conductivity(t);
        for (int k = 0; k < 3; ++k) gradT[3 * p + k] = g[k];
        const double Vk = d.mpVolume[p] * kp[p];
        const double qp = loads.pointHeat ? loads.pointHeat[p] : 0.0;
        const double gx = Vk * g[0], gy = Vk * g[1], gz = Vk * g[2];
        if (xi) {  // test gradients grad N_a + N_a (xi_a - xibar_p)
          const double xbv = xibar[3 * p] * gx + xibar[3 * p + 1] * gy + xibar[3 * p + 2] * gz;
          for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
            const double* ge = &G[3 * e];
            const double* xa = &xi[3 * static_cast<std::size_t>(nodes[e])];
            r(nodes[e], 0) += ge[0] * gx + ge[1] * gy + ge[2] * gz +
                              N[e] * (xa[0] * gx + xa[1] * gy + xa[2] * gz - xbv - qp);
          }
        } else {
          for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
            const double* ge = &G[3 * e];
            r(nodes[e], 0) += ge[0] * gx + ge[1] * gy + ge[2] * gz - N[e] * qp;
          }
        }
      }
    }
    rhs.putScalar(0.0);
    rhs.doExport(rOv, *d.nodeImporter, Tpetra::ADD);
    {
      std::fill(heat.begin(), heat.end(), 0.0);
      std::fill(dheat.begin(), dheat.end(), 0.0);
      auto to = Tcur.getLocalViewHost(Tpetra::Access::ReadOnly);
      Town.assign(to.data(), to.data() + no);
      if (loads.surfaceHeat) loads.surfaceHeat(Town.data(), heat.data(), dheat.data());
      auto b = rhs.getLocalViewHost(Tpetra::Access::ReadWrite);
      double in = pointHeatSum;
      for (LO i = 0; i < no; ++i) {
        const double R = b(i, 0) - heat[i];
        if (isFixed(i)) {
          in += R + heat[i];  // the eliminated equation's residual is the heat the constraint supplies
          b(i, 0) = 0.0;
        } else {
          in += heat[i];
          b(i, 0) = -R;  // b = -R
        }
      }
      res.heatInput = in;
    }
    Teuchos::Array<double> nrm(1);
    rhs.norm2(nrm());
    if (!std::isfinite(nrm[0]) && res.nonFiniteNode < 0) {  // this rank's first node that made it so
      auto b = rhs.getLocalViewHost(Tpetra::Access::ReadOnly);
      for (LO i = 0; i < no; ++i)
        if (!std::isfinite(b(i, 0)) || !std::isfinite(heat[i])) {
          res.nonFiniteNode = static_cast<long long>(d.nodeGid[i]);
          res.nonFiniteHeat = heat[i];
          break;
        }
    }
    res.residualSeconds += since(t0);
    res.cpuSeconds[3] += cpuNow() - cpu0;
    return nrm[0];
  };
  const auto finish = [&](bool ok) {
    res.converged = ok;
    {
      auto tv = T.getLocalViewHost(Tpetra::Access::ReadOnly);
      auto tn = Tn.getLocalViewHost(Tpetra::Access::ReadOnly);
      res.maxChange = 0;
      for (LO i = 0; i < no; ++i) res.maxChange = std::max(res.maxChange, std::abs(tv(i, 0) - tn(i, 0)));
    }
    res.matrixRows = globalRows_;
    res.matrixEntries = globalEntries_;
    res.supportEntries = globalSupport_;
    if (report_ && d.ownedNodeMap->getComm()->getRank() == 0)
      std::fprintf(stderr,
                   "hotm thermal report: rows %lld entries %lld support_entries %lld pattern_built %d newton %d "
                   "krylov %d converged %d pattern_s %.6f assembly_s %.6f solve_s %.6f residual_s %.6f pattern_cpu %.6f "
                   "assembly_cpu %.6f solve_cpu %.6f residual_cpu %.6f apply_s %.6f operator_copy_bytes %lld relative_residual %.3e "
                   "correction_iterations %d correction_residual %.3e correction_aggregates %d correction_coarse_s %.6f\n",
                   static_cast<long long>(res.matrixRows), static_cast<long long>(res.matrixEntries),
                   static_cast<long long>(res.supportEntries), res.patternBuilt ? 1 : 0, res.newtonIterations,
                   res.linearIterations, ok ? 1 : 0, res.patternSeconds, res.assemblySeconds, res.solveSeconds,
                   res.residualSeconds, res.cpuSeconds[0], res.cpuSeconds[1], res.cpuSeconds[2], res.cpuSeconds[3],
                   mfJacobian_.is_null() ? 0.0 : mfJacobian_->takeApplySeconds(),
                   static_cast<long long>(mfJacobian_.is_null() ? 0 : mfJacobian_->copyBytes()), res.residual,
                   res.correctionIterations, res.correctionResidual, res.correctionAggregates, res.correctionCoarseSeconds);
    return res;
  };
  double r0 = -1, rNorm = residual(T);
  // A NaN or infinity (a load that overflowed, a property table evaluated out of range) fails the step, never
  // the run: the step control retries it smaller and, when that fails too, stops with exit 6 naming the node.
  const auto nonFinite = [&](const std::string& where) {
    res.nonFinite = true;
    res.failure = where + " is not a finite number (NaN or infinity)";
    return finish(false);
  };
  for (int it = 0; it < maxIterations_; ++it) {
    if (!std::isfinite(rNorm)) return nonFinite(it == 0 ? "the residual at the start of the step" : "the residual after Newton iteration " + std::to_string(it));
    if (r0 < 0) r0 = rNorm;
    res.residual = r0 > 0 ? rNorm / r0 : 0.0;
    res.newtonIterations = it;
    if (rNorm == 0.0 || (it > 0 && res.residual <= tolerance_)) return finish(true);
    // Jacobian: lumped capacity + conduction (the k'(T) term left out), minus the derivative of the surface heat
    // that depends on T (convection, radiation).
    auto ta = clock::now();
    double cpu0 = cpuNow();
    Teuchos::RCP<const op_t> A, prec;  // the operator and preconditioner Belos gets
    bool symmetricNow = true;
    {
      // Host view of the iterate: released before the line search imports into Tov again.
      auto tv = Tov.getLocalViewHost(Tpetra::Access::ReadOnly);
      for (std::size_t p = 0; p < np; ++p) wp[p] = d.mpVolume[p] * kp[p];
      // sigma_p = V_p k'(T_p) grad T_p, the k'(T) term; all zero (constant k) leaves it out.
      bool anySigma = false;
      if (conductivityDerivative_) {
        sc.sigma.assign(3 * np, 0.0);
        for (std::size_t p = 0; p < np; ++p) {
          const double dk = mat[p]->conductivityDerivative(Tp[p]);
          if (dk == 0.0) continue;
          anySigma = true;
          for (int k = 0; k < 3; ++k) sc.sigma[3 * p + k] = d.mpVolume[p] * dk * gradT[3 * p + k];
        }
      }
      int localSigma = anySigma ? 1 : 0, globalSigma = 0;
      if (conductivityDerivative_)  // otherwise no rank has the term
        Teuchos::reduceAll(*d.ownedNodeMap->getComm(), Teuchos::REDUCE_MAX, localSigma, Teuchos::outArg(globalSigma));
      symmetricNow = !xi && globalSigma == 0;
      const auto capacity = [&](LO a) {  // C_a / dt from this rank's points
        double cap = 0;
        for (std::size_t m = 0; m < nm; ++m) {
          const double M = lumped[static_cast<std::size_t>(a) * nm + m];
          if (M != 0) cap += c0 * M * mats[m]->apparentHeatCapacity(tv(a, 0)) / dt;
        }
        return cap;
      };
      if (matrixFree_) {
        JacobianExtras ex;
        ex.N = N.data();
        ex.xi = xi;
        ex.xibar = xibar;
        ex.sigma = anySigma ? sc.sigma.data() : nullptr;
        // The kernel (symmetric or not) is fixed per step: a rank whose points all have k' = 0 still passes sigma
        // when another rank's do not (the same sums on any partition).
        if (globalSigma && !anySigma) ex.sigma = sc.sigma.data();
        if (it == 0) {
          mfJacobian_->setExtras(ex);
          mfJacobian_->setConnectivity(c);  // the connectivity is that of this step
        } else {
          mfJacobian_->setExtras(ex);
        }
        for (LO a = 0; a < nl; ++a) capOv[a] = capacity(a);
        mfJacobian_->update(wp.data(), capOv.data(), dheat.data(), fixedT);
        A = mfJacobian_;
        prec = mfJacobian_->inverseDiagonal();
      } else {  // the terms added to the conduction diagonal one by one, as before (the same bits)
        assemble(c, wp.data(), fixedT, no, [&](LO a, double& diag) {
          for (std::size_t m = 0; m < nm; ++m) {
            const double M = lumped[static_cast<std::size_t>(a) * nm + m];
            if (M != 0) diag += c0 * M * mats[m]->apparentHeatCapacity(tv(a, 0)) / dt;
          }
          if (a < no) diag -= dheat[a];
        });
      }
    }
    res.assemblySeconds += since(ta);
    res.cpuSeconds[1] += cpuNow() - cpu0;
    const auto ts = clock::now();
    cpu0 = cpuNow();
    if (!matrixFree_) {
      if (prec_.is_null()) {
        prec_ = Ifpack2::Factory::create<crs_t>(precType_, Teuchos::RCP<const crs_t>(matrix_));
        Teuchos::ParameterList pp = precParams_;  // Ifpack2 writes its defaults back: give it a copy
        prec_->setParameters(pp);
        prec_->initialize();
      }
      prec_->compute();
      A = matrix_;
      prec = prec_;
    }
    dT.putScalar(0.0);
    auto problem = Teuchos::rcp(new Belos::LinearProblem<SC, mv_t, op_t>(A, Teuchos::rcpFromRef(dT), Teuchos::rcpFromRef(rhs)));
    problem->setLeftPrec(prec);
    if (!problem->setProblem()) {
      res.failure = "Belos could not set up the linear problem";
      return finish(false);
    }
    Belos::SolverFactory<SC, mv_t, op_t> factory;
    auto sp = Teuchos::rcp(new Teuchos::ParameterList(solverParams_));
    // Inexact Newton: the linear residual need only be small against what the Newton test asks for, |R| <=
    // tolerance_ |R_0|; the margin 0.1 leaves room for the compressed operator's error (docs/thermal.md). The
    // Newton test itself is on the double residual.
    if (adaptiveTolerance_)
      sp->set("Convergence Tolerance", std::min(0.1, std::max(1e-10, 0.1 * tolerance_ * r0 / rNorm)));
    const std::string solverType = automaticSolver_ ? (symmetricNow ? "CG" : "GMRES") : solverType_;
    auto solver = factory.create(solverType, sp);
    solver->setProblem(problem);
    Belos::ReturnType rt = Belos::Unconverged;
    try {
      rt = solver->solve();
    } catch (const std::exception& e) {
      // Belos throws on a NaN in its residual norm (a global value: every rank throws alike).
      res.linearIterations += solver->getNumIters();
      return nonFinite("the linear solve (" + solverType + ", Krylov iteration " + std::to_string(solver->getNumIters()) + ")");
    }
    res.linearIterations += solver->getNumIters();
    res.solveSeconds += since(ts);
    res.cpuSeconds[2] += cpuNow() - cpu0;
    if (rt != Belos::Converged) {
      res.failure = "the linear solver (" + solverType + ") did not converge in " + std::to_string(solver->getNumIters()) +
                    " iterations (achieved relative residual " + sci3(solver->achievedTol()) + ")";
      return finish(false);
    }
    // Backtracking line search on |R|: strong nonlinearity (k(T), the latent-heat peak, T^4) can make the full
    // step overshoot; halve it until the residual decreases (Armijo), at most 6 times, else take the last one.
    mv_t T0(T, Teuchos::Copy);
    double alpha = 1.0;
    for (int ls = 0;; ++ls) {
      T.assign(T0);
      if (enthalpyUpdate_) {
        auto tv = T.getLocalViewHost(Tpetra::Access::ReadWrite);
        auto t0 = T0.getLocalViewHost(Tpetra::Access::ReadOnly);
        auto dv = dT.getLocalViewHost(Tpetra::Access::ReadOnly);
        for (LO i = 0; i < no; ++i)
          if (dv(i, 0) != 0.0 && !isFixed(i)) tv(i, 0) = enthalpyStep(i, t0(i, 0), alpha * dv(i, 0));
      } else {
        T.update(alpha, dT, 1.0);
      }
      const double rTrial = residual(T);
      if (rTrial <= (1.0 - 1e-4 * alpha) * rNorm || ls == 6) {
        rNorm = rTrial;
        break;
      }
      alpha *= 0.5;
    }
    // Update small against the temperature scale: converged.
    Teuchos::Array<double> dn(1), tn(1);
    T0.update(1.0, T, -1.0);  // the change taken (with the enthalpy update, not alpha dT)
    T0.normInf(dn());
    T.normInf(tn());
    if (dn[0] <= tolerance_ * std::max(1.0, tn[0])) {
      res.newtonIterations = it + 1;
      res.residual = r0 > 0 ? rNorm / r0 : 0.0;
      return finish(true);
    }
  }
  // The residual after the last update meets the test: converged in exactly the allowed iterations.
  res.newtonIterations = maxIterations_;
  res.residual = r0 > 0 ? rNorm / r0 : 0.0;
  if (!std::isfinite(rNorm)) return nonFinite("the residual after the last Newton iteration");
  if (rNorm == 0.0 || res.residual <= tolerance_) return finish(true);
  res.failure = "Newton did not converge in " + std::to_string(maxIterations_) + " iterations (relative residual " +
                sci3(res.residual) + " after the last update, tolerance " + sci3(tolerance_) + ")";
  return finish(false);
}

}  // namespace hotm
