#include "thermal/Hotm_ThermalSolver.hpp"

#include <BelosLinearProblem.hpp>
#include <BelosTpetraAdapter.hpp>
#include <BelosSolverFactory.hpp>
#include <Ifpack2_Factory.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Assembly_Helpers.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "materials/Hotm_Material.hpp"
#include "parallel/Hotm_Distribution.hpp"

namespace hotm {

using op_t = Tpetra::Operator<SC, LO, GO, NT>;

ParameterSchema ThermalSolver::schema() {
  ParameterSchema s("The implicit thermal step (backward Euler, Newton, Belos + Ifpack2). Present = heat conduction on.");
  s.addDouble("Newton Tolerance", 1e-8, "Newton stops when the residual norm has dropped by this factor (relative to "
                                        "the first residual of the step) or the update is below it times the temperature scale.", "-")
      .positive().lessThan(1);
  s.addInt("Maximum Newton Iterations", 25, "Newton iterations per step before the step counts as failed.").positive();
  s.addString("Time Integrator", "Backward Euler",
              "'Backward Euler' (first order; conserves the lumped enthalpy exactly: each step's enthalpy change is "
              "dt times the heat input at the end of the step) or 'BDF2' (second order, variable step; the first "
              "step and the first after a rejected one are backward Euler; energy is conserved to second order).")
      .oneOf({"Backward Euler", "BDF2"});
  auto ls = std::make_shared<ParameterSchema>("The linear solver of each Newton iteration.");
  ls->addString("Solver Type", "CG", "A Belos solver name: 'CG' (the system is symmetric positive definite), 'GMRES', "
                                     "'BICGSTAB', 'MINRES', ... (any name Belos' SolverFactory knows).").nonEmpty();
  ls->addString("Preconditioner Type", "RELAXATION", "An Ifpack2 preconditioner.")
      .oneOf({"RELAXATION", "RILUK", "ILUT", "CHEBYSHEV", "DIAGONAL", "SCHWARZ"});
  ls->addPassThroughSublist("Solver Parameters", "passed to the Belos solver (e.g. \"Convergence Tolerance\", \"Maximum Iterations\")");
  ls->addPassThroughSublist("Preconditioner Parameters", "passed to Ifpack2 (e.g. \"relaxation: type\" = \"Symmetric Gauss-Seidel\")");
  s.addSublist("Linear Solver", ls);
  return s;
}

ThermalSolver::ThermalSolver(const Teuchos::ParameterList& p)
    : tolerance_(p.get<double>("Newton Tolerance")),
      maxIterations_(p.get<int>("Maximum Newton Iterations")),
      integrator_(p.get<std::string>("Time Integrator")) {
  const Teuchos::ParameterList& ls = p.sublist("Linear Solver");
  solverType_ = ls.get<std::string>("Solver Type");
  precType_ = ls.get<std::string>("Preconditioner Type");
  if (ls.isSublist("Solver Parameters")) solverParams_ = ls.sublist("Solver Parameters");
  if (ls.isSublist("Preconditioner Parameters")) precParams_ = ls.sublist("Preconditioner Parameters");
  if (!solverParams_.isParameter("Convergence Tolerance")) solverParams_.set("Convergence Tolerance", 1e-10);
  if (!solverParams_.isParameter("Maximum Iterations")) solverParams_.set("Maximum Iterations", 2000);
  if (precType_ == "RELAXATION" && !precParams_.isParameter("relaxation: type"))
    precParams_.set("relaxation: type", std::string("Symmetric Gauss-Seidel"));
  Belos::SolverFactory<SC, mv_t, op_t> factory;
  if (!factory.isSupported(solverType_)) {
    std::string names;
    for (const auto& n : factory.supportedSolverNames()) names += (names.empty() ? "'" : ", '") + n + "'";
    throw std::invalid_argument("'Solver Type' '" + solverType_ + "' is not a Belos solver; Belos knows " + names);
  }
}

ThermalSolver::~ThermalSolver() = default;

void ThermalSolver::accept(const mv_t& Tn, double dt) {
  if (integrator_ != "BDF2") return;
  if (previous_.is_null() || !previous_->getMap()->isSameAs(*Tn.getMap()))
    previous_ = Teuchos::rcp(new mv_t(Tn.getMap(), 1));
  previous_->assign(Tn);
  previousDt_ = dt;
}

void ThermalSolver::buildPattern(const LocalDiscretization& d, const MeshfreeConnectivity& c) {
  const LO nl = d.numOverlapNodes();
  const std::size_t np = c.numPoints();
  const auto& off = c.offsets();
  const auto& nodes = c.nodes();
  // Node -> (point, entry) transpose.
  rowStart_.assign(static_cast<std::size_t>(nl) + 1, 0);
  for (LO n : nodes) ++rowStart_[static_cast<std::size_t>(n) + 1];
  for (LO i = 0; i < nl; ++i) rowStart_[i + 1] += rowStart_[i];
  rowEntry_.resize(nodes.size());
  rowPoint_.resize(nodes.size());
  std::vector<std::int64_t> fill(rowStart_.begin(), rowStart_.end() - 1);
  for (std::size_t p = 0; p < np; ++p)
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const std::int64_t k = fill[static_cast<std::size_t>(nodes[e])]++;
      rowEntry_[k] = e;
      rowPoint_[k] = static_cast<LO>(p);
    }
  // Columns of each row: the union of the supports of the points whose support holds the row's node.
  std::vector<std::vector<LO>> cols(static_cast<std::size_t>(nl));
  std::vector<char> mark(static_cast<std::size_t>(nl), 0);
  std::size_t maxRow = 1;
  for (LO a = 0; a < nl; ++a) {
    auto& row = cols[a];
    for (std::int64_t k = rowStart_[a]; k < rowStart_[a + 1]; ++k) {
      const LO p = rowPoint_[k];
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
        if (!mark[nodes[e]]) {
          mark[nodes[e]] = 1;
          row.push_back(nodes[e]);
        }
    }
    for (LO b : row) mark[b] = 0;
    if (row.empty()) row.push_back(a);  // keep every owned row non-empty (a zero row would break the solve)
    std::sort(row.begin(), row.end());
    maxRow = std::max(maxRow, row.size());
  }
  graph_ = Teuchos::rcp(new Tpetra::FECrsGraph<LO, GO, NT>(d.ownedNodeMap, d.overlapNodeMap, d.overlapNodeMap, maxRow,
                                                             d.nodeImporter, d.ownedNodeMap, d.ownedNodeMap));
  // Keep the rows' columns (overlap-local): after endAssembly the graph's own views are in the owned column map.
  colStart_.assign(static_cast<std::size_t>(nl) + 1, 0);
  colIndex_.clear();
  for (LO a = 0; a < nl; ++a) {
    colIndex_.insert(colIndex_.end(), cols[a].begin(), cols[a].end());
    colStart_[a + 1] = static_cast<std::int64_t>(colIndex_.size());
  }
  Tpetra::beginAssembly(*graph_);
  for (LO a = 0; a < nl; ++a)
    graph_->insertLocalIndices(a, Teuchos::ArrayView<const LO>(cols[a].data(), cols[a].size()));
  Tpetra::endAssembly(*graph_);
  matrix_ = Teuchos::rcp(new Tpetra::FECrsMatrix<SC, LO, GO, NT>(graph_));
  prec_ = Teuchos::null;
  overlapMap_ = d.overlapNodeMap;
  lastOffsets_ = off;
  lastNodes_ = nodes;
}

