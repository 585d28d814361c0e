#include "mechanics/Hotm_ExplicitMechanics.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_CommHelpers.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

#include "materials/Hotm_FiniteStrain.hpp"
#include "materials/Hotm_StressModel.hpp"
#include "parallel/Hotm_Distribution.hpp"

namespace hotm {

ParameterSchema MechanicsSettings::schema() {
  ParameterSchema s(
      "Explicit OTM mechanics (paper sec. 3.1, 3.3, appendix A1-A6): central differences with the lumped LME mass, "
      "internal forces from the stress models of \"Stress Models\", artificial viscosity, gravity and velocity "
      "boundary conditions. Its presence turns mechanics on: every region then names a \"Stress Model\", the "
      "global step is the mechanical stable step, and the thermal solver steps over its own interval (Time/Time "
      "Step, or Thermal Every Steps mechanical steps).");
  s.addDoubleArray("Gravity", {0, 0, 0}, "Body force per unit mass (eq. A6), e.g. 0 0 -9.81.", "m/s^2").lengthAtLeast(3);
  s.addDouble("CFL Safety Factor", 0.3,
              "The step is this times the stable step min_p h_p / (c_p + 2 nu_p / (rho_p h_p)) (h: point size, c: "
              "wave speed, nu: physical plus artificial shear viscosity).", "-")
      .positive()
      .atMost(1.0);
  s.addDouble("Nodal Safety Factor", 0.9,
              "The step is also at most this times the nodes' stable step min_a 2 / (omega_a + c_a / m_a), from a "
              "Gershgorin bound omega_a^2 of each node's stiffness row over its lumped mass m_a and its viscous "
              "damping c_a: a node that lost most of its mass gets its own limit. The bound is an upper bound of the "
              "linearised system's frequencies, so a factor near 1 is safe (docs/mechanics.md, Stable step).", "-")
      .positive()
      .atMost(1.0);
  s.addDouble("Fixed Time Step", "A fixed mechanical step instead of the stable one; refused when above the stable "
              "step of the initial state.", "s").positive();
  s.addBool("Artificial Viscosity", true, "Add the Lew-Ortiz artificial viscosity of eqs. 32-34 in compression.");
  s.addDouble("Artificial Viscosity C1", 0.1, "c1 of eq. 33 (the paper's value).", "-").nonNegative();
  s.addDouble("Artificial Viscosity C2", 1.0, "c2 of eq. 33 (the paper's value).", "-").nonNegative();
  s.addDouble("Wave Speed Ceiling", 0.0,
              "A cap on the wave speed sqrt((K + 4/3 mu)/rho): where a point's moduli give more, K and mu are scaled "
              "down by one factor (weakly compressible liquid, softened solid), which lengthens the stable step. Set "
              "it to about 10 times the expected flow speed. 0: physical moduli. It applies to the liquid; the solid "
              "takes 'Solid Wave Speed Ceiling'.", "m/s")
      .nonNegative();
  s.addDouble("Solid Wave Speed Ceiling",
              "The wave-speed ceiling of the solid phase (solid-only stress models, and the solid side of the "
              "phase-aware blend, which is linear in the liquid fraction). A higher one keeps unmelted parts stiffer "
              "at the cost of a shorter step (the step follows the fastest point). Default: the 'Wave Speed "
              "Ceiling'. 0: physical moduli.", "m/s")
      .nonNegative();
  s.addDouble("Maximum Speed", 1e4, "A node faster than this stops the run as unstable (exit 6).", "m/s").positive();
  s.addBool("Corrected Gradients", true,
            "Internal forces with the symmetric integration correction's gradients, which pass the mechanical patch "
            "test (a uniform stress loads only boundary nodes); false: the plain LME gradients.");
  s.addDouble("Correction Tolerance", 1e-4,
              "Relative tolerance of the symmetric correction's CG solve, |r - L xi| / |r| (warm-started from the last "
              "solution), when one is needed (see Correction Reuse Tolerance).", "-")
      .positive()
      .lessThan(1.0);
  s.addDouble("Correction Reuse Tolerance",
              "On each new connectivity the corrected gradients are first formed with the last solution xi, and CG runs "
              "only if their divergence-theorem defect |r - L xi| / |r| exceeds this (values below Correction Tolerance "
              "count as it). The mechanical patch test holds to about the defect used: a uniform stress loads interior "
              "nodes by ~defect times what the plain LME gradients would; the run log reports the largest defect used. "
              "The defect grows about in proportion to the node motion since the last solve over h; 1e-2 solves about "
              "a third as often on the mechanics benchmark (docs/mechanics.md, Speed). Default: the Correction "
              "Tolerance.",
              "-")
      .positive()
      .lessThan(1.0);
  s.addBool("Momentum Relumping", false,
            "Re-lump the nodal momentum from the material points after each reconnection (paper eq. 29; what gives "
            "the OTM contact its force). It conserves linear momentum exactly but acts like a PIC transfer: measured "
            "on an elastic column under gravity it dissipated about half of the mechanical energy exchanged (see "
            "docs/mechanics.md). false (the default): the nodes keep their own velocities (central differences, "
            "energy conserved to about 1% there).");
  s.addString("Surface Geometry", "Triangles",
              "How the surface nodes' area vectors, areas and normals follow the motion: 'Triangles' (recomputed from "
              "the boundary triangles at the current positions: the surface closes exactly; energy-consistent with "
              "the surface tension) or 'Nanson' (eq. 58, incremental, with the points' mean incremental F at each "
              "node: the surface tension does net work on an oscillating drop). docs/free_surface.md compares them.")
      .oneOf({"Triangles", "Nanson"});
  s.addInt("Thermal Every Steps", 0, "Take the thermal step every this many mechanical steps (0: when Time/Time "
           "Step has elapsed since the last one).").nonNegative();
  auto bc = std::make_shared<ParameterSchema>(
      "A velocity boundary condition on surface nodes: the selected components of the velocity are prescribed "
      "(0 0 0 with all components fixes the nodes).");
  bc->addDoubleArray("Velocity", {0, 0, 0}, "The prescribed velocity (only the fixed components are used).", "m/s")
      .lengthAtLeast(3);
  bc->addDoubleArray("Velocity Gradient", {0, 0, 0, 0, 0, 0, 0, 0, 0},
                     "An affine prescribed velocity v = Velocity + G X at each node's reference position X: the 9 "
                     "entries of G row by row, G_ij = dv_i/dX_j (a homogeneous deformation x = X + t (v + G X)).",
                     "1/s")
      .lengthAtLeast(9);
  bc->addString("Components", "xyz", "Which components are prescribed: any of x, y, z, e.g. 'z' or 'xyz'.").nonEmpty();
  bc->addDoubleArray("Box Lower", "Lower corner of the box that selects surface nodes (all surface nodes if no box "
                     "is given).", "m").lengthAtLeast(3);
  bc->addDoubleArray("Box Upper", "Upper corner of the box.", "m").lengthAtLeast(3);
  bc->addString("Node Set", "A Gmsh physical surface whose nodes are selected (with a box: both must hold).");
  auto bcs = std::make_shared<ParameterSchema>("Velocity boundary conditions, one named sublist each.");
  bcs->allowNamedSublists("one per boundary condition", bc);
  s.addSublist("Boundary Conditions", bcs);
  return s;
}

MechanicsSettings MechanicsSettings::fromList(const Teuchos::ParameterList& p, const InputContext& ctx) {
  MechanicsSettings m;
  const auto& g = p.get<Teuchos::Array<double>>("Gravity");
  if (g.size() != 3) throw InputError(ctx, "Gravity", "has " + std::to_string(g.size()) + " entries", "exactly 3 (x, y, z)");
  m.gravity.assign(g.begin(), g.end());
  m.safety = p.get<double>("CFL Safety Factor");
  m.nodalSafety = p.get<double>("Nodal Safety Factor");
  m.fixedStep = p.isParameter("Fixed Time Step") ? p.get<double>("Fixed Time Step") : 0.0;
  m.artificialViscosity = p.get<bool>("Artificial Viscosity");
  m.c1 = p.get<double>("Artificial Viscosity C1");
  m.c2 = p.get<double>("Artificial Viscosity C2");
  m.waveSpeedCeiling = p.get<double>("Wave Speed Ceiling");
  m.solidWaveSpeedCeiling =
      p.isParameter("Solid Wave Speed Ceiling") ? p.get<double>("Solid Wave Speed Ceiling") : m.waveSpeedCeiling;
  m.maxSpeed = p.get<double>("Maximum Speed");
  m.correctedGradients = p.get<bool>("Corrected Gradients");
  m.thermalEvery = p.get<int>("Thermal Every Steps");
  m.relumpMomentum = p.get<bool>("Momentum Relumping");
  m.surfaceGeometry = p.get<std::string>("Surface Geometry");
  m.correctionTolerance = p.get<double>("Correction Tolerance");
  m.correctionReuseTolerance = p.isParameter("Correction Reuse Tolerance") ? p.get<double>("Correction Reuse Tolerance")
                                                                           : m.correctionTolerance;
  return m;
}

void ExplicitMechanics::setup(const LocalDiscretization& d, PointFields& pf,
                              const std::vector<const StressModel*>& pointModel) {
  const unsigned out = kPointOutput | kPointRestart;
  pf.add({"stress", 9, {0.0}, out, "Pa", "Cauchy stress, row-major"});
  pf.add({"wave_speed", 1, {0.0}, kPointOutput, "m/s", "wave speed sqrt((K + 4/3 mu)/rho) of the moduli used"});
  pf.add({"viscosity", 1, {0.0}, kPointOutput, "Pa s", "shear viscosity, physical plus artificial"});
  pf.add({"dissipation_power", 1, {0.0}, kPointOutput, "W/m^3", "plastic, viscous and artificial dissipation"});
  pf.add({"stored_energy_density", 1, {0.0}, 0u, "J/m^3", "stored energy per reference volume"});
  // Contiguous runs of points with the same model: the batches of update().
  batches_.clear();
  stateNames_.clear();
  const std::size_t np = static_cast<std::size_t>(d.numPoints());
  for (std::size_t p = 0; p < np;) {
    std::size_t q = p;
    while (q < np && pointModel[q] == pointModel[p]) ++q;
    batches_.push_back({p, q, pointModel[p]});
    std::vector<std::string> names;
    for (PointFieldSpec spec : pointModel[p]->stateFields()) {
      spec.flags |= kPointKeepOld | kPointRestart;
      pf.add(spec);
      names.push_back(spec.name);
    }
    stateNames_.push_back(names);
    p = q;
  }
}


StressReport ExplicitMechanics::updateStress(const LocalDiscretization& d, PointFields& pf, const double* dF, double dt) {
  double* sigma = pf.data("stress");
  double* c = pf.data("wave_speed");
  double* nu = pf.data("viscosity");
  double* diss = pf.data("dissipation_power");
  double* W = pf.data("stored_energy_density");
  const double* T = pf.data("temperature");
  const double* fl = pf.data("liquid_fraction");
  for (std::size_t b = 0; b < batches_.size(); ++b) {
    const Batch& bt = batches_[b];
    StressUpdateInput in;
    in.count = bt.end - bt.begin;
    in.F = d.mpF.data() + 9 * bt.begin;
    in.dF = dF + 9 * bt.begin;
    in.temperature = T + bt.begin;
    in.liquidFraction = fl + bt.begin;
    in.density = d.mpDensity.data() + bt.begin;
    in.spacing = d.mpSpacing.data() + bt.begin;
    in.dt = dt;
    in.waveSpeedCeiling = s_.waveSpeedCeiling;
    in.solidWaveSpeedCeiling = s_.solidWaveSpeedCeiling;
    StressModelState st;
    for (const auto& n : stateNames_[b]) {
      const std::size_t k = static_cast<std::size_t>(pf.components(n));
      st.old.push_back(pf.old(n) + k * bt.begin);
      st.now.push_back(pf.data(n) + k * bt.begin);
    }
    StressUpdateOutput o;
    o.stress = sigma + 9 * bt.begin;
    o.waveSpeed = c + bt.begin;
    o.viscosity = nu + bt.begin;
    o.dissipation = diss + bt.begin;
    o.energy = W + bt.begin;
    bt.model->update(in, st, o);
  }
  // Artificial viscosity (eqs. 32-34): in compression, Delta nu = max(0, 3/4 h rho (c1 c - c2 Delta u) - nu) with
  // Delta u = h tr(d) = h log(det dF) / dt, added as the viscous stress 2 Delta nu d (all of d: it must damp the
  // volumetric ringing that compression excites).
  StressReport rep;
  const std::size_t np = static_cast<std::size_t>(d.numPoints());
  for (std::size_t p = 0; p < np; ++p) {
    if (s_.artificialViscosity) {
      const double* f = dF + 9 * p;
      const double J = f[0] * (f[4] * f[8] - f[5] * f[7]) - f[1] * (f[3] * f[8] - f[5] * f[6]) +
                       f[2] * (f[3] * f[7] - f[4] * f[6]);
      const double h = d.mpSpacing[p];
      const double du = h * std::log(J) / dt;
      if (du < 0) {
        const double dnu = std::max(0.0, 0.75 * h * d.mpDensity[p] * (s_.c1 * c[p] - s_.c2 * du) - nu[p]);
        if (dnu > 0) {
          double e[9];  // log(dF dF^T) / 2, the incremental Hencky strain; its rate is d (eq. 34)
          strain::store(strain::henckyStrain(strain::load(f)), e);
          double dd = 0;
          for (int k = 0; k < 9; ++k) {
            sigma[9 * p + k] += 2.0 * dnu * e[k] / dt;
            dd += e[k] * e[k];
          }
          nu[p] += dnu;
          diss[p] += 2.0 * dnu * dd / (dt * dt);
        }
      }
    }
    bool ok = std::isfinite(c[p]) && c[p] > 0;
    for (int k = 0; k < 9 && ok; ++k) ok = std::isfinite(sigma[9 * p + k]);
    if (!ok && rep.badPoint < 0) rep.badPoint = static_cast<long long>(d.mpGid[p]);
  }
  return rep;
}

namespace {
// The smallest value over the ranks and the smallest global id attaining it (the same on every rank).
double globalMinWithId(const Teuchos::Comm<int>& comm, double value, long long id, long long& globalId) {
  double g = value;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, value, Teuchos::outArg(g));
  long long w = (value == g) ? id : std::numeric_limits<long long>::max();
  globalId = w;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, w, Teuchos::outArg(globalId));
  return g;
}
}  // namespace

double ExplicitMechanics::stableStep(const LocalDiscretization& d, const PointFields& pf, const Teuchos::Comm<int>& comm,
                                     double* bound, long long* limitingPoint) const {
  const double* c = pf.data("wave_speed");
  const double* nu = pf.data("viscosity");
  double best = std::numeric_limits<double>::max();
  long long who = -1;
  for (LO p = 0; p < d.numPoints(); ++p) {
    const double h = d.mpSpacing[p];
    const double dtp = h / (c[p] + 2.0 * nu[p] / (d.mpDensity[p] * h));
    if (dtp < best) {
      best = dtp;
      who = static_cast<long long>(d.mpGid[p]);
    }
  }
  long long gw = -1;
  const double g = globalMinWithId(comm, best, who, gw);
  if (bound) *bound = g;
  if (limitingPoint) *limitingPoint = gw;
  return s_.safety * g;
}

void ExplicitMechanics::addNodalStiffness(const LocalDiscretization& d, const PointFields& pf, const std::int64_t* off,
                                          const LO* nodes, const double* grad, double* rows) const {
  const double* sigma = pf.data("stress");
  const double* c = pf.data("wave_speed");
  const double* nu = pf.data("viscosity");
  for (LO p = 0; p < d.numPoints(); ++p) {
    double sumG = 0;
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const double* g = grad + 3 * e;
      sumG += std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    }
    const double* s = sigma + 9 * p;
    double s2 = 0;
    for (int k = 0; k < 9; ++k) s2 += s[k] * s[k];
    const double V = d.mpVolume[p];
    const double k = V * (d.mpDensity[p] * c[p] * c[p] + std::sqrt(s2)) * sumG;
    const double v = V * 2.0 * nu[p] * sumG;
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const double* g = grad + 3 * e;
      const double ga = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      rows[2 * nodes[e]] += k * ga;
      rows[2 * nodes[e] + 1] += v * ga;
    }
  }
}