ThermalStepResult ThermalSolver::step(double dt, const LocalDiscretization& d, const MeshfreeConnectivity& c,
                                      const std::vector<const Material*>& mat, const mv_t& Tn, mv_t& T,
                                      const Loads& loads) {
  using clock = std::chrono::steady_clock;
  const auto since = [](clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); };
  ThermalStepResult res;
  {
    const auto t0 = clock::now();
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
  }
  const LO nl = d.numOverlapNodes(), no = d.numOwnedNodes;
  const std::size_t np = c.numPoints();
  const auto& off = c.offsets();
  const auto& nodes = c.nodes();
  const auto& N = c.shape();
  const auto& G = c.gradient();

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
  std::vector<int> pointMat(np);
  for (std::size_t p = 0; p < np; ++p) {
    auto it = std::find(mats.begin(), mats.end(), mat[p]);
    if (it == mats.end()) it = mats.insert(mats.end(), mat[p]);
    pointMat[p] = static_cast<int>(it - mats.begin());
  }
  const std::size_t nm = mats.size();
  std::vector<double> lumped(static_cast<std::size_t>(nl) * nm, 0.0);
  for (std::size_t p = 0; p < np; ++p)
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
      lumped[static_cast<std::size_t>(nodes[e]) * nm + pointMat[p]] += N[e] * d.mpMass[p];
  // The old levels' enthalpy part, constant over the Newton iterations: c1 H(T^n) + c2 H(T^n-1) per overlap node.
  std::vector<double> oldH(static_cast<std::size_t>(nl), 0.0);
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
  std::vector<double> Tp(np), kp(np), gradT(3 * np), heat(static_cast<std::size_t>(no)), dheat(static_cast<std::size_t>(no));
  std::vector<double> vals, rowVals;
  std::vector<int> pos(static_cast<std::size_t>(nl), -1);
  double pointHeatSum = 0;
  if (loads.pointHeat)
    for (std::size_t p = 0; p < np; ++p) pointHeatSum += loads.pointHeat[p];
  // Residual b = -R(Tcur) into rhs (owned), with the point temperatures, conductivities and gradients and the
  // surface heat (and its derivative) of Tcur left in Tp, kp, gradT, heat, dheat and Tov; returns |R| and leaves
  // the heat into the body in res.heatInput.
  auto residual = [&](const mv_t& Tcur) {
    const auto t0 = clock::now();
    Tov.doImport(Tcur, *d.nodeImporter, Tpetra::INSERT);
    auto tv = Tov.getLocalViewHost(Tpetra::Access::ReadOnly);
    // Point temperatures, gradients and conductivities.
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
    }
    // Residual on the overlap copy (partial sums), then into the owners.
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
        const double Vk = d.mpVolume[p] * kp[p];
        const double qp = loads.pointHeat ? loads.pointHeat[p] : 0.0;
        const double gx = Vk * gradT[3 * p], gy = Vk * gradT[3 * p + 1], gz = Vk * gradT[3 * p + 2];
        for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
          const double* g = &G[3 * e];
          r(nodes[e], 0) += g[0] * gx + g[1] * gy + g[2] * gz - N[e] * qp;
        }
      }
    }
    rhs.putScalar(0.0);
    rhs.doExport(rOv, *d.nodeImporter, Tpetra::ADD);
    {
      std::fill(heat.begin(), heat.end(), 0.0);
      std::fill(dheat.begin(), dheat.end(), 0.0);
      auto to = Tcur.getLocalViewHost(Tpetra::Access::ReadOnly);
      std::vector<double> Town(to.data(), to.data() + no);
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
    res.residualSeconds += since(t0);
    return nrm[0];
  };
  const auto finish = [&](bool ok) {
    res.converged = ok;
    auto tv = T.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto tn = Tn.getLocalViewHost(Tpetra::Access::ReadOnly);
    res.maxChange = 0;
    for (LO i = 0; i < no; ++i) res.maxChange = std::max(res.maxChange, std::abs(tv(i, 0) - tn(i, 0)));
    return res;
  };
  double r0 = -1, rNorm = residual(T);
  for (int it = 0; it < maxIterations_; ++it) {
    if (r0 < 0) r0 = rNorm;
    res.residual = r0 > 0 ? rNorm / r0 : 0.0;
    res.newtonIterations = it;
    if (rNorm == 0.0 || (it > 0 && res.residual <= tolerance_)) return finish(true);
    // Jacobian: lumped capacity + conduction, assembled row by row from the transpose lists. Prescribed nodes:
    // identity row (owner only) and no column entries (their update is zero).
    auto ta = clock::now();
    Tpetra::beginAssembly(*matrix_);
    matrix_->setAllToScalar(0.0);
    {
    // Host views of the iterate: released before the line search imports into Tov again.
    auto tv = Tov.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO a = 0; a < nl; ++a) {
      // Row a's columns, overlap-local (the matrix is in overlap mode during the assembly).
      const LO* colView = colIndex_.data() + colStart_[a];
      const std::size_t nc = static_cast<std::size_t>(colStart_[a + 1] - colStart_[a]);
      rowVals.assign(nc, 0.0);
      for (std::size_t j = 0; j < nc; ++j) pos[colView[j]] = static_cast<int>(j);
      if (isFixed(a)) {
        if (a < no) rowVals[pos[a]] = 1.0;
      } else {
        for (std::int64_t k = rowStart_[a]; k < rowStart_[a + 1]; ++k) {
          const LO p = rowPoint_[k];
          const std::int64_t ea = rowEntry_[k];
          const double* ga = &G[3 * ea];
          const double Vk = d.mpVolume[p] * kp[p];
          for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
            const double* gb = &G[3 * e];
            rowVals[pos[nodes[e]]] += Vk * (ga[0] * gb[0] + ga[1] * gb[1] + ga[2] * gb[2]);
          }
        }
        for (std::size_t m = 0; m < nm; ++m) {
          const double M = lumped[static_cast<std::size_t>(a) * nm + m];
          if (M != 0) rowVals[pos[a]] += c0 * M * mats[m]->apparentHeatCapacity(tv(a, 0)) / dt;
        }
        if (a < no) rowVals[pos[a]] -= dheat[a];  // surface heat that depends on T (convection, radiation)
        if (fixedT)
          for (std::size_t j = 0; j < nc; ++j)
            if (isFixed(colView[j])) rowVals[j] = 0.0;
      }
      matrix_->sumIntoLocalValues(a, static_cast<LO>(nc), rowVals.data(), colView);
      for (std::size_t j = 0; j < nc; ++j) pos[colView[j]] = -1;
    }
    }
    Tpetra::endAssembly(*matrix_);
    res.assemblySeconds += since(ta);
    const auto ts = clock::now();
    Teuchos::RCP<const crs_t> A = matrix_;
    if (prec_.is_null()) {
      prec_ = Ifpack2::Factory::create<crs_t>(precType_, A);
      Teuchos::ParameterList pp = precParams_;  // Ifpack2 writes its defaults back: give it a copy
      prec_->setParameters(pp);
      prec_->initialize();
    }
    prec_->compute();
    dT.putScalar(0.0);
    auto problem = Teuchos::rcp(new Belos::LinearProblem<SC, mv_t, op_t>(A, Teuchos::rcpFromRef(dT), Teuchos::rcpFromRef(rhs)));
    problem->setLeftPrec(prec_);
    if (!problem->setProblem()) {
      res.failure = "Belos could not set up the linear problem";
      return finish(false);
    }
    Belos::SolverFactory<SC, mv_t, op_t> factory;
    auto sp = Teuchos::rcp(new Teuchos::ParameterList(solverParams_));
    auto solver = factory.create(solverType_, sp);
    solver->setProblem(problem);
    const Belos::ReturnType rt = solver->solve();
    res.linearIterations += solver->getNumIters();
    res.solveSeconds += since(ts);
    if (rt != Belos::Converged) {
      res.failure = "the linear solver (" + solverType_ + ") did not converge in " + std::to_string(solver->getNumIters()) +
                    " iterations (achieved tolerance " + std::to_string(solver->achievedTol()) + ")";
      return finish(false);
    }
    // Backtracking line search on |R|: strong nonlinearity (k(T), the latent-heat peak, T^4) can make the full
    // step overshoot; halve it until the residual decreases (Armijo), at most 6 times, else take the last one.
    mv_t T0(T, Teuchos::Copy);
    double alpha = 1.0;
    for (int ls = 0;; ++ls) {
      T.assign(T0);
      T.update(alpha, dT, 1.0);
      const double rTrial = residual(T);
      if (rTrial <= (1.0 - 1e-4 * alpha) * rNorm || ls == 6) {
        rNorm = rTrial;
        break;
      }
      alpha *= 0.5;
    }
    // Update small against the temperature scale: converged.
    Teuchos::Array<double> dn(1), tn(1);
    dT.normInf(dn());
    dn[0] *= alpha;
    T.normInf(tn());
    if (dn[0] <= tolerance_ * std::max(1.0, tn[0])) {
      res.newtonIterations = it + 1;
      res.residual = r0 > 0 ? rNorm / r0 : 0.0;
      return finish(true);
    }
  }
  res.failure = "Newton did not converge in " + std::to_string(maxIterations_) + " iterations (relative residual " +
                std::to_string(res.residual) + ")";
  return finish(false);
}

}  // namespace hotm