double ExplicitMechanics::nodalStableStep(std::size_t numOwned, const double* mass, const double* rows, const GO* gid,
                                          const unsigned char* fixed, const Teuchos::Comm<int>& comm, double* bound,
                                          long long* limitingNode) const {
  double best = std::numeric_limits<double>::max();
  long long who = -1;
  for (std::size_t a = 0; a < numOwned; ++a) {
    const double m = mass[a];
    if (!(m > 0) || (fixed && fixed[a])) continue;
    const double dta = 2.0 / (std::sqrt(rows[2 * a] / m) + rows[2 * a + 1] / m);
    if (dta < best) {
      best = dta;
      who = static_cast<long long>(gid[a]);
    }
  }
  long long gw = -1;
  const double g = globalMinWithId(comm, best, who, gw);
  if (bound) *bound = g;
  if (limitingNode) *limitingNode = gw;
  return s_.nodalSafety * g;
}

void ExplicitMechanics::addInternalForces(const LocalDiscretization& d, const PointFields& pf, const std::int64_t* off,
                                          const LO* nodes, const double* grad, double* force) const {
  const double* sigma = pf.data("stress");
  for (LO p = 0; p < d.numPoints(); ++p) {
    const double V = d.mpVolume[p];
    const double* s = sigma + 9 * p;
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const double* g = grad + 3 * e;
      double* f = force + 3 * static_cast<std::size_t>(nodes[e]);
      f[0] -= V * (s[0] * g[0] + s[1] * g[1] + s[2] * g[2]);
      f[1] -= V * (s[3] * g[0] + s[4] * g[1] + s[5] * g[2]);
      f[2] -= V * (s[6] * g[0] + s[7] * g[1] + s[8] * g[2]);
    }
  }
}

double ExplicitMechanics::storedEnergy(const LocalDiscretization& d, const PointFields& pf,
                                       const Teuchos::Comm<int>& comm) const {
  const double* W = pf.data("stored_energy_density");
  double e = 0, g = 0;
  for (LO p = 0; p < d.numPoints(); ++p) e += d.mpVolume0[p] * W[p];
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, e, Teuchos::outArg(g));
  return g;
}

}  // namespace hotm
