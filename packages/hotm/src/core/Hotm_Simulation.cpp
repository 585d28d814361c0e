#include "core/Hotm_Simulation.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numeric>
#include <set>
#include <sstream>

#include "boundary/Hotm_HeatFlux.hpp"
#include "boundary/Hotm_SurfaceTriangles.hpp"
#include "boundary/Hotm_Traction.hpp"
#include "core/Hotm_Initialize.hpp"
#include "core/Hotm_Signals.hpp"
#include "io/Hotm_Output.hpp"
#include "io/Hotm_RunDirectory.hpp"
#include "materials/Hotm_Material.hpp"
#include "mesh/Hotm_GeometrySource.hpp"
#include "mesh/Hotm_MeshCheck.hpp"
#include "mesh/Hotm_MeshQuality.hpp"
#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "contact/Hotm_BodyContact.hpp"
#include "mechanics/Hotm_ExplicitMechanics.hpp"
#include "mechanics/Hotm_OtmKinematics.hpp"
#include "materials/Hotm_StressModel.hpp"
#include "thermal/Hotm_SymmetricCorrection.hpp"
#include "parallel/Hotm_Collective.hpp"
#include "parallel/Hotm_GhostLayer.hpp"
#include "thermal/Hotm_EnthalpyTransfer.hpp"
#include "thermal/Hotm_SubstepControl.hpp"
#include "thermal/Hotm_ThermalSolver.hpp"
#include "analysis/Hotm_MeltPool.hpp"
#include "io/Hotm_InputReader.hpp"
#include "analysis/Hotm_Probes.hpp"
#include "parallel/Hotm_NodalFields.hpp"
#include "parallel/Hotm_Partitioner.hpp"

namespace hotm {

namespace {

std::string sci(double v, int prec = 3) {
  std::ostringstream os;
  os << std::scientific << std::setprecision(prec) << v;
  return os.str();
}

// 'a', 'b', 'c': the names an input may use, for the "allowed" line of an error.
std::string quotedList(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", '" : "'") + names[i] + "'";
  return s;
}

std::string fixed(double v, int prec = 2) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(prec) << v;
  return os.str();
}

// A module list given by "File" alone (a material, a stress model) is read from that file: a <ParameterList>
// with the module's parameters, such as xml_inputs/materials/Ti-6Al-4V.xml. Returns whether it was.
bool readListFromFile(Teuchos::ParameterList& parent, const std::string& name, const InputContext& mc,
                      const Teuchos::Comm<int>& comm, const std::string& what, std::string& path) {
  if (!parent.isSublist(name) || !parent.sublist(name).isParameter("File")) return false;
  Teuchos::ParameterList& ml = parent.sublist(name);
  if (!ml.isType<std::string>("File"))
    throw InputError(mc, "File", "is not a string", "the path of a " + what + " XML file");
  if (ml.numParams() != 1)
    throw InputError(mc, "File", "is given together with other parameters",
                     "either \"File\" alone (the " + what + "'s parameters are read from it) or the parameters themselves");
  path = mc.resolve(ml.get<std::string>("File"));
  Teuchos::RCP<Teuchos::ParameterList> loaded;
  try {
    loaded = readInputFile(path, comm);
  } catch (const Error& e) {
    // Keep the reader's "problem:" line; the rest repeats the file's name.
    std::string why = e.what();
    const std::size_t k = why.find("problem:");
    if (k != std::string::npos) {
      why = why.substr(k + 8, why.find('\n', k) == std::string::npos ? std::string::npos : why.find('\n', k) - k - 8);
      why = why.substr(std::min(why.size(), why.find_first_not_of(' ')));
    }
    throw InputError(mc, "File", "'" + path + "' cannot be read: " + why,
                     "the path of a " + what + " XML file, absolute or relative to the input file's directory");
  }
  if (loaded->isParameter("File"))
    throw InputError(InputContext{path, {loaded->name()}}, "File", "a " + what + " file may not point to another file",
                     "the " + what + "'s parameters");
  ml.remove("File");
  ml.setParameters(*loaded);
  return true;
}

std::shared_ptr<ParameterSchema> regionSchema() {
  auto s = std::make_shared<ParameterSchema>("A region: its material and initial state.");
  s->addString("Material", "Name of a sublist of \"Materials\".").isRequired().nonEmpty();
  s->addDouble("Initial Temperature", 293.15, "Initial temperature of the region's nodes.", "K").positive();
  s->addString("Stress Model", "Name of a sublist of \"Stress Models\" (required with \"Mechanics\").").nonEmpty();
  s->addDoubleArray("Initial Velocity", {0, 0, 0}, "Initial velocity of the region's nodes (with \"Mechanics\").", "m/s")
      .lengthAtLeast(3);
  s->addDoubleArray("Initial Velocity Gradient", {0, 0, 0, 0, 0, 0, 0, 0, 0},
                    "An affine initial velocity v(X) = Initial Velocity + G X at each node's reference position X: "
                    "the 9 entries of G row by row, G_ij = dv_i/dX_j (with \"Mechanics\").", "1/s")
      .lengthAtLeast(9);
  return s;
}

std::shared_ptr<ParameterSchema> makeSchema() {
  auto top = std::make_shared<ParameterSchema>("The whole input: <ParameterList name=\"HOTM\">.");

  auto plugins = std::make_shared<ParameterSchema>("User plugin libraries, loaded before the input is validated.");
  plugins->addStringArray("Libraries", {}, "Shared libraries (.so) to load, each built against HOTM with find_package(HOTM); "
                                           "a path relative to the input file's directory, an absolute path, or a bare "
                                           "library name found by the dynamic loader.");
  top->addSublist("Plugins", plugins);

  auto geometry = std::make_shared<ParameterSchema>("The bodies to mesh; each sublist is one geometry source.");
  geometry->allowNamedSublists("one per geometry source; the sublist name is the region name of a generated body; each has a \"Type\" from the Geometry registry");
  geometry->addBool("Bodies May Overlap", false, "Accept bodies that overlap (a node or element centroid of one strictly "
                    "inside another): their overlap is then counted twice in mass and heat capacity. Without it "
                    "overlapping bodies are an input error; bodies that only touch never are.");
  geometry->addDouble("Minimum Element Quality", 1e-3, "The smallest radius ratio 3 r_in / R_circ (1 for a regular "
                      "tetrahedron, 0 for a flat one) a tetrahedron may have: a sliver below it makes shape-function "
                      "gradients ~1/q times larger than its neighbours' and the thermal solve's coarse space singular.",
                      "-").nonNegative().atMost(1.0);
  top->addSublist("Geometry", geometry, true);

  auto materials = std::make_shared<ParameterSchema>("Materials, referenced by name from \"Regions\".");
  materials->allowNamedSublists("one per material, named as \"Regions\" refer to it; each has a \"Type\" from the Material registry, "
                                "or only a string \"File\": the path (relative to the input file's directory) of an XML file whose "
                                "<ParameterList> holds the material's parameters, such as xml_inputs/materials/Ti-6Al-4V.xml");
  top->addSublist("Materials", materials, true);

  auto stressModels = std::make_shared<ParameterSchema>("Stress models (mechanics), referenced by name from \"Regions\".");
  stressModels->allowNamedSublists("one per stress model; each has a \"Type\" from the Stress Model registry, or only a "
                                   "string \"File\": the path (relative to the input file's directory) of an XML file "
                                   "whose <ParameterList> holds the model's parameters, such as "
                                   "xml_inputs/materials/Ti-6Al-4V_mechanics.xml");
  top->addSublist("Stress Models", stressModels);
  top->addSublist("Mechanics", std::make_shared<ParameterSchema>(MechanicsSettings::schema()));

  auto regions = std::make_shared<ParameterSchema>("Maps each mesh region (a generated body's sublist name, or a Gmsh physical volume) to a material and initial state.");
  regions->allowNamedSublists("one per region of the mesh", regionSchema());
  top->addSublist("Regions", regions, true);

  auto tractions = std::make_shared<ParameterSchema>("Surface tractions.");
  tractions->allowNamedSublists("each with a \"Type\" from the Traction registry");
  top->addSublist("Tractions", tractions);

  auto fluxes = std::make_shared<ParameterSchema>("Thermal loads: surface heat fluxes, prescribed temperatures, "
                                                  "volumetric sources.");
  fluxes->allowNamedSublists("each with a \"Type\" from the Heat Flux registry");
  top->addSublist("Heat Fluxes", fluxes);

  auto time = std::make_shared<ParameterSchema>("Time stepping.");
  time->addDouble("Final Time", "Simulated time at which the run ends.", "s").isRequired().nonNegative();
  time->addDouble("Time Step", "Time step size (with Adaptive: the first step and, unless Maximum Time Step is "
                  "given, the largest).", "s").isRequired().positive();
  time->addInt("Maximum Steps", 100000000, "The run stops after this many steps even if Final Time is not reached.").positive();
  time->addBool("Adaptive", false, "Adapt the step to the thermal solution: a step whose largest nodal temperature "
                "change exceeds Maximum Temperature Change, or whose Newton or Krylov solve fails, is redone in "
                "smaller thermal sub-steps on the same geometry; the next step's size follows from the change "
                "measured. Without it a failed thermal step stops the run.");
  time->addDouble("Maximum Temperature Change", 50.0, "Adaptive: the largest nodal temperature change allowed in "
                  "one (sub-)step.", "K").positive();
  time->addDouble("Minimum Time Step", "Adaptive: the run stops when a (sub-)step smaller than this would be "
                  "needed. Default: Time Step / 1e4.", "s").positive();
  time->addDouble("Maximum Time Step", "Adaptive: the largest step. Default: Time Step.", "s").positive();
  time->addDouble("Growth Factor", 1.5, "Adaptive: the largest ratio of a step to the previous one.", "-").atLeast(1.0);
  top->addSublist("Time", time, true);

  auto motion = std::make_shared<ParameterSchema>(
      "A prescribed motion of all nodes, x(t) = c + R(omega t)(I + G t)(X - c) + v t (exact, not integrated): "
      "a kinematic driver for checking the meshfree discretization, the OTM update, the output and the parallel "
      "distribution until the mechanics solver exists.");
  motion->addDoubleArray("Velocity", {0, 0, 0}, "Translation velocity v.", "m/s").lengthAtLeast(3);
  motion->addDoubleArray("Angular Velocity", {0, 0, 0}, "Angular velocity vector omega (axis times rate).", "rad/s").lengthAtLeast(3);
  motion->addDoubleArray("Center", {0, 0, 0}, "Centre of rotation c.", "m").lengthAtLeast(3);
  motion->addDoubleArray("Stretch Rate", {0, 0, 0, 0, 0, 0, 0, 0, 0},
                         "Rate G of a homogeneous deformation, row-major 3x3: x = c + R(omega t)(I + G t)(X - c) + v t; "
                         "the exact deformation gradient is R(omega t)(I + G t).", "1/s").lengthAtLeast(9);
  top->addSublist("Prescribed Motion", motion);

  top->addSublist("Meshfree", std::make_shared<ParameterSchema>(MeshfreeParameters::schema()));
  top->addSublist("Thermal Solver", std::make_shared<ParameterSchema>(ThermalSolver::schema()));
  top->addSublist("Melt Pool", MeltPoolAnalysis::schema());

  auto output = std::make_shared<ParameterSchema>("Where and how results are written.");
  output->addString("Run Directory", "hotm_run", "Directory for this run's results, relative to the working directory. It must not exist unless Overwrite is true.").nonEmpty();
  output->addBool("Overwrite", false, "Replace an existing run directory that HOTM wrote earlier (never a directory HOTM did not create).");
  output->addInt("Status Interval", 0, "Print a status line every this many steps (0: automatic, about 20 lines per run).").nonNegative();
  output->addInt("Time History Interval", 1, "Append a row to time_history.csv every this many steps.").positive();
  output->allowNamedSublists("field writers, each with a \"Type\" from the Output registry; without any, one \"fields\" writer of Type \"XDMF\" is used");
  top->addSublist("Output", output);

  auto checkpoint = std::make_shared<ParameterSchema>(
      "Checkpoints for restarting the run (hotm --restart RUN_DIR; docs/restart.md), written into "
      "<Run Directory>/checkpoints. A checkpoint is also written at the end of the run and when the run is "
      "stopped by SIGTERM or SIGINT, or asked by SIGUSR1.");
  checkpoint->addInt("Step Interval", 0, "Write a checkpoint every this many steps (0: not by steps).").nonNegative();
  checkpoint->addDouble("Wall Time Interval", 0.0, "Write a checkpoint whenever this much wall-clock time has passed "
                        "since the last one (0: not by time).", "s").nonNegative();
  checkpoint->addInt("Keep", 2, "Keep the newest this many checkpoints; older ones are removed.").positive();
  checkpoint->addBool("At End", true, "Write a checkpoint when the run ends (a restart can then extend Final Time).");
  top->addSublist("Checkpoint", checkpoint);
  return top;
}

}  // namespace

std::shared_ptr<const ParameterSchema> Simulation::schema() {
  static std::shared_ptr<const ParameterSchema> s = makeSchema();
  return s;
}

struct Simulation::Motion {
  double v[3] = {0, 0, 0}, w[3] = {0, 0, 0}, c[3] = {0, 0, 0}, G[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  // Rotation matrix for angle |w| t about w (Rodrigues).
  void rotation(double t, double R[3][3]) const {
    const double wn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R[i][j] = i == j ? 1.0 : 0.0;
    if (wn == 0) return;
    const double k[3] = {w[0] / wn, w[1] / wn, w[2] / wn}, th = wn * t, s = std::sin(th), cth = std::cos(th);
    const double K[3][3] = {{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double kk = 0;
        for (int m = 0; m < 3; ++m) kk += K[i][m] * K[m][j];
        R[i][j] += s * K[i][j] + (1 - cth) * kk;
      }
  }
};

InputContext Simulation::ctx(const std::string& list) const {
  InputContext c{inputPath_, {"HOTM"}};
  if (!list.empty()) c.path.push_back(list);
  return c;
}

Simulation::Simulation(Teuchos::RCP<Teuchos::ParameterList> input, const std::string& inputPath,
                       const std::string& inputText, Teuchos::RCP<const Teuchos::Comm<int>> comm,
                       const std::string& restartDirectory)
    : input_(input), inputPath_(inputPath), inputText_(inputText), comm_(comm), log_(comm->getRank() == 0) {
  PhaseTimer::Scope scope(timer_, "input");
  Teuchos::ParameterList& top = *input_;
  const InputContext topCtx = ctx("");
  const std::string baseDir = std::filesystem::path(inputPath_).parent_path().string();

  // 1. Plugins first: they add Types the rest of the input may use.
  if (top.isSublist("Plugins")) {
    Teuchos::ParameterList& pl = top.sublist("Plugins");
    schema()->sublistSchema("Plugins")->validate(pl, ctx("Plugins"));
    for (const std::string& lib : pl.get<Teuchos::Array<std::string>>("Libraries")) {
      // dlopen can fail on one rank only (a node without the file): agree, so that all ranks stop together.
      ExitCode code = ExitCode::Success;
      std::string err;
      try {
        plugins_.push_back(loadPlugin(lib, baseDir.empty() ? "." : baseDir, ctx("Plugins"), "Libraries"));
      } catch (const Error& e) {
        code = e.code();
        err = e.what();
      }
      agreeOnError(*comm_, code, err);
    }
  } else if (top.isParameter("Plugins")) {
    throw InputError(topCtx, "Plugins", "must be a sublist", "<ParameterList name=\"Plugins\">");
  }

  // 2. The fixed structure (depth 0 plus fixed sublists), then each module's own list. Optional sublists are
  //    filled with defaults by the validation, so note first which ones the user wrote.
  const bool thermalOn = top.isSublist("Thermal Solver");
  const bool meltPoolOn = top.isSublist("Melt Pool");
  const bool mechanicsOn = top.isSublist("Mechanics");
  const bool hadMotion = top.isSublist("Prescribed Motion");
  schema()->validate(top, topCtx);
  if (meltPoolOn && !thermalOn)
    throw InputError(ctx("Melt Pool"), "", "melt-pool metrics are asked for but there is no \"Thermal Solver\" list, so no "
                     "temperature is computed", "add <ParameterList name=\"Thermal Solver\"/> or remove \"Melt Pool\"");
  if (meltPoolOn) meltPool_ = std::make_unique<MeltPoolAnalysis>(top.sublist("Melt Pool"), ctx("Melt Pool"));
  if (thermalOn) {
    try {
      thermal_ = std::make_unique<ThermalSolver>(top.sublist("Thermal Solver"));
    } catch (const std::invalid_argument& e) {
      throw InputError(ctx("Thermal Solver").child("Linear Solver"), "", e.what(), "");
    }
  }

  for (auto it = top.sublist("Geometry").begin(); it != top.sublist("Geometry").end(); ++it) {
    if (!top.sublist("Geometry").entry(it).isList()) continue;  // "Bodies May Overlap", "Minimum Element Quality"
    const std::string name = top.sublist("Geometry").name(it);
    geometry_.emplace_back(name, Registry<GeometrySource>::instance().create(top.sublist("Geometry").sublist(name),
                                                                            ctx("Geometry").child(name)));
  }
  if (geometry_.empty())
    throw InputError(ctx("Geometry"), "", "no geometry given", "at least one sublist with a \"Type\" such as 'Box', 'Sphere', 'Filleted Cube' or 'Gmsh File'");

  Teuchos::ParameterList& mats = top.sublist("Materials");
  for (auto it = mats.begin(); it != mats.end(); ++it) {
    const std::string name = mats.name(it);
    std::string path;
    if (readListFromFile(mats, name, ctx("Materials").child(name), *comm_, "material", path))
      materialFiles_.push_back("material '" + name + "' read from " + path);
    materialNames_.push_back(name);
    materials_.push_back(Registry<Material>::instance().create(mats.sublist(name), ctx("Materials").child(name)));
  }
  if (materials_.empty())
    throw InputError(ctx("Materials"), "", "no material given", "at least one sublist with a \"Type\" from the Material registry");

  Teuchos::ParameterList& regs = top.sublist("Regions");
  for (auto it = regs.begin(); it != regs.end(); ++it) {
    const std::string name = regs.name(it);
    Teuchos::ParameterList& r = regs.sublist(name);
    const std::string m = r.get<std::string>("Material");
    if (std::find(materialNames_.begin(), materialNames_.end(), m) == materialNames_.end()) {
      const std::string known = quotedList(materialNames_);
      const std::string hint = closestMatch(m, materialNames_);
      throw InputError(ctx("Regions").child(name), "Material",
                       "no material named '" + m + "' in \"Materials\"" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
                       "one of " + known);
    }
  }

  // Stress models and mechanics: every region names a model when "Mechanics" is on.
  Teuchos::ParameterList& sms = top.sublist("Stress Models");
  for (auto it = sms.begin(); it != sms.end(); ++it) {
    const std::string name = sms.name(it);
    std::string path;
    if (readListFromFile(sms, name, ctx("Stress Models").child(name), *comm_, "stress model", path))
      materialFiles_.push_back("stress model '" + name + "' read from " + path);
    stressModelNames_.push_back(name);
    stressModels_.push_back(Registry<StressModel>::instance().create(sms.sublist(name), ctx("Stress Models").child(name)));
  }
  if (mechanicsOn) {
    mech_ = std::make_unique<ExplicitMechanics>(MechanicsSettings::fromList(top.sublist("Mechanics"), ctx("Mechanics")));
    for (auto it = regs.begin(); it != regs.end(); ++it) {
      const std::string name = regs.name(it);
      const Teuchos::ParameterList& r = regs.sublist(name);
      const std::string known = quotedList(stressModelNames_);
      if (!r.isParameter("Stress Model"))
        throw InputError(ctx("Regions").child(name), "Stress Model", "missing: \"Mechanics\" is on, so every region needs a stress model",
                         stressModelNames_.empty() ? "a \"Stress Models\" list and a \"Stress Model\" name here"
                                                   : "one of " + known);
      const std::string m = r.get<std::string>("Stress Model");
      const auto at = std::find(stressModelNames_.begin(), stressModelNames_.end(), m);
      if (at == stressModelNames_.end()) {
        const std::string hint = closestMatch(m, stressModelNames_);
        throw InputError(ctx("Regions").child(name), "Stress Model",
                         "no stress model named '" + m + "' in \"Stress Models\"" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
                         known.empty() ? "a \"Stress Models\" list with a sublist of that name" : "one of " + known);
      }
      // A region that starts above its material's solidus needs a model that can carry a liquid.
      const Material& mat = *materials_[std::find(materialNames_.begin(), materialNames_.end(), r.get<std::string>("Material")) - materialNames_.begin()];
      const StressModel& sm = *stressModels_[at - stressModelNames_.begin()];
      if (mat.meltingTemperature() > 0 && r.get<double>("Initial Temperature") > mat.solidusTemperature() && !sm.supportsLiquid())
        throw InputError(ctx("Regions").child(name), "Stress Model",
                         "the region starts at " + fixed(r.get<double>("Initial Temperature"), 1) + " K, above the solidus (" +
                             fixed(mat.solidusTemperature(), 1) + " K) of its material, but the stress model '" + m +
                             "' has no liquid viscosity",
                         "a model that carries a liquid ('Newtonian Liquid' or 'Phase Aware' with a liquid viscosity), or an initial "
                         "temperature below the solidus");
    }
  } else {
    if (!stressModels_.empty())
      throw InputError(ctx("Stress Models"), "", "stress models are given but there is no \"Mechanics\" list, so nothing moves",
                       "add <ParameterList name=\"Mechanics\"/> or remove \"Stress Models\"");
    for (auto it = regs.begin(); it != regs.end(); ++it)
      if (regs.sublist(regs.name(it)).isParameter("Stress Model"))
        throw InputError(ctx("Regions").child(regs.name(it)), "Stress Model", "is given but there is no \"Mechanics\" list",
                         "add <ParameterList name=\"Mechanics\"/> or remove the parameter");
  }
  if (mechanicsOn && top.sublist("Prescribed Motion").numParams() > 0 && hadMotion)
    throw InputError(ctx("Prescribed Motion"), "", "a prescribed motion and \"Mechanics\" both move the nodes",
                     "one of the two");

  Teuchos::ParameterList& trs = top.sublist("Tractions");
  for (auto it = trs.begin(); it != trs.end(); ++it)
    tractions_.push_back(Registry<Traction>::instance().create(trs.sublist(trs.name(it)), ctx("Tractions").child(trs.name(it))));
  Teuchos::ParameterList& hfs = top.sublist("Heat Fluxes");
  for (auto it = hfs.begin(); it != hfs.end(); ++it) {
    heatFluxes_.push_back(Registry<HeatFlux>::instance().create(hfs.sublist(hfs.name(it)), ctx("Heat Fluxes").child(hfs.name(it))));
    heatFluxNames_.push_back(hfs.name(it));
  }
  for (const auto& f : heatFluxes_) prescribedT_ = prescribedT_ || f->prescribesTemperature();
  moduleHeatIntegral_.assign(heatFluxes_.size(), 0.0);
  pointSources_ = !heatFluxes_.empty();
  if (!heatFluxes_.empty() && !thermalOn) {
    std::string first = hfs.name(hfs.begin());
    throw InputError(ctx("Heat Fluxes").child(first), "Type",
                     "a thermal load is given but there is no \"Thermal Solver\" list, so no temperature is computed",
                     "add <ParameterList name=\"Thermal Solver\"/> (defaults) or remove the \"Heat Fluxes\" list");
  }

  Teuchos::ParameterList& out = top.sublist("Output");
  bool anyWriter = false;
  for (auto it = out.begin(); it != out.end(); ++it) anyWriter = anyWriter || out.entry(it).isList();
  if (!anyWriter) out.sublist("fields").set("Type", std::string("XDMF"));
  for (auto it = out.begin(); it != out.end(); ++it) {
    if (!out.entry(it).isList()) continue;
    const std::string name = out.name(it);
    checkOutputName(name, ctx("Output").child(name));  // it names the writer's files
    outputs_.emplace_back(name, Registry<Output>::instance().create(out.sublist(name), ctx("Output").child(name)));
  }
  runDir_ = out.get<std::string>("Run Directory");
  overwrite_ = out.get<bool>("Overwrite");
  statusInterval_ = out.get<int>("Status Interval");

  const Teuchos::ParameterList& time = top.sublist("Time");
  finalTime_ = time.get<double>("Final Time");
  timeStep_ = time.get<double>("Time Step");
  maxSteps_ = time.get<int>("Maximum Steps");
  adaptive_ = time.get<bool>("Adaptive");
  maxChange_ = time.get<double>("Maximum Temperature Change");
  minDt_ = time.isParameter("Minimum Time Step") ? time.get<double>("Minimum Time Step") : timeStep_ * 1e-4;
  maxDt_ = time.isParameter("Maximum Time Step") ? time.get<double>("Maximum Time Step") : timeStep_;
  growth_ = time.get<double>("Growth Factor");
  if (adaptive_ && !(minDt_ <= timeStep_ && timeStep_ <= maxDt_))
    throw InputError(ctx("Time"), "Minimum Time Step",
                     "Minimum Time Step " + sci(minDt_) + " s, Time Step " + sci(timeStep_) + " s and Maximum Time Step " +
                         sci(maxDt_) + " s are not in order",
                     "Minimum Time Step <= Time Step <= Maximum Time Step");
  if (adaptive_ && !top.isSublist("Thermal Solver"))
    throw InputError(ctx("Time"), "Adaptive", "is true but there is no \"Thermal Solver\" list to adapt to",
                     "false, or add a \"Thermal Solver\" list");

  connectivity_ = std::make_unique<MeshfreeConnectivity>(MeshfreeParameters::fromList(top.sublist("Meshfree")));
  motion_ = std::make_unique<Motion>();
  const Teuchos::ParameterList& mo = top.sublist("Prescribed Motion");
  for (const char* key : {"Velocity", "Angular Velocity", "Center"}) {
    const auto& a = mo.get<Teuchos::Array<double>>(key);
    if (a.size() != 3)
      throw InputError(ctx("Prescribed Motion"), key, "has " + std::to_string(a.size()) + " entries", "exactly 3 entries (x, y, z)");
  }
  if (mo.get<Teuchos::Array<double>>("Stretch Rate").size() != 9)
    throw InputError(ctx("Prescribed Motion"), "Stretch Rate",
                     "has " + std::to_string(mo.get<Teuchos::Array<double>>("Stretch Rate").size()) + " entries",
                     "exactly 9 entries, row-major");
  for (int k = 0; k < 9; ++k) motion_->G[k] = mo.get<Teuchos::Array<double>>("Stretch Rate")[k];
  for (int c = 0; c < 3; ++c) {
    motion_->v[c] = mo.get<Teuchos::Array<double>>("Velocity")[c];
    motion_->w[c] = mo.get<Teuchos::Array<double>>("Angular Velocity")[c];
    motion_->c[c] = mo.get<Teuchos::Array<double>>("Center")[c];
  }
  const Teuchos::ParameterList& ck = top.sublist("Checkpoint");
  checkpointEvery_ = ck.get<int>("Step Interval");
  checkpointWall_ = ck.get<double>("Wall Time Interval");
  checkpointKeep_ = ck.get<int>("Keep");
  checkpointAtEnd_ = ck.get<bool>("At End");
  if (restartDirectory.empty()) {
    // The run directory is checked now (on rank 0), so that a bad one fails before any work.
    runOnRoot(*comm_, [&] { checkRunDirectory(runDir_, overwrite_, ctx("Output"), ctx("Output").file); });
    return;
  }
  // A restart: the newest whole checkpoint of the run, and an input that changes only what a restart may change.
  std::string info;
  runOnRoot(*comm_, [&] {
    restartFrom_ = latestCheckpoint(restartDirectory + "/checkpoints");
    if (restartFrom_.empty())
      throw Error(ExitCode::Input, formatFileError("restart", restartDirectory, "no checkpoint in " + restartDirectory +
                                                   "/checkpoints (a run writes one at its end, on SIGTERM/SIGINT/SIGUSR1 "
                                                   "and as \"Checkpoint\" asks)"));
    checkRestartInput(readCheckpointInfo(restartFrom_));
  });
  broadcastString(*comm_, restartFrom_);
}

Simulation::~Simulation() = default;

void Simulation::setup() {
  GlobalDiscretization global;
  std::vector<int> nodePart;
  {
    PhaseTimer::Scope scope(timer_, "geometry and mesh");
    runOnRoot(*comm_, [&] {
      TetMesh mesh;
      const Teuchos::ParameterList& geo = input_->sublist("Geometry");
      const double minQuality = geo.get<double>("Minimum Element Quality");
      std::vector<TetMesh> parts;
      for (const auto& g : geometry_) {
        TetMesh part = g.second->build(g.first, ctx("Geometry").child(g.first));
        checkTetMesh(part, "geometry '" + g.first + "'");
        for (const auto& line : part.report) meshReport_.push_back("geometry '" + g.first + "': " + line);
        part.report.clear();
        checkMeshQuality(part, "geometry '" + g.first + "'", minQuality, ctx("Geometry"), g.first);
        const MeshQualityStats q = meshQuality(part);
        if (q.worst < worstQuality_) worstQuality_ = q.worst, worstQualityBody_ = g.first;
        parts.push_back(std::move(part));
      }
      // Overlapping bodies would count their common volume twice (mass, heat capacity).
      if (!geo.get<bool>("Bodies May Overlap"))
        for (std::size_t i = 0; i < parts.size(); ++i) {
          // Within one geometry (a Gmsh file with two volumes meshed apart), then between geometries.
          const std::string w = bodiesOverlapWithin(parts[i]);
          if (!w.empty())
            throw InputError(ctx("Geometry"), "Bodies May Overlap",
                             "the geometry '" + geometry_[i].first + "' has overlapping bodies, " + w +
                                 "; their common volume would be counted twice (mass, heat capacity)",
                             "bodies that at most touch, or \"Bodies May Overlap\" = true if the overlap is meant");
          for (std::size_t j = i + 1; j < parts.size(); ++j) {
            const std::string o = bodiesOverlap(parts[i], geometry_[i].first, parts[j], geometry_[j].first);
            if (!o.empty())
              throw InputError(ctx("Geometry"), "Bodies May Overlap",
                               "the bodies '" + geometry_[i].first + "' and '" + geometry_[j].first + "' overlap: " + o +
                                   "; their common volume would be counted twice (mass, heat capacity)",
                               "bodies that at most touch, or \"Bodies May Overlap\" = true if the overlap is meant");
          }
        }
      for (auto& part : parts) mesh.append(part);
      // Every mesh region must be mapped, and every mapped region must exist.
      const Teuchos::ParameterList& regs = input_->sublist("Regions");
      std::set<std::string> inMesh(mesh.regionNames.begin(), mesh.regionNames.end());
      std::string meshList;
      for (const auto& r : mesh.regionNames) meshList += (meshList.empty() ? "'" : ", '") + r + "'";
      for (const auto& r : mesh.regionNames)
        if (!regs.isSublist(r))
          throw InputError(ctx("Regions"), r, "the mesh has a region '" + r + "' that \"Regions\" does not map to a material",
                           "a sublist per mesh region: " + meshList);
      for (auto it = regs.begin(); it != regs.end(); ++it)
        if (!inMesh.count(regs.name(it)))
          throw InputError(ctx("Regions"), regs.name(it), "no region of this name in the mesh", "the mesh regions " + meshList);
      global = discretize(mesh);
    });
  }
  {
    PhaseTimer::Scope scope(timer_, "partition and distribution");
    runOnRoot(*comm_, [&] { nodePart = partitionNodes(global.numNodes(), global.mpNodes, comm_->getSize()); });
    disc_ = distribute(comm_, global, nodePart);
  }
  // Materials and initial state.
  const Teuchos::ParameterList& regs = input_->sublist("Regions");
  std::vector<int> regionMaterial(disc_.regionNames.size());
  std::vector<double> regionT(disc_.regionNames.size());
  for (std::size_t r = 0; r < disc_.regionNames.size(); ++r) {
    const auto& rl = regs.sublist(disc_.regionNames[r]);
    regionMaterial[r] = static_cast<int>(std::find(materialNames_.begin(), materialNames_.end(),
                                                   rl.get<std::string>("Material")) - materialNames_.begin());
    regionT[r] = rl.get<double>("Initial Temperature");
  }
  const LO np = disc_.numPoints();
  pointMaterial_.resize(static_cast<std::size_t>(np));
  for (LO p = 0; p < np; ++p) {
    disc_.mpMaterial[p] = regionMaterial[disc_.mpRegion[p]];
    pointMaterial_[p] = materials_[disc_.mpMaterial[p]].get();
    disc_.mpDensity[p] = materials_[disc_.mpMaterial[p]]->referenceDensity();
    disc_.mpMass[p] = disc_.mpDensity[p] * disc_.mpVolume0[p];
  }

  fields_ = std::make_unique<NodalFields>(disc_);
  fields_->add("position", 3);
  fields_->add("displacement", 3);
  fields_->add("velocity", 3);
  fields_->add("temperature", 1);
  fields_->add("phase", 1);
  fields_->add("body_id", 1);
  fields_->add("mass", 1);
  if (!tractions_.empty()) {
    fields_->add("surface_curvature", 1);    // K = kappa_1 + kappa_2 (1/m), from a traction
    fields_->add("surface_area_vector", 3);  // the current b_a (m^2) on surface nodes, 0 elsewhere
  }
  {
    // Owned node state: position, temperature from the node's region, body id.
    auto x = fields_->owned("position").getLocalViewHost(Tpetra::Access::OverwriteAll);
    auto T = fields_->owned("temperature").getLocalViewHost(Tpetra::Access::OverwriteAll);
    auto b = fields_->owned("body_id").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < disc_.numOwnedNodes; ++i) {
      for (int c = 0; c < 3; ++c) x(i, c) = disc_.nodeX0[3 * i + c];
      T(i, 0) = regionT[disc_.nodeRegion[i]];
      b(i, 0) = disc_.nodeBody[i];
    }
  }
  for (const char* f : {"position", "temperature"}) fields_->updateGhosts(f);
  nodeMaterial_.resize(static_cast<std::size_t>(disc_.numOwnedNodes));
  for (LO i = 0; i < disc_.numOwnedNodes; ++i) nodeMaterial_[i] = regionMaterial[disc_.nodeRegion[i]];
  // Point fields: the discretization's geometry as views, then the state the stages compute. Output and restart
  // iterate them in this order.
  points_.resize(static_cast<std::size_t>(np));
  regionD_.assign(disc_.mpRegion.begin(), disc_.mpRegion.end());
  bodyD_.assign(disc_.mpBody.begin(), disc_.mpBody.end());
  materialD_.assign(disc_.mpMaterial.begin(), disc_.mpMaterial.end());
  const unsigned outRestart = kPointOutput | kPointRestart;
  points_.addView({"volume", 1, {}, outRestart, "m^3", "current volume"}, &disc_.mpVolume);
  points_.addView({"density", 1, {}, outRestart, "kg/m^3", "current density"}, &disc_.mpDensity);
  points_.addView({"mass", 1, {}, outRestart, "kg", "mass (constant)"}, &disc_.mpMass);
  points_.add({"temperature", 1, {0.0}, kPointOutput, "K", "interpolated from the nodes"});
  points_.add({"phase", 1, {0.0}, kPointOutput, "-", "1 at or above the melting temperature, else 0"});
  points_.add({"liquid_fraction", 1, {0.0}, kPointOutput, "-", "the material's liquid fraction at the point temperature"});
  points_.addView({"region", 1, {}, kPointOutput, "-", "region index"}, &regionD_);
  points_.addView({"body_id", 1, {}, kPointOutput, "-", "body index"}, &bodyD_);
  points_.addView({"material", 1, {}, kPointOutput, "-", "material index"}, &materialD_);
  points_.addView({"spacing", 1, {}, outRestart, "m", "point size h"}, &disc_.mpSpacing);
  points_.add({"support_nodes", 1, {0.0}, kPointOutput, "-", "nodes in the LME support"});
  points_.addView({"deformation_gradient", 9, {}, outRestart, "-", "F, row-major"}, &disc_.mpF);
  points_.addView({"position", 3, {}, kPointRestart, "m", "current position (the writers' geometry)"}, &disc_.mpX);
  points_.add({"lme_warm_start", 3, {0.0}, kPointRestart, "1/m",
               "the LME multipliers the last connectivity started from (a restart rebuilds it from them)"});
  surfaceNodeGid_.resize(disc_.surfaceNode.size());
  for (std::size_t k = 0; k < disc_.surfaceNode.size(); ++k) surfaceNodeGid_[k] = disc_.nodeGid[disc_.surfaceNode[k]];
  fields_->addState({"ghost_reference", 3,
                     [this](std::vector<double>& out) {
                       if (ghostReference_.size() == out.size()) out = ghostReference_;
                     },
                     [this](const std::vector<double>& in) { ghostReference_ = in; }});
  // The material points start at the tetrahedron barycentres; from here on the tets are dropped and the LME
  // connectivity, rebuilt every step, ties points and nodes.
  if (meltPool_) {  // before the first ghost rebuild: the tets' nodes are still overlap-local
    gatherOverlapPositions();
    std::vector<const Material*> mats;
    for (const auto& m : materials_) mats.push_back(m.get());
    meltPool_->setup(disc_, overlapX_.data(), mats, *comm_);
  }
  {
    // Body-aware supports (docs/contact.md): contact groups from the welded pairs, checked against the mesh.
    const MeshfreeParameters& mp = connectivity_->parameters();
    std::vector<int> groups;
    try {
      groups = contactGroups(disc_.numBodies, mp.weldedPairs, !mp.contact);
    } catch (const std::invalid_argument& e) {
      throw InputError(ctx("Meshfree"), "Welded Body Pairs", e.what(),
                       "pairs of two different body ids in 0.." + std::to_string(disc_.numBodies - 1) +
                           " (the output's body_id)");
    }
    if (std::any_of(groups.begin(), groups.end(), [&](int g) { return g != groups[0]; }))
      contact_ = std::make_unique<BodyContact>(groups, mp.contactDistance, disc_, *fields_, points_);
  }
  reconnect(0, true);
  if (mech_) {
    correctGradients();
    std::vector<double> xs;
    for (const auto& tr : tractions_) tr->checkGeometry(tractionState(xs), *comm_);
    setupMechanics();
    points_.addView({"mechanical_heat", 1, {}, kPointRestart, "J", "dissipated energy since the last thermal step"},
                    &mechHeat_);
    registerCorrectionRestart();
  }
  updateLoadGeometry(0);
  if (meltPool_) {
    points_.addView({"melted", 1, {}, kPointRestart, "-", "1 if the point has been liquid (melt-pool track)"},
                    &meltPool_->meltedState());
  }
  if (thermal_) thermal_->registerRestart(*fields_, restart_, disc_, *connectivity_);
  registerRestartState();
  checkProbes();

  const DistributionStats st = distributionStats(disc_);
  log_.line("HOTM " + version() + " on " + std::to_string(comm_->getSize()) + " MPI rank(s); input '" + inputPath_ + "'");
  for (const auto& pl : plugins_) {
    std::string t;
    for (const auto& s : pl.types) t += (t.empty() ? "" : ", ") + s;
    log_.line("  plugin " + pl.path + ": " + t);
  }
  for (const auto& m : materialFiles_) log_.line("  " + m);
  log_.line("  mesh: " + std::to_string(disc_.numGlobalNodes) + " nodes, " + std::to_string(disc_.numGlobalPoints) +
            " material points, " + std::to_string(disc_.numBodies) + " bodies, " +
            std::to_string(disc_.regionNames.size()) + " regions");
  for (const auto& line : meshReport_) log_.line("  " + line);
  log_.line("  mesh quality: worst element radius ratio 3 r_in / R_circ = " + fixed(worstQuality_, 4) + " (geometry '" +
            worstQualityBody_ + "'; Minimum Element Quality " + sci(input_->sublist("Geometry").get<double>("Minimum Element Quality"), 1) + ")");
  log_.line("  distribution: owned nodes per rank " + std::to_string(st.ownedNodesMin) + ".." +
            std::to_string(st.ownedNodesMax) + ", material points per rank " + std::to_string(st.pointsMin) + ".." +
            std::to_string(st.pointsMax) + ", ghost nodes in all " + std::to_string(st.ghostNodesTotal));
  setupDone_ = true;
}

void Simulation::reconnect(long long step, bool force) {
  // 0. The old connectivity's lumped enthalpy, for the conservative transfer of the temperatures (thermal/
  //    Hotm_EnthalpyTransfer.hpp); T^n-1 too when BDF2 will use it.
  const bool transfer = !force && thermal_ && connectivity_->offsets().size() > 1;
  if (transfer) transferEnthalpy(true);
  // 1. Ghost layer: all nodes within the largest support radius (plus a skin) of this rank's points. Re-found
  //    when some node has moved more than half the skin since the last time, or the supports grew past it.
  const MeshfreeParameters& mp = connectivity_->parameters();
  double hMax = 0;
  for (double h : disc_.mpSpacing) hMax = std::max(hMax, h);
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, hMax, Teuchos::outArg(hMax));
  const double skin = mp.ghostSkin * hMax;
  double rMax = 0;
  for (double h : disc_.mpSpacing) rMax = std::max(rMax, cutoffRadius(h, mp.lme));
  rMax = std::max(rMax, connectivity_->maxRadius());
  double moved = 0;
  {
    auto x = fields_->owned("position").getLocalViewHost(Tpetra::Access::ReadOnly);
    if (ghostReference_.size() != 3 * static_cast<std::size_t>(disc_.numOwnedNodes)) force = true;
    else
      for (LO i = 0; i < disc_.numOwnedNodes; ++i) {
        double d2 = 0;
        for (int c = 0; c < 3; ++c) d2 += (x(i, c) - ghostReference_[3 * i + c]) * (x(i, c) - ghostReference_[3 * i + c]);
        moved = std::max(moved, d2);
      }
  }
  moved = std::sqrt(moved);
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, moved, Teuchos::outArg(moved));
  int grow = rMax * mp.supportGrowth > ghostRadius_ - skin ? 1 : 0, anyGrow = 0;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, grow, Teuchos::outArg(anyGrow));
  const bool rebuilt = force || moved > 0.5 * skin || anyGrow;
  if (rebuilt) {
    PhaseTimer::Scope scope(timer_, "ghost layer");
    // Room for one support enlargement, so that a retry does not outgrow the layer.
    double r = rMax * mp.supportGrowth;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, r, Teuchos::outArg(r));
    ghostRadius_ = r + skin;
    rebuildGhostLayer(disc_, *fields_, ghostRadius_);
    surfaceFlag_.clear();  // overlap indices changed
    auto x = fields_->owned("position").getLocalViewHost(Tpetra::Access::ReadOnly);
    ghostReference_.resize(3 * static_cast<std::size_t>(disc_.numOwnedNodes));
    for (LO i = 0; i < disc_.numOwnedNodes; ++i)
      for (int c = 0; c < 3; ++c) ghostReference_[3 * i + c] = x(i, c);
    ++ghostRebuilds_;
  }

  // 2. Neighbour search and LME shape functions at the current positions.
  ConnectivityDiagnostics diag;
  {
    PhaseTimer::Scope scope(timer_, "neighbour search + LME");
    const LO nl = disc_.numOverlapNodes();
    // The kinematic update gathered the current positions already, unless the ghost layer changed since.
    if (rebuilt || overlapX_.size() != 3 * static_cast<std::size_t>(nl)) gatherOverlapPositions();
    // The warm start is restart state: a restart rebuilds this connectivity from the same start, bit for bit.
    std::vector<double>& lambda = connectivity_->multipliers();
    double* w = points_.data("lme_warm_start");
    const std::size_t n3 = 3 * static_cast<std::size_t>(disc_.numPoints());
    if (replaying_) lambda.assign(w, w + n3);
    else if (lambda.size() == n3) std::copy(lambda.begin(), lambda.end(), w);
    else std::fill(w, w + n3, 0.0);
    // Body-aware supports: seizures from the nodal velocities (all at rest without mechanics); a restart replays the saved ones.
    const ContactSupportInput* ci = contact_ ? &contact_->input(disc_, *fields_, points_, mech_ != nullptr, !replaying_) : nullptr;
    diag = connectivity_->rebuild(disc_.mpX.data(), disc_.mpSpacing.data(), disc_.mpGid.data(), disc_.mpGid.size(),
                                  overlapX_.data(), disc_.nodeGid.data(), static_cast<std::size_t>(nl), ci);
    connectedX_ = overlapX_;
  }
  if (step == 0) {
    // At set-up nothing has run: a point without shape functions is a problem of the input (a body too thin for
    // its elements, supports too small), named by its region, not an unstable run.
    std::string msg;
    if (diag.failedPoint >= 0) {
      std::string region = "?";
      for (std::size_t p = 0; p < disc_.mpGid.size(); ++p)
        if (static_cast<GO>(disc_.mpGid[p]) == diag.failedPoint) region = disc_.regionNames[disc_.mpRegion[p]];
      msg = formatFileError("input", inputPath_, "material point " + std::to_string(diag.failedPoint) + " of region '" +
                            region + "' has no valid LME shape functions at set-up (" + diag.failure + ")",
                            "elements small against each body (Geometry -> '" + region + "': Element Size, or the "
                            "mesh file), or larger supports (\"Support Retries\" up, \"Gamma\" down in \"Meshfree\")");
    }
    agreeOnError(*comm_, msg.empty() ? ExitCode::Success : ExitCode::Input, msg);
  }
  agreeOnError(*comm_, diag.failedPoint >= 0 ? ExitCode::Unstable : ExitCode::Success,
               diag.failedPoint >= 0 ? "run stopped at step " + std::to_string(step) + ": material point " +
                                           std::to_string(diag.failedPoint) + " has no valid LME shape functions (" +
                                           diag.failure + "); the body may have separated or a support is too small "
                                           "(raise \"Support Retries\" or lower \"Gamma\" in \"Meshfree\")"
                                     : std::string());
  long long loc[5] = {diag.points, diag.neighbors, diag.newtonIterations, diag.enlarged, diag.notConverged}, glob[5];
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, 5, loc, glob);
  int maxIt = diag.maxIterations;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, maxIt, Teuchos::outArg(maxIt));
  lastDiag_.points = glob[0];
  lastDiag_.neighbors = glob[1];
  lastDiag_.newtonIterations = glob[2];
  lastDiag_.enlarged = glob[3];
  lastDiag_.notConverged = glob[4];
  lastDiag_.maxIterations = maxIt;
  timer_.add("  of which neighbour search", diag.searchSeconds);
  timer_.add("  of which LME shape functions", diag.lmeSeconds);
  totalEnlarged_ += glob[3];
  totalNotConverged_ += glob[4];
  if (contact_) contact_->update(disc_, *fields_, *connectivity_, diag.contact);  // nodes in contact, surface mask

  // 3. Lumped nodal mass m_a = sum_p N_a(x_p) m_p (eq. A3): partial sums on the overlap copy, summed into the
  //    owners by the reverse Import. Partition of unity makes the total equal the material points' mass.
  const auto& off = connectivity_->offsets();
  const auto& nodes = connectivity_->nodes();
  const auto& N = connectivity_->shape();
  {
    auto m = fields_->overlap("mass").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < disc_.numOverlapNodes(); ++i) m(i, 0) = 0.0;
    for (LO p = 0; p < disc_.numPoints(); ++p)
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e) m(nodes[e], 0) += N[e] * disc_.mpMass[p];
  }
  fields_->sumIntoOwners("mass");
  fields_->updateGhosts("mass");
  if (transfer) transferEnthalpy(false);

  // 4. Point temperatures and phases from the nodes.
  updatePointTemperatures();
}

void Simulation::transferEnthalpy(bool beforeRebuild) {
  if (!enthalpyTransfer_[0]) {
    enthalpyTransfer_[0] = std::make_unique<EnthalpyTransfer>(pointMaterial_);
    enthalpyTransfer_[1] = std::make_unique<EnthalpyTransfer>(pointMaterial_);
  }
  mv_t* history = thermal_->history();
  if (beforeRebuild) {
    fields_->updateGhosts("temperature");
    auto T = fields_->overlap("temperature").getLocalViewHost(Tpetra::Access::ReadOnly);
    enthalpyTransfer_[0]->before(disc_, *connectivity_, T.data());
    if (history) {
      mv_t overlap(disc_.overlapNodeMap, 1);
      overlap.doImport(*history, *disc_.nodeImporter, Tpetra::INSERT);
      auto h = overlap.getLocalViewHost(Tpetra::Access::ReadOnly);
      enthalpyTransfer_[1]->before(disc_, *connectivity_, h.data());
    }
    return;
  }
  transferMassless_ += enthalpyTransfer_[0]->after(disc_, *connectivity_, fields_->owned("temperature"));
  fields_->updateGhosts("temperature");
  if (history) enthalpyTransfer_[1]->after(disc_, *connectivity_, *history);
}

void Simulation::updatePointTemperatures() {
  const auto& off = connectivity_->offsets();
  const auto& nodes = connectivity_->nodes();
  const auto& N = connectivity_->shape();
  {
    auto T = fields_->overlap("temperature").getLocalViewHost(Tpetra::Access::ReadOnly);
    std::vector<double> Tn(T.data(), T.data() + disc_.numOverlapNodes());
    interpolateToPoints(disc_.mpGid.size(), off.data(), nodes.data(), N.data(), Tn.data(), points_.data("temperature"));
  }
  double* Tp = points_.data("temperature");
  double* phase = points_.data("phase");
  double* fl = points_.data("liquid_fraction");
  double* supp = points_.data("support_nodes");
  for (LO p = 0; p < disc_.numPoints(); ++p) {
    const Material& mat = *materials_[disc_.mpMaterial[p]];
    const double Tm = mat.meltingTemperature();
    phase[p] = (Tm > 0 && Tp[p] >= Tm) ? 1.0 : 0.0;
    fl[p] = mat.liquidFraction(Tp[p]);
    supp[p] = double(off[p + 1] - off[p]);
  }
  {
    auto Tn = fields_->owned("temperature").getLocalViewHost(Tpetra::Access::ReadOnly);
    auto ph = fields_->owned("phase").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < disc_.numOwnedNodes; ++i) {
      const double Tm = materials_[nodeMaterial_[i]]->meltingTemperature();
      ph(i, 0) = (Tm > 0 && Tn(i, 0) >= Tm) ? 1.0 : 0.0;
    }
  }
}

SurfaceState Simulation::surfaceState(double t, std::vector<double>& positions, double tStart) {
  // The owned surface nodes' current positions (gathered into `positions`), reference normals and areas.
  const std::size_t ns = disc_.surfaceNode.size();
  positions.resize(3 * ns);
  auto x = fields_->owned("position").getLocalViewHost(Tpetra::Access::ReadOnly);
  for (std::size_t k = 0; k < ns; ++k)
    for (int c = 0; c < 3; ++c) positions[3 * k + c] = x(disc_.surfaceNode[k], c);
  SurfaceState ss;
  ss.count = ns;
  ss.position = positions.data();
  ss.normal = disc_.surfaceNormal.data();
  ss.area = disc_.surfaceArea.data();
  ss.areaVector = disc_.surfaceAreaVector.data();
  if (!disc_.surfaceSetOffsets.empty()) {
    ss.nodeSetOffsets = disc_.surfaceSetOffsets.data();
    ss.nodeSetIds = disc_.surfaceSetIds.data();
    ss.nodeSetFractions = disc_.surfaceSetFractions.data();
  }
  ss.nodeSetNames = &disc_.nodeSetNames;
  ss.time = t;
  ss.stepStart = tStart;
  if (contact_) contact_->maskSurface(ss, false);  // no heat flux on a node in contact
  return ss;
}

void Simulation::surfaceHeat(double t, double tStart, const double* ownedT, double* heat, double* dHeatdT) {
  const std::size_t ns = disc_.surfaceNode.size();
  std::vector<double> xs, Ts(ns), h(ns, 0.0), dh(ns, 0.0);
  for (std::size_t k = 0; k < ns; ++k) Ts[k] = ownedT[disc_.surfaceNode[k]];
  SurfaceState ss = surfaceState(t, xs, tStart);
  ss.temperature = Ts.data();
  for (const auto& f : heatFluxes_) f->addNodalHeat(ss, h.data(), dh.data());
  for (std::size_t k = 0; k < ns; ++k) {
    heat[disc_.surfaceNode[k]] += h[k];
    dHeatdT[disc_.surfaceNode[k]] += dh[k];
  }
}

SurfaceState Simulation::tractionState(std::vector<double>& positions) {
  SurfaceState ss = surfaceState(tNow_, positions, tNow_);
  if (contact_) contact_->maskSurface(ss, true);  // no traction where another body's supports bridge the gap
  const std::size_t ns = disc_.surfaceNode.size();
  surf_.T.resize(ns);
  surf_.fl.resize(ns);
  surf_.mass.resize(ns);
  {
    auto T = fields_->owned("temperature").getLocalViewHost(Tpetra::Access::ReadOnly);
    auto m = fields_->owned("mass").getLocalViewHost(Tpetra::Access::ReadOnly);
    for (std::size_t k = 0; k < ns; ++k) {
      const LO i = disc_.surfaceNode[k];
      surf_.T[k] = T(i, 0);
      surf_.fl[k] = materials_[nodeMaterial_[i]]->liquidFraction(T(i, 0));
      surf_.mass[k] = m(i, 0);
    }
  }
  ss.temperature = surf_.T.data();
  ss.liquidFraction = surf_.fl.data();
  ss.nodeMass = surf_.mass.data();
  // The cloud: the current area vectors go to the ghosts (a non-zero one marks a surface node).
  if (!fields_->has("surface_area_vector")) fields_->add("surface_area_vector", 3, false);
  {
    auto b = fields_->owned("surface_area_vector").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < disc_.numOwnedNodes; ++i)
      for (int c = 0; c < 3; ++c) b(i, c) = 0.0;
    for (std::size_t k = 0; k < ns; ++k)
      for (int c = 0; c < 3; ++c) b(disc_.surfaceNode[k], c) = disc_.surfaceAreaVector[3 * k + c];
  }
  fields_->updateGhosts("surface_area_vector");
  fields_->updateGhosts("temperature");
  fields_->updateGhosts("body_id");
  auto b = fields_->overlap("surface_area_vector").getLocalViewHost(Tpetra::Access::ReadOnly);
  auto x = fields_->overlap("position").getLocalViewHost(Tpetra::Access::ReadOnly);
  auto T = fields_->overlap("temperature").getLocalViewHost(Tpetra::Access::ReadOnly);
  auto body = fields_->overlap("body_id").getLocalViewHost(Tpetra::Access::ReadOnly);
  const LO nl = disc_.numOverlapNodes();
  std::vector<std::int64_t> at(static_cast<std::size_t>(nl), -1);
  surf_.cloudX.clear();
  surf_.cloudN.clear();
  surf_.cloudT.clear();
  surf_.cloudBody.clear();
  for (LO i = 0; i < nl; ++i) {
    const double len = std::sqrt(b(i, 0) * b(i, 0) + b(i, 1) * b(i, 1) + b(i, 2) * b(i, 2));
    if (!(len > 0)) continue;
    at[i] = static_cast<std::int64_t>(surf_.cloudBody.size());
    for (int c = 0; c < 3; ++c) {
      surf_.cloudX.push_back(x(i, c));
      surf_.cloudN.push_back(b(i, c) / len);
    }
    surf_.cloudT.push_back(T(i, 0));
    surf_.cloudBody.push_back(static_cast<int>(body(i, 0)));
  }
  surf_.cloudIndex.resize(ns);
  for (std::size_t k = 0; k < ns; ++k) surf_.cloudIndex[k] = at[disc_.surfaceNode[k]];
  ss.cloudCount = surf_.cloudBody.size();
  ss.cloudPosition = surf_.cloudX.data();
  ss.cloudNormal = surf_.cloudN.data();
  ss.cloudTemperature = surf_.cloudT.data();
  ss.cloudBody = surf_.cloudBody.data();
  ss.cloudIndex = surf_.cloudIndex.data();
  // One rank holds every node; otherwise the ghost layer reaches ghostRadius_ past this rank's points, and an
  // owned surface node lies within a support radius of them, which leaves about half the layer's radius.
  ss.cloudRadius = comm_->getSize() == 1 ? std::numeric_limits<double>::infinity() : 0.5 * ghostRadius_;
  return ss;
}

double Simulation::tractionStableStep() {
  double dt = std::numeric_limits<double>::infinity();
  if (tractions_.empty()) return dt;  // the same on every rank
  {
    std::vector<double> xs;
    const SurfaceState ss = tractionState(xs);
    for (const auto& tr : tractions_) dt = std::min(dt, tr->stableStep(ss));
  }
  double g = dt;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MIN, dt, Teuchos::outArg(g));
  return g;
}

double Simulation::mechanicalStep(double* bound) {
  double pointBound = 0, nodeBound = 0;
  const double pointDt = mech_->stableStep(disc_, points_, *comm_, &pointBound);
  // The nodes' rows of the Gershgorin bound, summed over every rank's points into the owners.
  if (!fields_->has("stable_step_rows")) fields_->add("stable_step_rows", 2, false, false);
  {
    const LO nl = disc_.numOverlapNodes();
    std::vector<double> rows(2 * static_cast<std::size_t>(nl), 0.0);
    mech_->addNodalStiffness(disc_, points_, connectivity_->offsets().data(), connectivity_->nodes().data(),
                             forceGradients(), rows.data());
    auto r = fields_->overlap("stable_step_rows").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < nl; ++i)
      for (int c = 0; c < 2; ++c) r(i, c) = rows[2 * i + c];
  }
  fields_->sumIntoOwners("stable_step_rows");
  const std::vector<double> rows = fields_->ownedInterleaved("stable_step_rows");
  std::vector<unsigned char> fixed(static_cast<std::size_t>(disc_.numOwnedNodes), 0);
  for (std::size_t k = 0; k < bcNode_.size(); ++k)
    if (bcMask_[k] == 7) fixed[bcNode_[k]] = 1;  // all components prescribed: no dynamics
  double nodeDt = 0;
  {
    auto m = fields_->owned("mass").getLocalViewHost(Tpetra::Access::ReadOnly);
    nodeDt = mech_->nodalStableStep(static_cast<std::size_t>(disc_.numOwnedNodes), m.data(), rows.data(),
                                    disc_.nodeGid.data(), fixed.data(), *comm_, &nodeBound, &lastStepNode_);
  }
  const double tractionDt = tractionStableStep();
  const double dt = std::min({pointDt, nodeDt, tractionDt});
  ++stepLimits_[dt == pointDt ? 0 : dt == nodeDt ? 1 : 2];
  lastStepLimits_[0] = pointDt;
  lastStepLimits_[1] = nodeDt;
  lastStepLimits_[2] = tractionDt;
  if (bound) *bound = std::min({pointBound, nodeBound, tractionDt});
  return dt;
}

double Simulation::totalEnthalpy(const std::vector<const Material*>& pm) {
  // sum_p sum_a N_a(x_p) m_p e_p(T_a), grouped as the thermal solver does: the lumped mass per node and material,
  // M_am = sum_p N_a(x_p) m_p over the points of material m, then one enthalpy per node and material (per support
  // entry it was 80 times the evaluations, as long as the thermal step itself in the main job).
  auto T = fields_->overlap("temperature").getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto& off = connectivity_->offsets();
  const auto& nodes = connectivity_->nodes();
  const auto& N = connectivity_->shape();
  std::vector<const Material*> mats;
  std::vector<std::size_t> matOf(pm.size());
  for (std::size_t p = 0; p < pm.size(); ++p) {
    auto it = std::find(mats.begin(), mats.end(), pm[p]);
    if (it == mats.end()) it = mats.insert(mats.end(), pm[p]);
    matOf[p] = static_cast<std::size_t>(it - mats.begin());
  }
  const std::size_t nm = mats.size(), nl = static_cast<std::size_t>(disc_.numOverlapNodes());
  std::vector<double> lumped(nl * nm, 0.0);
  for (std::size_t p = 0; p < pm.size(); ++p)
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
      lumped[static_cast<std::size_t>(nodes[e]) * nm + matOf[p]] += N[e] * disc_.mpMass[p];
  double h = 0, g = 0;
  for (std::size_t a = 0; a < nl; ++a)
    for (std::size_t m = 0; m < nm; ++m)
      if (lumped[a * nm + m] != 0) h += lumped[a * nm + m] * mats[m]->enthalpy(T(static_cast<LO>(a), 0));
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, h, Teuchos::outArg(g));
  return g;
}

std::vector<std::string> Simulation::historyExtraColumns() const {
  // With the thermal solver: the heat each "Heat Fluxes" module brought in so far (J; the sum of its power at
  // the end of each accepted step times the step), and the heat the prescribed temperatures supplied.
  std::vector<std::string> c;
  if (mech_)
    for (const char* n : {"stored_energy_J", "dissipated_energy_J", "gravity_potential_J", "traction_work_J",
                          "mechanical_energy_balance_J"})
      c.push_back(n);
  if (!thermal_) return c;
  for (const auto& n : heatFluxNames_) c.push_back("heat_integral_J:" + n);
  if (prescribedT_) c.push_back("prescribed_temperature_heat_integral_J");
  c.push_back("max_temperature_K");
  c.push_back("molten_volume_m3");
  if (meltPool_)
    for (const char* n : {"melt_pool_length_m", "melt_pool_width_m", "melt_pool_depth_m"}) c.push_back(n);
  return c;
}

PointState Simulation::pointLoadState(double stepStart, double time) const {
  // What the volumetric loads see of the material points over the window [stepStart, time].
  PointState ps;
  ps.count = static_cast<std::size_t>(disc_.numPoints());
  ps.position = disc_.mpX.data();
  ps.volume = disc_.mpVolume.data();
  ps.temperature = points_.data("temperature");
  ps.time = time;
  ps.stepStart = stepStart;
  return ps;
}

void Simulation::thermalLoads(double t, double tStart, double tWindowEnd, std::vector<double>& pointHeat,
                              std::vector<double>& fixedOverlap) {
  pointHeat.clear();
  fixedOverlap.clear();
  if (pointSources_) {
    pointHeat.assign(static_cast<std::size_t>(disc_.numPoints()), 0.0);
    const PointState ps = pointLoadState(tStart, tWindowEnd);
    for (const auto& f : heatFluxes_) f->addPointHeat(ps, pointHeat.data());
  }
  if (prescribedT_) {
    const std::size_t ns = disc_.surfaceNode.size();
    std::vector<double> xs, fixedSurface(ns, std::numeric_limits<double>::quiet_NaN());
    const SurfaceState ss = surfaceState(t, xs, t);  // a constraint: the value at the end of the step
    for (const auto& f : heatFluxes_)
      if (f->prescribesTemperature()) f->prescribeTemperature(ss, fixedSurface.data());
    mv_t owned(disc_.ownedNodeMap, 1), overlap(disc_.overlapNodeMap, 1);
    {
      auto o = owned.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (LO i = 0; i < disc_.numOwnedNodes; ++i) o(i, 0) = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t k = 0; k < ns; ++k) o(disc_.surfaceNode[k], 0) = fixedSurface[k];
    }
    overlap.doImport(owned, *disc_.nodeImporter, Tpetra::INSERT);
    auto v = overlap.getLocalViewHost(Tpetra::Access::ReadOnly);
    fixedOverlap.assign(v.data(), v.data() + disc_.numOverlapNodes());
  }
}

void Simulation::thermalStep(long long step, double t, double dt) {
  // Sub-steps h on the step's geometry: one (h = dt) unless Adaptive rejects a sub-step (Newton/Krylov failure or
  // a temperature change above the cap), which is then redone smaller. Each accepted sub-step's heat input
  // h * Q(t_end) is summed into the heat input integral (backward Euler's quadrature; exact energy bookkeeping).
  mv_t& T = fields_->owned("temperature");
  mv_t Tn(T, Teuchos::Copy);
  const double t0 = t - dt;
  double tc = t0, h = adaptive_ ? std::min(dt, nextDt_ > 0 ? nextDt_ : dt) : dt;
  std::vector<double> pointHeat, fixedT;
  while (tc < t) {
    // No sliver at the end; with mechanics the interval overshoots the proposal by up to a mechanical step.
    const double hh = thermalSubstep(h, t - tc, mech_ ? std::max(1e-3 * h, nextMechDt_) : 1e-3 * h);
    const double tEnd = (hh == t - tc) ? t : tc + hh;
    // The loads' time window: [t_n, t_n+1] (their average over the step: backward Euler's exact heat bookkeeping),
    // or, for a BDF2 step, [t_n+1 - h/2, t_n+1 + h/2]: BDF2 needs the load at t_n+1, and the step average is
    // that at t_n+1/2, an O(h) error that cost case d its second order; the centred window is second order and
    // still averages loads that switch or move within a step.
    const bool centred = thermal_->nextStepIsBdf2();
    const double w0 = centred ? tEnd - 0.5 * hh : tc, w1 = centred ? tEnd + 0.5 * hh : tEnd;
    thermalLoads(tEnd, w0, w1, pointHeat, fixedT);
    if (mech_ && dt > 0) {
      // The mechanical dissipation since the last thermal step, as a point source at its mean power (eq. A7).
      if (pointHeat.empty()) pointHeat.assign(mechHeat_.size(), 0.0);
      for (std::size_t p = 0; p < mechHeat_.size(); ++p) pointHeat[p] += mechHeat_[p] / dt;
    }
    ThermalSolver::Loads loads;
    loads.surfaceHeat = [&](const double* To, double* q, double* dq) { surfaceHeat(w1, w0, To, q, dq); };
    loads.pointHeat = pointHeat.empty() ? nullptr : pointHeat.data();
    loads.fixedTemperature = fixedT.empty() ? nullptr : fixedT.data();
    const ThermalStepResult r = [&] {
      BodyContact::BoundaryScope free(contact_.get(), disc_);  // b_a = 0 on nodes in contact
      return thermal_->step(hh, disc_, *connectivity_, pointMaterial_, Tn, T, loads);
    }();
    thermalTimes_[0] += r.patternSeconds;
    thermalTimes_[1] += r.assemblySeconds;
    thermalTimes_[2] += r.solveSeconds;
    thermalTimes_[3] += r.residualSeconds;
    int ok = r.converged ? 1 : 0, all = 0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MIN, ok, Teuchos::outArg(all));
    double change = 0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, r.maxChange, Teuchos::outArg(change));
    thermalNewton_ += r.newtonIterations;
    thermalKrylov_ += r.linearIterations;
    const bool tooBig = adaptive_ && all && change > maxChange_;
    int nonFinite = r.nonFinite ? 1 : 0, anyNonFinite = 0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, nonFinite, Teuchos::outArg(anyNonFinite));
    if (!all || tooBig) {
      T.assign(Tn);
      std::string why = !all ? (r.failure.empty() ? std::string("the thermal solve failed on another rank")
                                                   : "the thermal solve failed: " + r.failure)
                             : "the temperature changed by " + sci(change) + " K > Maximum Temperature Change";
      std::string cause;  // "; the heat flux 'X' gives ..." for a NaN or infinity
      if (anyNonFinite) {
        why = "the thermal solve failed: " + (r.nonFinite ? r.failure : std::string("a NaN or infinity on another rank"));
        cause = nonFiniteCause(r.nonFiniteNode, w0, w1, pointHeat);
      }
      // A NaN or infinity is retried with smaller sub-steps even without Adaptive: it is a failure of the step,
      // not a result (exit 6 when no sub-step down to Minimum Time Step cures it).
      if (!adaptive_ && !anyNonFinite)
        throw Error(ExitCode::Unstable, "run stopped at step " + std::to_string(step) + ": " + why +
                                            " (last good output kept; try a smaller Time Step or Time/Adaptive = true)");
      const double hNew = !all ? 0.5 * hh : hh * std::max(0.2, 0.9 * maxChange_ / change);
      ++thermalRejected_;
      if (hNew < minDt_)
        throw Error(ExitCode::Unstable, "run stopped at step " + std::to_string(step) + " (t = " + sci(tc) + " s): " +
                                            why + " with a sub-step of " + sci(hh) + " s, and a smaller one would be "
                                            "below Minimum Time Step = " + sci(minDt_) + " s" + cause + " (last good output kept)");
      log_.fileOnly("step " + std::to_string(step) + ": thermal sub-step of " + sci(hh) + " s rejected (" + why +
                    "); retrying with " + sci(hNew) + " s");
      h = hNew;
      continue;
    }
    {
      // A converged solve can still hold a non-finite value (a load that overflowed): stop, naming the node.
      long long bad = -1, firstBad = -1;
      auto Tv = T.getLocalViewHost(Tpetra::Access::ReadOnly);
      for (LO i = 0; i < disc_.numOwnedNodes && bad < 0; ++i)
        if (!std::isfinite(Tv(i, 0))) bad = static_cast<long long>(disc_.nodeGid[i]);
      long long key = bad < 0 ? std::numeric_limits<long long>::max() : bad;
      Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MIN, key, Teuchos::outArg(firstBad));
      if (firstBad != std::numeric_limits<long long>::max())
        throw Error(ExitCode::Unstable, "run stopped at step " + std::to_string(step) + " (t = " + sci(tEnd) +
                                            " s): the temperature of node " + std::to_string(firstBad) +
                                            " is not a finite number (last good output kept)");
    }
    double heatIn = 0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, r.heatInput, Teuchos::outArg(heatIn));
    heatInputIntegral_ += hh * heatIn;
    {
      // Each module's share at the accepted state (for energy budgets); the prescribed temperatures get the rest.
      const std::size_t nm = heatFluxes_.size(), ns = disc_.surfaceNode.size();
      std::vector<double> local(nm, 0.0), global(nm, 0.0), xs, Ts(ns), q(ns), dq(ns), qp;
      auto Tv = T.getLocalViewHost(Tpetra::Access::ReadOnly);
      for (std::size_t k = 0; k < ns; ++k) Ts[k] = Tv(disc_.surfaceNode[k], 0);
      SurfaceState ss = surfaceState(w1, xs, w0);
      ss.temperature = Ts.data();
      const PointState ps = pointLoadState(w0, w1);
      for (std::size_t m = 0; m < nm; ++m) {
        std::fill(q.begin(), q.end(), 0.0);
        qp.assign(ps.count, 0.0);
        heatFluxes_[m]->addNodalHeat(ss, q.data(), dq.data());
        heatFluxes_[m]->addPointHeat(ps, qp.data());
        for (double v : q) local[m] += v;
        for (double v : qp) local[m] += v;
      }
      if (nm > 0) Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, static_cast<int>(nm), local.data(), global.data());
      double rest = heatIn;
      if (mech_ && dt > 0) {
        double mh = 0, gmh = 0;
        for (double e : mechHeat_) mh += e / dt;
        Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, mh, Teuchos::outArg(gmh));
        mechHeatIntegral_ += hh * gmh;
        rest -= gmh;
      }
      for (std::size_t m = 0; m < nm; ++m) {
        moduleHeatIntegral_[m] += hh * global[m];
        rest -= global[m];
      }
      constraintHeatIntegral_ += hh * rest;
    }
    lastHeatInput_ = heatIn;
    thermal_->accept(Tn, hh);
    Tn.assign(T);
    tc = tEnd;
    ++thermalSubsteps_;
    if (adaptive_) {
      h = nextThermalProposal(h, hh, change, maxChange_, growth_, maxDt_);  // from h, not from a cut hh
      nextDt_ = h;
    }
  }
  fields_->updateGhosts("temperature");
  updatePointTemperatures();
  if (mech_) std::fill(mechHeat_.begin(), mechHeat_.end(), 0.0);
}

std::string Simulation::nonFiniteCause(long long residualNode, double w0, double w1, const std::vector<double>& pointHeat) {
  // Which load is not finite at the step's start state: each heat flux module on the surface, then the point
  // sources; the first (module, node) on any rank. Else the node whose residual was not finite.
  const std::size_t nm = heatFluxes_.size(), ns = disc_.surfaceNode.size();
  const long long none = std::numeric_limits<long long>::max();
  long long key = none;  // module index * 2^40 + global node id
  double atT = -std::numeric_limits<double>::infinity();
  {
    std::vector<double> xs, Ts(ns), q(ns), dq(ns), qp;
    auto Tv = fields_->owned("temperature").getLocalViewHost(Tpetra::Access::ReadOnly);
    for (std::size_t k = 0; k < ns; ++k) Ts[k] = Tv(disc_.surfaceNode[k], 0);
    SurfaceState ss = surfaceState(w1, xs, w0);
    ss.temperature = Ts.data();
    for (std::size_t m = 0; m < nm && key == none; ++m) {
      std::fill(q.begin(), q.end(), 0.0);
      std::fill(dq.begin(), dq.end(), 0.0);
      heatFluxes_[m]->addNodalHeat(ss, q.data(), dq.data());
      for (std::size_t k = 0; k < ns; ++k)
        if (!std::isfinite(q[k]) || !std::isfinite(dq[k])) {
          key = static_cast<long long>(m) * (1LL << 40) + static_cast<long long>(disc_.nodeGid[disc_.surfaceNode[k]]);
          atT = Ts[k];
          break;
        }
    }
    for (std::size_t p = 0; p < pointHeat.size() && key == none; ++p)
      if (!std::isfinite(pointHeat[p])) key = static_cast<long long>(nm) * (1LL << 40) + static_cast<long long>(p);
  }
  long long first = none;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MIN, key, Teuchos::outArg(first));
  long long node = residualNode < 0 ? none : residualNode, firstNode = none;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MIN, node, Teuchos::outArg(firstNode));
  double T = key == first ? atT : -std::numeric_limits<double>::infinity(), Tg = 0;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, T, Teuchos::outArg(Tg));
  if (first != none) {
    const std::size_t m = static_cast<std::size_t>(first >> 40);
    const long long id = first & ((1LL << 40) - 1);
    if (m < nm)
      return "; the heat flux '" + heatFluxNames_[m] + "' gives a non-finite heat at node " + std::to_string(id) +
             " (T = " + fixed(Tg, 1) + " K at the step's start): check its parameters";
    return "; the point heat (volumetric sources, mechanical dissipation) is not finite at material point " + std::to_string(id);
  }
  if (firstNode != none) return "; the first node with a non-finite residual is node " + std::to_string(firstNode);
  return "";
}

void Simulation::gatherOverlapPositions() {
  // Interleaved copy (3 per node) of the overlap positions, the layout of the meshfree kernels.
  const LO nl = disc_.numOverlapNodes();
  overlapX_.resize(3 * static_cast<std::size_t>(nl));
  auto x = fields_->overlap("position").getLocalViewHost(Tpetra::Access::ReadOnly);
  for (LO i = 0; i < nl; ++i)
    for (int c = 0; c < 3; ++c) overlapX_[3 * i + c] = x(i, c);
}

void Simulation::setupMechanics() {
  // Stress model of each point (from its region), the mechanics' point fields, velocity boundary conditions, the
  // initial stress and velocity, and the step: all before the run, so that a bad fixed step is an input error.
  const Teuchos::ParameterList& regs = input_->sublist("Regions");
  std::vector<const StressModel*> regionModel(disc_.regionNames.size());
  for (std::size_t r = 0; r < disc_.regionNames.size(); ++r) {
    const std::string m = regs.sublist(disc_.regionNames[r]).get<std::string>("Stress Model");
    regionModel[r] = stressModels_[std::find(stressModelNames_.begin(), stressModelNames_.end(), m) - stressModelNames_.begin()].get();
  }
  const LO np = disc_.numPoints();
  pointStressModel_.resize(static_cast<std::size_t>(np));
  for (LO p = 0; p < np; ++p) pointStressModel_[p] = regionModel[disc_.mpRegion[p]];
  mech_->setup(disc_, points_, pointStressModel_);
  points_.commitStep();
  mechHeat_.assign(static_cast<std::size_t>(np), 0.0);

  // Initial velocities by region.
  {
    auto v = fields_->owned("velocity").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < disc_.numOwnedNodes; ++i) {
      const Teuchos::ParameterList& r = regs.sublist(disc_.regionNames[disc_.nodeRegion[i]]);
      const auto& a = r.get<Teuchos::Array<double>>("Initial Velocity");
      const auto& G = r.get<Teuchos::Array<double>>("Initial Velocity Gradient");
      if (G.size() != 9)
        throw InputError(ctx("Regions").child(disc_.regionNames[disc_.nodeRegion[i]]), "Initial Velocity Gradient",
                         "has " + std::to_string(G.size()) + " entries", "exactly 9 (G row by row)");
      for (int c = 0; c < 3; ++c) {
        v(i, c) = a[c];
        for (int j = 0; j < 3; ++j) v(i, c) += G[3 * c + j] * disc_.nodeX0[3 * i + j];
      }
    }
  }
  // Velocity boundary conditions on owned surface nodes.
  const Teuchos::ParameterList& bcs = input_->sublist("Mechanics").sublist("Boundary Conditions");
  for (auto it = bcs.begin(); it != bcs.end(); ++it) {
    const std::string name = bcs.name(it);
    const Teuchos::ParameterList& b = bcs.sublist(name);
    const InputContext bc = ctx("Mechanics").child("Boundary Conditions").child(name);
    int mask = 0;
    for (char ch : b.get<std::string>("Components")) {
      if (ch == 'x' || ch == 'y' || ch == 'z') mask |= 1 << (ch - 'x');
      else throw InputError(bc, "Components", std::string("has '") + ch + "', which is not a component", "letters x, y, z, e.g. 'z' or 'xyz'");
    }
    const auto& vel = b.get<Teuchos::Array<double>>("Velocity");
    if (vel.size() != 3) throw InputError(bc, "Velocity", "has " + std::to_string(vel.size()) + " entries", "exactly 3");
    const auto& grad = b.get<Teuchos::Array<double>>("Velocity Gradient");
    if (grad.size() != 9)
      throw InputError(bc, "Velocity Gradient", "has " + std::to_string(grad.size()) + " entries", "exactly 9 (G row by row)");
    const bool box = b.isParameter("Box Lower") || b.isParameter("Box Upper");
    if (box && !(b.isParameter("Box Lower") && b.isParameter("Box Upper")))
      throw InputError(bc, b.isParameter("Box Lower") ? "Box Upper" : "Box Lower", "missing", "both Box Lower and Box Upper, or neither");
    std::vector<double> lo(3, -1e300), hi(3, 1e300);
    if (box)
      for (int c = 0; c < 3; ++c) {
        lo[c] = b.get<Teuchos::Array<double>>("Box Lower")[c];
        hi[c] = b.get<Teuchos::Array<double>>("Box Upper")[c];
      }
    int setId = -1;
    if (b.isParameter("Node Set")) {
      const std::string ns = b.get<std::string>("Node Set");
      const auto f = std::find(disc_.nodeSetNames.begin(), disc_.nodeSetNames.end(), ns);
      if (f == disc_.nodeSetNames.end())
        throw InputError(bc, "Node Set", "the mesh has no node set '" + ns + "'",
                         disc_.nodeSetNames.empty() ? "a Gmsh physical surface (this mesh has none)" : "a Gmsh physical surface of the mesh");
      setId = static_cast<int>(f - disc_.nodeSetNames.begin());
    }
    long long count = 0, total = 0;
    for (std::size_t k = 0; k < disc_.surfaceNode.size(); ++k) {
      const LO i = disc_.surfaceNode[k];
      bool in = true;
      for (int c = 0; c < 3; ++c) in = in && disc_.nodeX0[3 * i + c] >= lo[c] && disc_.nodeX0[3 * i + c] <= hi[c];
      if (in && setId >= 0) {
        bool inSet = false;
        for (std::int64_t e = disc_.surfaceSetOffsets[k]; e < disc_.surfaceSetOffsets[k + 1]; ++e) inSet = inSet || disc_.surfaceSetIds[e] == setId;
        in = inSet;
      }
      if (!in) continue;
      bcNode_.push_back(i);
      bcMask_.push_back(mask);
      for (int c = 0; c < 3; ++c) {
        double vc = vel[c];
        for (int j = 0; j < 3; ++j) vc += grad[3 * c + j] * disc_.nodeX0[3 * i + j];
        bcVelocity_.push_back(vc);
      }
      ++count;
    }
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, count, Teuchos::outArg(total));
    if (total == 0)
      throw InputError(bc, box ? "Box Lower" : "Node Set", "selects no surface node",
                       "a box (m) or node set that meets the bodies' surface");
  }
  applyVelocityConditions();
  fields_->updateGhosts("velocity");

  // Initial stress (dF = I), forces and the first step; v^1/2 = v^0 + dt/2 a^0.
  Fold_ = disc_.mpF;
  dF_.assign(9 * static_cast<std::size_t>(np), 0.0);
  for (LO p = 0; p < np; ++p)
    for (int k = 0; k < 3; ++k) dF_[9 * p + 4 * k] = 1.0;
  updateStress(0, 1.0);
  // A Fixed Time Step is checked against the points' CFL and the tractions' bounds (safety factor 1), as before
  // the nodal limit: that one is a sufficient bound (Gershgorin), below the true limit, and a guard of the
  // stable step only.
  double bound = 0;
  long long who = -1;
  nextMechDt_ = mechanicalStep();
  mech_->stableStep(disc_, points_, *comm_, &bound, &who);
  bound = std::min(bound, lastStepLimits_[2]);
  const double fixedDt = mech_->settings().fixedStep;
  if (fixedDt > 0) {
    if (fixedDt > bound)
      throw InputError(ctx("Mechanics"), "Fixed Time Step",
                       sci(fixedDt) + " s is above the stable (CFL) step " + sci(bound) + " s of the initial state "
                       "(material point " + std::to_string(who) + ")",
                       "at most " + sci(bound) + " s, or no Fixed Time Step (the stable step times CFL Safety Factor)");
    nextMechDt_ = fixedDt;
  }
  if (finalTime_ > 0) nextMechDt_ = std::min(nextMechDt_, finalTime_);
  applyForces(0, 0.0);
}

void Simulation::applyVelocityConditions() {
  auto v = fields_->owned("velocity").getLocalViewHost(Tpetra::Access::ReadWrite);
  for (std::size_t k = 0; k < bcNode_.size(); ++k)
    for (int c = 0; c < 3; ++c)
      if (bcMask_[k] & (1 << c)) v(bcNode_[k], c) = bcVelocity_[3 * k + c];
}

double Simulation::nextTime(double t, long long step) {
  if (mech_) {
    // The mechanical step (stable or fixed); the last one ends exactly at Final Time.
    const double dt = nextMechDt_;
    return t + dt > finalTime_ - 1e-6 * dt ? finalTime_ : t + dt;
  }
  // Fixed steps: t_n = n dt, not a running sum (no drift); the last step ends exactly at Final Time. Adaptive:
  // the controller's next step, stretched to Final Time when within 1% of it.
  double tNext;
  if (adaptive_) {
    tNext = t + nextDt_;
    if (tNext > finalTime_ - 1e-2 * nextDt_) tNext = finalTime_;
  } else {
    tNext = (step + 1 == plannedSteps_ && plannedSteps_ < maxSteps_) ? finalTime_
            : std::min(finalTime_, double(step + 1) * timeStep_);
  }
  return tNext;
}

void Simulation::moveNodes(double tNext, double dt) {
  if (!mech_) {
    advanceTo(tNext);
  } else {
    // Central difference (A4): x_n+1 = x_n + dt v_n+1/2.
    auto x = fields_->owned("position").getLocalViewHost(Tpetra::Access::ReadWrite);
    auto u = fields_->owned("displacement").getLocalViewHost(Tpetra::Access::OverwriteAll);
    auto v = fields_->owned("velocity").getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO i = 0; i < disc_.numOwnedNodes; ++i)
      for (int c = 0; c < 3; ++c) {
        x(i, c) += dt * v(i, c);
        u(i, c) = x(i, c) - disc_.nodeX0[3 * i + c];
      }
  }
  fields_->updateGhosts("position");
}

bool Simulation::updatePoints(long long step) {
  // OTM update with the previous step's shape functions and the new nodal positions.
  KinematicsResult kr;
  {
    PhaseTimer::Scope scope(timer_, "kinematic update");
    gatherOverlapPositions();
    // Nothing moved on any rank since the last reconnection (e.g. a pure conduction run): dF = I, the shape
    // functions are those already built; skip both.
    int same = overlapX_ == connectedX_ ? 1 : 0, allSame = 0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MIN, same, Teuchos::outArg(allSame));
    if (allSame && !mech_) return false;
    if (mech_) {
      Fold_ = disc_.mpF;
      Xold_ = disc_.mpX;
    }
    // With the corrected gradients in the forces, dF uses them too: the same B in f = B^T sigma and in the strain
    // keeps the linearised stiffness symmetric (conservative); with plain dF and corrected forces it was not, and
    // undamped runs gained energy until they blew up. Both reproduce affine motions exactly.
    const double* gradF = forceGradients();
    kr = ::hotm::updateMaterialPoints(disc_.mpGid.size(), connectivity_->offsets().data(), connectivity_->nodes().data(),
                              connectivity_->shape().data(), gradF, overlapX_.data(),
                              disc_.mpMass.data(), disc_.mpX.data(), disc_.mpF.data(), disc_.mpVolume.data(),
                              disc_.mpDensity.data(), disc_.mpSpacing.data(), connectivity_->multipliers().data());
  }
  const bool bad = kr.firstBad != static_cast<std::size_t>(-1);
  agreeOnError(*comm_, bad ? ExitCode::Unstable : ExitCode::Success,
               bad ? "run stopped at step " + std::to_string(step) + ": material point " +
                         std::to_string(disc_.mpGid[kr.firstBad]) + " (body " + std::to_string(disc_.mpBody[kr.firstBad]) +
                         ") has det(dF) = " + sci(kr.badDet) +
                         " <= 0: the motion inverted its neighbourhood (last good output kept)"
                   : std::string());
  if (mech_) {
    // dF = F_n+1 F_n^-1 for the stress models.
    for (LO p = 0; p < disc_.numPoints(); ++p) {
      const double* A = &Fold_[9 * p];
      const double* B = &disc_.mpF[9 * p];
      const double det = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) + A[2] * (A[3] * A[7] - A[4] * A[6]);
      double inv[9] = {(A[4] * A[8] - A[5] * A[7]) / det, (A[2] * A[7] - A[1] * A[8]) / det, (A[1] * A[5] - A[2] * A[4]) / det,
                       (A[5] * A[6] - A[3] * A[8]) / det, (A[0] * A[8] - A[2] * A[6]) / det, (A[2] * A[3] - A[0] * A[5]) / det,
                       (A[3] * A[7] - A[4] * A[6]) / det, (A[1] * A[6] - A[0] * A[7]) / det, (A[0] * A[4] - A[1] * A[3]) / det};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          dF_[9 * p + 3 * i + j] = B[3 * i] * inv[j] + B[3 * i + 1] * inv[3 + j] + B[3 * i + 2] * inv[6 + j];
    }
  }
  return true;
}

void Simulation::nodalMomenta(double out[6]) {
  // Collective: sum m_a v_a and sum m_a x_a x v_a over the owned nodes.
  double loc[6] = {0, 0, 0, 0, 0, 0};
  auto x = fields_->owned("position").getLocalViewHost(Tpetra::Access::ReadOnly);
  auto m = fields_->owned("mass").getLocalViewHost(Tpetra::Access::ReadOnly);
  auto v = fields_->owned("velocity").getLocalViewHost(Tpetra::Access::ReadOnly);
  for (LO i = 0; i < disc_.numOwnedNodes; ++i) {
    const double p[3] = {m(i, 0) * v(i, 0), m(i, 0) * v(i, 1), m(i, 0) * v(i, 2)};
    for (int c = 0; c < 3; ++c) loc[c] += p[c];
    loc[3] += x(i, 1) * p[2] - x(i, 2) * p[1];
    loc[4] += x(i, 2) * p[0] - x(i, 0) * p[2];
    loc[5] += x(i, 0) * p[1] - x(i, 1) * p[0];
  }
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, 6, loc, out);
}

void Simulation::registerCorrectionRestart() {
  // The correction's warm start before its last call and its kept coarse level after it: a restart redoes that
  // call from them (correctGradients), bit for bit.
  fields_->addState({"mechanics_correction_warm_start", 3,
                     [this](std::vector<double>& out) {
                       if (mechWarmIn_.size() == out.size()) out = mechWarmIn_;
                     },
                     [this](const std::vector<double>& in) { mechWarmIn_ = in; }});
  fields_->addState({"mechanics_correction_warm_history", 6,
                     [this](std::vector<double>& out) {
                       if (mechHistoryIn_.size() == out.size()) out = mechHistoryIn_;
                     },
                     [this](const std::vector<double>& in) { mechHistoryIn_ = in; }});
  restart_.addCount("correction_history_count", &mechHistoryCountIn_);
  restart_.addCount("correction_history_components", &mechHistoryComponentsIn_);
  fields_->addState({"mechanics_correction_coarse", SymmetricCorrection::kCoarseNodal,
                     [this](std::vector<double>& out) {
                       std::vector<double> global;
                       if (mechCorrection_) mechCorrection_->saveCoarse(global, out);
                       else std::fill(out.begin(), out.end(), 0.0);
                     },
                     [this](const std::vector<double>& in) { mechCoarseNodal_ = in; }});
  restart_.addDoubles("mechanics_correction_coarse", &mechCoarseGlobal_);
  restart_.addCount("correction_connectivities", &correctionCalls_);
  restart_.addCount("correction_coarse_builds", &correctionCoarseBuilds_);
  restart_.addDouble("correction_largest_defect", &correctionMaxDefect_);
}

void Simulation::correctGradients() {
  // The symmetric correction of the current connectivity (Mechanics/Corrected Gradients), used by the next
  // kinematic update and by the forces. It reuses the last xi while its defect stays below Correction Reuse
  // Tolerance and solves otherwise. Its CG is preconditioned by the two-level (Jacobi + piecewise-linear coarse)
  // preconditioner; where that stalls (seen on a box of 4 x 3 x 2 elements under a homogeneous deformation: 2000
  // iterations at a residual of 4e-4 from the first moved step, then the run exploded, while Jacobi alone
  // converged in 18) the solve is redone with Jacobi alone, which then serves the rest of the run.
  if (!mech_->settings().correctedGradients) return;
  PhaseTimer::Scope scope(timer_, "gradient correction");
  const double tol = mech_->settings().correctionTolerance, reuse = mech_->settings().correctionReuseTolerance;
  const std::size_t no = static_cast<std::size_t>(disc_.numOwnedNodes);
  // The warm start before the call is restart state (a restart redoes this call from it), and so is the kept
  // coarse level after it (the call used it as it is then, or built it).
  const auto solve = [&](SymmetricCorrection& corr) {
    WarmStart& warm = corr.warmStart();
    if (replaying_) {
      warm.gid.assign(disc_.nodeGid.begin(), disc_.nodeGid.begin() + static_cast<std::ptrdiff_t>(no));
      warm.x = mechWarmIn_;
      SymmetricCorrection::XiHistory& h = corr.history();
      h.count = static_cast<int>(mechHistoryCountIn_);
      h.components = static_cast<int>(mechHistoryComponentsIn_);
      h.x1.resize(3 * no);
      h.x2.resize(3 * no);
      for (std::size_t i = 0; i < 3 * no && mechHistoryIn_.size() == 6 * no; ++i) {
        h.x1[i] = mechHistoryIn_[6 * (i / 3) + i % 3];
        h.x2[i] = mechHistoryIn_[6 * (i / 3) + 3 + i % 3];
      }
      if (&corr == mechCorrection_.get()) corr.loadCoarse(disc_, mechCoarseGlobal_, mechCoarseNodal_);
    } else {
      // What the call starts from: the warm start and its history if they are on these owned nodes, else nothing.
      const bool same = warm.gid.size() == no && std::equal(warm.gid.begin(), warm.gid.end(), disc_.nodeGid.begin());
      mechWarmIn_ = same ? warm.x : std::vector<double>(3 * no, 0.0);
      const SymmetricCorrection::XiHistory& h = corr.history();
      mechHistoryCountIn_ = same ? h.count : 0;
      mechHistoryComponentsIn_ = h.components;
      mechHistoryIn_.assign(6 * no, 0.0);
      for (std::size_t i = 0; i < 3 * no && mechHistoryCountIn_ > 0; ++i) {
        mechHistoryIn_[6 * (i / 3) + i % 3] = h.x1[i];
        if (mechHistoryCountIn_ > 1) mechHistoryIn_[6 * (i / 3) + 3 + i % 3] = h.x2[i];
      }
    }
    const SymmetricCorrectionStats st = corr.compute(disc_, *connectivity_, replaying_);
    if (st.coarseBuilt) ++correctionCoarseBuilds_;
    if (&corr == mechCorrection_.get() && corr.coarseVersion() != mechCoarseVersion_) {
      std::vector<double> nodal;
      corr.saveCoarse(mechCoarseGlobal_, nodal);
      mechCoarseVersion_ = corr.coarseVersion();
    }
    return st;
  };
  SymmetricCorrectionStats cs;
  ++correctionCalls_;
  if (correctionFallbacks_ == 0) {
    if (!mechCorrection_) mechCorrection_ = std::make_unique<SymmetricCorrection>(tol, 2000, true, 4.0, 1500, reuse);
    cs = solve(*mechCorrection_);
    correctionIterations_ += cs.iterations;
    if (cs.solved) ++correctionSolves_;
    activeCorrection_ = mechCorrection_.get();
  }
  if (correctionFallbacks_ > 0 || !cs.converged) {
    if (correctionFallbacks_ == 0)
      log_.line("note: the gradient correction's two-level CG did not converge (residual " + sci(cs.finalResidual, 3) +
                " after " + std::to_string(cs.iterations) + " iterations); Jacobi-preconditioned CG from now on");
    if (!jacobiCorrection_) jacobiCorrection_ = std::make_unique<SymmetricCorrection>(tol, 5000, false, 4.0, 1500, reuse);
    cs = solve(*jacobiCorrection_);
    correctionIterations_ += cs.iterations;
    if (cs.solved) ++correctionSolves_;
    ++correctionFallbacks_;
    activeCorrection_ = jacobiCorrection_.get();
  }
  if (!cs.converged) ++correctionUnconverged_;
  correctionMaxDefect_ = std::max(correctionMaxDefect_, cs.finalResidual);
}

const double* Simulation::forceGradients() const {
  return (mech_ && mech_->settings().correctedGradients && activeCorrection_) ? activeCorrection_->gradients().data()
                                                                              : connectivity_->gradient().data();
}

void Simulation::reconnectStage(long long step) {
  // The lumped masses change with the new shape functions. Without re-lumping each node keeps its velocity, and
  // the change of the total linear and angular momentum that the new masses make is given back by a uniform
  // velocity and a rigid rotation about the centre of mass (both global, tiny): the reconnection then moves no
  // momentum. (Keeping each node's momentum instead conserves both too, but a node whose points flow away
  // speeds up without bound: measured, the slump example blew up at 32 us.)
  double before[6] = {0, 0, 0, 0, 0, 0};
  const bool restore = mech_ && !mech_->settings().relumpMomentum;
  if (restore) nodalMomenta(before);
  if (mech_ && mech_->settings().relumpMomentum) {
    // Eq. 27's point velocity (x_p,n+1 - x_p,n) / dt as sum_a N_a(x_p,n) v_a with the shape functions the motion
    // used (before the reconnection replaces them): equal in exact arithmetic, but the positions' difference
    // carries the LME's linear-reproduction residual (up to 1e-12 h a step), which drifted the momentum of a
    // collision by 9e-10 in 480 steps; this sums to the nodes' momentum to round-off.
    fields_->updateGhosts("velocity");
    auto v = fields_->overlap("velocity").getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto& off = connectivity_->offsets();
    const auto& nodes = connectivity_->nodes();
    const auto& N = connectivity_->shape();
    pointVelocity_.assign(3 * static_cast<std::size_t>(disc_.numPoints()), 0.0);
    for (LO p = 0; p < disc_.numPoints(); ++p)
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
        for (int c = 0; c < 3; ++c) pointVelocity_[3 * p + c] += N[e] * v(nodes[e], c);
  }
  reconnect(step, false);
  if (restore) {
    double after[6], extra[13] = {0};
    nodalMomenta(after);
    {
      auto x = fields_->owned("position").getLocalViewHost(Tpetra::Access::ReadOnly);
      auto m = fields_->owned("mass").getLocalViewHost(Tpetra::Access::ReadOnly);
      for (LO i = 0; i < disc_.numOwnedNodes; ++i) {
        extra[0] += m(i, 0);
        for (int c = 0; c < 3; ++c) extra[1 + c] += m(i, 0) * x(i, c);
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) extra[4 + 3 * r + c] += m(i, 0) * x(i, r) * x(i, c);
      }
    }
    double g[13];
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, 13, extra, g);
    if (g[0] > 0) {
      const double M = g[0];
      const Eigen::Vector3d xc(g[1] / M, g[2] / M, g[3] / M);
      Eigen::Matrix3d S;  // sum m r r^T about the centre of mass
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) S(r, c) = g[4 + 3 * r + c] - M * xc(r) * xc(c);
      const Eigen::Matrix3d I = S.trace() * Eigen::Matrix3d::Identity() - S;
      const Eigen::Vector3d dv = Eigen::Vector3d(before[0] - after[0], before[1] - after[1], before[2] - after[2]) / M;
      const Eigen::Vector3d dL = Eigen::Vector3d(before[3] - after[3], before[4] - after[4], before[5] - after[5]) - M * xc.cross(dv);
      const Eigen::Vector3d dw = I.fullPivLu().solve(dL);
      auto x = fields_->owned("position").getLocalViewHost(Tpetra::Access::ReadOnly);
      auto v = fields_->owned("velocity").getLocalViewHost(Tpetra::Access::ReadWrite);
      for (LO i = 0; i < disc_.numOwnedNodes; ++i) {
        const Eigen::Vector3d r(x(i, 0) - xc(0), x(i, 1) - xc(1), x(i, 2) - xc(2));
        const Eigen::Vector3d w = dw.cross(r);
        for (int c = 0; c < 3; ++c) v(i, c) += dv(c) + w(c);
      }
    }
    applyVelocityConditions();
  }
  if (mech_) moveSurfaceGeometry();
  if (mech_) correctGradients();
  updateLoadGeometry(std::numeric_limits<double>::quiet_NaN());
}

void Simulation::moveSurfaceGeometry() {
  // Surface area vectors follow the motion by the incremental Piola (Nanson) transform b <- det(dF_a) dF_a^-T b
  // (paper eq. 58), with the step's incremental deformation gradient carried to each node as the mass-weighted
  // mean of its points' dF over the new connectivity; areas and normals follow from b. (Applying the total F_a
  // to the reference b_0 instead was measured worse: in the slumping liquid the points' F differ so much that
  // their mean is a poor nodal F, and the thermal correction's CG diverged at 32 us.)
  PhaseTimer::Scope scope(timer_, "surface geometry");
  if (mech_->settings().surfaceGeometry == "Triangles") {
    // The exact current geometry of the boundary triangles (boundary/Hotm_SurfaceTriangles); a node whose
    // triangles are not all on this rank keeps the Nanson-free previous values (counted).
    std::vector<double> xo(3 * static_cast<std::size_t>(disc_.numOverlapNodes()));
    auto x = fields_->overlap("position").getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO i = 0; i < disc_.numOverlapNodes(); ++i)
      for (int c = 0; c < 3; ++c) xo[3 * i + c] = x(i, c);
    surfaceNodesLeft_ += updateSurfaceFromTriangles(disc_, xo.data());
    return;
  }
  if (!fields_->has("incremental_F")) fields_->add("incremental_F", 9, false, false);
  const auto& off = connectivity_->offsets();
  const auto& nodes = connectivity_->nodes();
  const auto& N = connectivity_->shape();
  {
    // Only surface nodes need it; a ghost may be another rank's surface node, so ghosts are all summed.
    if (surfaceFlag_.size() != static_cast<std::size_t>(disc_.numOverlapNodes())) {
      surfaceFlag_.assign(static_cast<std::size_t>(disc_.numOverlapNodes()), 0);
      for (LO i = disc_.numOwnedNodes; i < disc_.numOverlapNodes(); ++i) surfaceFlag_[i] = 1;
      for (LO i : disc_.surfaceNode) surfaceFlag_[i] = 1;
    }
    auto g = fields_->overlap("incremental_F").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < disc_.numOverlapNodes(); ++i)
      for (int k = 0; k < 9; ++k) g(i, k) = 0.0;
    for (LO p = 0; p < disc_.numPoints(); ++p)
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
        if (surfaceFlag_[nodes[e]])
          for (int k = 0; k < 9; ++k) g(nodes[e], k) += N[e] * disc_.mpMass[p] * dF_[9 * p + k];
  }
  fields_->sumIntoOwners("incremental_F");
  auto g = fields_->owned("incremental_F").getLocalViewHost(Tpetra::Access::ReadOnly);
  auto m = fields_->owned("mass").getLocalViewHost(Tpetra::Access::ReadOnly);
  for (std::size_t k = 0; k < disc_.surfaceNode.size(); ++k) {
    const LO i = disc_.surfaceNode[k];
    if (!(m(i, 0) > 0)) continue;
    double A[9];
    for (int q = 0; q < 9; ++q) A[q] = g(i, q) / m(i, 0);
    // cof(A) = det(A) A^-T.
    const double cof[9] = {A[4] * A[8] - A[5] * A[7], A[5] * A[6] - A[3] * A[8], A[3] * A[7] - A[4] * A[6],
                           A[2] * A[7] - A[1] * A[8], A[0] * A[8] - A[2] * A[6], A[1] * A[6] - A[0] * A[7],
                           A[1] * A[5] - A[2] * A[4], A[2] * A[3] - A[0] * A[5], A[0] * A[4] - A[1] * A[3]};
    double* b = &disc_.surfaceAreaVector[3 * k];
    const double nb[3] = {cof[0] * b[0] + cof[1] * b[1] + cof[2] * b[2], cof[3] * b[0] + cof[4] * b[1] + cof[5] * b[2],
                          cof[6] * b[0] + cof[7] * b[1] + cof[8] * b[2]};
    const double ratio = disc_.surfaceArea[k] > 0 ? std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]) / disc_.surfaceArea[k] : 1.0;
    const double len = std::sqrt(nb[0] * nb[0] + nb[1] * nb[1] + nb[2] * nb[2]);
    for (int c = 0; c < 3; ++c) b[c] = nb[c];
    // The tributary area keeps its ratio to |b| (|b| < area at edges, where the normal is an average).
    if (len > 0) {
      disc_.surfaceArea[k] = len / ratio;
      for (int c = 0; c < 3; ++c) disc_.surfaceNormal[3 * k + c] = nb[c] / len;
    }
  }
}

void Simulation::lumpMomentum(double /*dt: v_p comes from reconnectStage*/) {
  // Eq. 29: l_a = sum_p N_a(x_p,n+1) m_p v_p on the new connectivity (v_p: eq. 27, from reconnectStage),
  // v_a = l_a / m_a. Sums to the points' momentum exactly (partition of unity), which is the nodes' before the
  // step. With body-aware supports this is the contact force (eqs. 29-31): a point that seized another body's
  // nodes shares its momentum with them.
  PhaseTimer::Scope scope(timer_, "momentum");
  if (!fields_->has("momentum")) fields_->add("momentum", 3, false, false);
  const auto& off = connectivity_->offsets();
  const auto& nodes = connectivity_->nodes();
  const auto& N = connectivity_->shape();
  {
    auto l = fields_->overlap("momentum").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < disc_.numOverlapNodes(); ++i)
      for (int c = 0; c < 3; ++c) l(i, c) = 0.0;
    for (LO p = 0; p < disc_.numPoints(); ++p) {
      double lp[3];
      for (int c = 0; c < 3; ++c) lp[c] = disc_.mpMass[p] * pointVelocity_[3 * p + c];
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
        for (int c = 0; c < 3; ++c) l(nodes[e], c) += N[e] * lp[c];
    }
  }
  fields_->sumIntoOwners("momentum");
  {
    auto l = fields_->owned("momentum").getLocalViewHost(Tpetra::Access::ReadOnly);
    auto m = fields_->owned("mass").getLocalViewHost(Tpetra::Access::ReadOnly);
    auto v = fields_->owned("velocity").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < disc_.numOwnedNodes; ++i)
      for (int c = 0; c < 3; ++c) v(i, c) = m(i, 0) > 0 ? l(i, c) / m(i, 0) : 0.0;
  }
  applyVelocityConditions();
}

void Simulation::updateStress(long long step, double dt) {
  PhaseTimer::Scope scope(timer_, "stress update");
  const StressReport r = mech_->updateStress(disc_, points_, dF_.data(), dt);
  long long bad = r.badPoint < 0 ? std::numeric_limits<long long>::max() : r.badPoint, first = bad;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MIN, bad, Teuchos::outArg(first));
  if (first != std::numeric_limits<long long>::max()) {
    int body = -1;
    for (LO p = 0; p < disc_.numPoints(); ++p)
      if (static_cast<long long>(disc_.mpGid[p]) == first) body = disc_.mpBody[p];
    int gb = body;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, body, Teuchos::outArg(gb));
    throw Error(ExitCode::Unstable, "run stopped at step " + std::to_string(step) + ": the stress of material point " +
                                        std::to_string(first) + " (body " + std::to_string(gb) +
                                        ") is not a finite number (last good output kept)");
  }
  // Dissipated energy per point, for the next thermal step (eq. A7) and the energy balance.
  const double* D = points_.data("dissipation_power");
  double local = 0, global = 0;
  for (LO p = 0; p < disc_.numPoints(); ++p) {
    const double e = D[p] * disc_.mpVolume[p] * (step > 0 ? dt : 0.0);
    mechHeat_[p] += e;
    local += e;
  }
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, local, Teuchos::outArg(global));
  dissipated_ += global;
}

void Simulation::applyForces(long long step, double dt) {
  // f_a = f_ext - f_int (A5, A6): internal forces from the stresses, gravity m_a g, tractions on the surface
  // nodes; a_a = f_a / m_a; v_n+3/2 = v_n+1/2 + (dt_n + dt_n+1)/2 a_n+1 (central difference with variable steps).
  PhaseTimer::Scope scope(timer_, "forces");
  if (!fields_->has("force")) fields_->add("force", 3, false, false);
  const LO nl = disc_.numOverlapNodes();
  std::vector<double> f(3 * static_cast<std::size_t>(nl), 0.0);
  const double* grad = forceGradients();
  mech_->addInternalForces(disc_, points_, connectivity_->offsets().data(), connectivity_->nodes().data(), grad, f.data());
  {
    auto fo = fields_->overlap("force").getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < nl; ++i)
      for (int c = 0; c < 3; ++c) fo(i, c) = f[3 * i + c];
  }
  fields_->sumIntoOwners("force");
  // nextMechDt_ is already the next step (the stable step of this stress update): v^1/2 = v^0 + dt/2 a^0 at step 0.
  const double h = step == 0 ? 0.5 * nextMechDt_ : 0.5 * (dt + nextMechDt_);
  double trWork = 0;
  {
    auto fo = fields_->owned("force").getLocalViewHost(Tpetra::Access::ReadWrite);
    if (!tractions_.empty()) {
      const std::size_t ns = disc_.surfaceNode.size();
      std::vector<double> xs, ft(3 * ns, 0.0);
      SurfaceState ss = tractionState(xs);
      surf_.K.assign(ns, 0.0);
      ss.curvatureOut = surf_.K.data();
      for (const auto& tr : tractions_) tr->addNodalForces(ss, ft.data());
      {
        auto K = fields_->owned("surface_curvature").getLocalViewHost(Tpetra::Access::ReadWrite);
        for (std::size_t k = 0; k < ns; ++k) K(disc_.surfaceNode[k], 0) = surf_.K[k];
      }
      auto v = fields_->owned("velocity").getLocalViewHost(Tpetra::Access::ReadOnly);
      for (std::size_t k = 0; k < ns; ++k)
        for (int c = 0; c < 3; ++c) {
          fo(disc_.surfaceNode[k], c) += ft[3 * k + c];
          trWork += ft[3 * k + c] * v(disc_.surfaceNode[k], c);
        }
    }
    auto m = fields_->owned("mass").getLocalViewHost(Tpetra::Access::ReadOnly);
    auto v = fields_->owned("velocity").getLocalViewHost(Tpetra::Access::ReadWrite);
    const auto& g = mech_->settings().gravity;
    for (LO i = 0; i < disc_.numOwnedNodes; ++i)
      for (int c = 0; c < 3; ++c) {
        fo(i, c) += m(i, 0) * g[c];
        if (m(i, 0) > 0) v(i, c) += h * fo(i, c) / m(i, 0);
      }
  }
  double gw = 0;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, trWork, Teuchos::outArg(gw));
  tractionWork_ += gw * dt;
  applyVelocityConditions();
  // A node that is not finite or faster than Maximum Speed stops the run.
  long long bad = std::numeric_limits<long long>::max(), first = bad;
  double speed = 0;
  {
    auto v = fields_->owned("velocity").getLocalViewHost(Tpetra::Access::ReadOnly);
    const double vmax = mech_->settings().maxSpeed;
    for (LO i = 0; i < disc_.numOwnedNodes; ++i) {
      const double s = std::sqrt(v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2));
      if (!(s <= vmax) && static_cast<long long>(disc_.nodeGid[i]) < bad) {
        bad = static_cast<long long>(disc_.nodeGid[i]);
        speed = s;
      }
    }
  }
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MIN, bad, Teuchos::outArg(first));
  if (first != std::numeric_limits<long long>::max()) {
    double sp = first == bad ? speed : 0.0, gs = 0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, sp, Teuchos::outArg(gs));
    throw Error(ExitCode::Unstable, "run stopped at step " + std::to_string(step) + ": node " + std::to_string(first) +
                                        " moves at " + sci(gs) + " m/s, above Mechanics/Maximum Speed = " +
                                        sci(mech_->settings().maxSpeed) + " m/s or not finite (last good output kept; a "
                                        "smaller CFL Safety Factor or more artificial viscosity may help)");
  }
  fields_->updateGhosts("velocity");
}

bool Simulation::thermalDue(double t, long long step) const {
  if (!thermal_) return false;
  if (!mech_) return true;
  if (t >= finalTime_ * (1 - 1e-12)) return t > tThermal_;
  if (mech_->settings().thermalEvery > 0) return sinceThermal_ >= mech_->settings().thermalEvery;
  const double interval = adaptive_ ? nextDt_ : timeStep_;
  return t - tThermal_ >= interval * (1 - 1e-9);
}

std::vector<double> Simulation::mechanicsQuantities() {
  // Stored energy, dissipated energy, gravity's potential -sum_p m_p g . x_p, the tractions' work, and their
  // balance with the kinetic energy (J).
  const double W = mech_->storedEnergy(disc_, points_, *comm_);
  const auto& g = mech_->settings().gravity;
  double pot = 0, gp = 0;
  for (LO p = 0; p < disc_.numPoints(); ++p)
    for (int c = 0; c < 3; ++c) pot -= disc_.mpMass[p] * g[c] * disc_.mpX[3 * p + c];
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, pot, Teuchos::outArg(gp));
  return {W, dissipated_, gp, tractionWork_};
}

void Simulation::updateLoadGeometry(double t) {
  if (heatFluxes_.empty()) return;
  std::vector<double> xs;
  const SurfaceState ss = surfaceState(t, xs, t);
  for (const auto& f : heatFluxes_) f->updateGeometry(ss, *comm_);
}

void Simulation::advanceTo(double t) {
  // x = c + R(omega t) (I + G t) (X - c) + v t;  v = omega x R (I + G t)(X - c) + R G (X - c) + v0.
  double R[3][3];
  motion_->rotation(t, R);
  const Motion& mo = *motion_;
  auto x = fields_->owned("position").getLocalViewHost(Tpetra::Access::OverwriteAll);
  auto u = fields_->owned("displacement").getLocalViewHost(Tpetra::Access::OverwriteAll);
  auto v = fields_->owned("velocity").getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (LO i = 0; i < disc_.numOwnedNodes; ++i) {
    const double* X = &disc_.nodeX0[3 * i];
    const double d[3] = {X[0] - mo.c[0], X[1] - mo.c[1], X[2] - mo.c[2]};
    double s[3], gd[3], r[3], rg[3];
    for (int a = 0; a < 3; ++a) {
      gd[a] = mo.G[3 * a] * d[0] + mo.G[3 * a + 1] * d[1] + mo.G[3 * a + 2] * d[2];
      s[a] = d[a] + t * gd[a];
    }
    for (int a = 0; a < 3; ++a) {
      r[a] = R[a][0] * s[0] + R[a][1] * s[1] + R[a][2] * s[2];
      rg[a] = R[a][0] * gd[0] + R[a][1] * gd[1] + R[a][2] * gd[2];
    }
    for (int a = 0; a < 3; ++a) {
      x(i, a) = mo.c[a] + r[a] + mo.v[a] * t;
      u(i, a) = x(i, a) - X[a];
    }
    v(i, 0) = mo.w[1] * r[2] - mo.w[2] * r[1] + rg[0] + mo.v[0];
    v(i, 1) = mo.w[2] * r[0] - mo.w[0] * r[2] + rg[1] + mo.v[1];
    v(i, 2) = mo.w[0] * r[1] - mo.w[1] * r[0] + rg[2] + mo.v[2];
  }
}

std::vector<double> Simulation::globalQuantities(double t, double dt, long long step) {
  // Sums over owned entries: mass, volume, kinetic energy, momentum (3), heat input by the heat fluxes (W) and
  // net force of the tractions (3, N), both evaluated on the owned surface nodes.
  double local[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  {
    auto m = fields_->owned("mass").getLocalViewHost(Tpetra::Access::ReadOnly);
    auto v = fields_->owned("velocity").getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO i = 0; i < disc_.numOwnedNodes; ++i) {
      const double v2 = v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2);
      local[2] += 0.5 * m(i, 0) * v2;
      for (int c = 0; c < 3; ++c) local[3 + c] += m(i, 0) * v(i, c);
    }
  }
  for (LO p = 0; p < disc_.numPoints(); ++p) {
    local[0] += disc_.mpMass[p];
    local[1] += disc_.mpVolume[p];
  }
  if (!heatFluxes_.empty()) {
    auto T = fields_->owned("temperature").getLocalViewHost(Tpetra::Access::ReadOnly);
    std::vector<double> q(static_cast<std::size_t>(disc_.numOwnedNodes), 0.0), dq(q.size(), 0.0);
    surfaceHeat(t, t, T.data(), q.data(), dq.data());
    for (double v : q) local[6] += v;
  }
  if (!tractions_.empty()) {
    const std::size_t ns = disc_.surfaceNode.size();
    std::vector<double> xs, force(3 * ns, 0.0);
    const SurfaceState ss = tractionState(xs);
    for (const auto& tr : tractions_) tr->addNodalForces(ss, force.data());
    for (std::size_t k = 0; k < ns; ++k)
      for (int c = 0; c < 3; ++c) local[7 + c] += force[3 * k + c];
  }
  double global[10];
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, 10, local, global);
  double minRatio = std::numeric_limits<double>::max(), gmin;
  for (LO p = 0; p < disc_.numPoints(); ++p) minRatio = std::min(minRatio, disc_.mpVolume[p] / disc_.mpVolume0[p]);
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MIN, minRatio, Teuchos::outArg(gmin));
  // Internal energy: the lumped nodal enthalpy sum_a sum_p N_a(x_p) m_p e_p(T_a) (J), the quantity the thermal
  // step conserves; and the heat brought in so far, sum over steps of dt Q(t_n+1) (backward Euler's quadrature).
  const double H = totalEnthalpy(pointMaterial_);
  // With the solver, the heat input is the solver's (volumetric sources and prescribed temperatures included),
  // summed per sub-step in thermalStep; the integral's first row is 0.
  const double heatW = thermal_ ? (step == 0 ? global[6] : lastHeatInput_) : global[6];
  if (!thermal_) heatInputIntegral_ += dt * global[6];
  std::vector<double> row = {double(step), t,         dt,        global[0], global[1], global[2], global[3],
                             global[4],    global[5], gmin,      heatW,     global[7], global[8], global[9],
                             H,            heatInputIntegral_};
  if (mech_) {
    const auto mq = mechanicsQuantities();
    row.insert(row.end(), mq.begin(), mq.end());
    // KE + W + potential + dissipated - work done by tractions: constant for a closed system.
    row.push_back(global[2] + mq[0] + mq[2] + mq[1] - mq[3]);
  }
  if (thermal_) {
    row.insert(row.end(), moduleHeatIntegral_.begin(), moduleHeatIntegral_.end());
    if (prescribedT_) row.push_back(constraintHeatIntegral_);
    lastMaxTemperature_ = maxTemperature();
    row.push_back(lastMaxTemperature_);
    row.push_back(meltPool_ ? meltNow_.volume : moltenVolume());  // the melt pool has summed it already
    if (meltPool_) row.insert(row.end(), {meltNow_.length, meltNow_.width, meltNow_.depth});
  }
  return row;
}

double Simulation::maxTemperature() const {
  double m = -std::numeric_limits<double>::infinity(), g = m;
  auto T = fields_->owned("temperature").getLocalViewHost(Tpetra::Access::ReadOnly);
  for (LO i = 0; i < disc_.numOwnedNodes; ++i) m = std::max(m, T(i, 0));
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, m, Teuchos::outArg(g));
  return g;
}

double Simulation::moltenVolume() const {
  double v = 0, g = 0;
  for (LO p = 0; p < disc_.numPoints(); ++p)
    if (points_.data("phase")[p] >= 0.5) v += disc_.mpVolume[p];
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, v, Teuchos::outArg(g));
  return g;
}

MeltPoolSize Simulation::updateMeltPool() {
  MeltPoolField f;
  f.pointT = points_.data("temperature");
  auto T = fields_->overlap("temperature").getLocalViewHost(Tpetra::Access::ReadOnly);
  f.nodeT = T.data();
  f.nodeX = connectivity_->nodePositions().data();
  f.offsets = connectivity_->offsets().data();
  f.nodes = connectivity_->nodes().data();
  f.gradient = connectivity_->gradient().data();
  f.shape = connectivity_->shape().data();
  f.lme = connectivity_->parameters().lme;
  return meltPool_->update(disc_, f, *comm_);
}

void Simulation::writeMeltPoolSummary() {
  const TrackSummary tr = meltPool_->track(disc_, *comm_);
  const auto um = [](double m) { return fixed(1e6 * m, 1); };
  log_.line("melt pool: track of " + std::to_string(tr.sections.size()) + " sections (" +
            std::to_string(tr.sectionsCounted) + " in the mean): width mean " + um(tr.meanWidth) + " um, max " +
            um(tr.maxWidth) + " um; depth below the substrate top (z = " + um(meltPool_->substrateTop()) +
            " um) mean " + um(tr.meanDepth) + " um, max " + um(tr.maxDepth) + " um");
  log_.line("  particles: " + std::to_string(tr.meltedParticles) + " of " + std::to_string(tr.particles) +
            " melted entirely, " + std::to_string(tr.touchedParticles) + " in part or entirely; melted-particle ratio " +
            fixed(tr.meltedParticleRatio, 4) + " (by volume)");
  runOnRoot(*comm_, [&] {
    std::ofstream f(runDir_ + "/melt_pool_track.csv");
    f << "section_center_m,width_m,depth_m\n" << std::setprecision(10);
    for (const auto& s : tr.sections) f << s.s << "," << s.width << "," << s.depth << "\n";
    if (!f.flush()) throw Error(ExitCode::Output, "output error: cannot write " + runDir_ + "/melt_pool_track.csv");
  });
}

void Simulation::checkProbes() {
  // Before any output: a probe outside every body (farther than kProbeOutsideTolerance h) is an input error.
  for (const auto& o : outputs_) {
    const std::vector<double> probes = o.second->probePoints();
    if (probes.empty()) continue;
    gatherOverlapPositions();
    const ProbeValues pv = evaluateProbes(*comm_, disc_, connectivity_->parameters().lme, probes, overlapX_, {});
    for (std::size_t k = 0; k < pv.offset.size(); ++k) {
      if (pv.offset[k] <= kProbeOutsideTolerance * pv.spacing[k]) continue;
      std::ostringstream os;
      os << std::setprecision(6) << "probe " << k << " at (" << probes[3 * k] << ", " << probes[3 * k + 1] << ", "
         << probes[3 * k + 2] << ") m is outside every body";
      if (std::isfinite(pv.offset[k])) os << " (the body ends " << pv.offset[k] << " m before it, on the line to its nearest material point)";
      const bool listed = input_->sublist("Output").sublist(o.first).isParameter("Points");
      const std::size_t nListed = listed ? input_->sublist("Output").sublist(o.first).get<Teuchos::Array<double>>("Points").size() / 3 : 0;
      throw InputError(ctx("Output").child(o.first), k < nListed ? "Points" : "Line Start",
                       os.str(), "points inside or on a body (up to " + fixed(kProbeOutsideTolerance, 2) +
                                     " h outside, h the local point spacing, e.g. a curved surface's facets)");
    }
  }
}

void Simulation::writeSnapshot(long long step, double t, const std::vector<bool>& due) {
  PhaseTimer::Scope scope(timer_, "output");
  Snapshot s;
  s.step = step;
  s.time = t;
  std::vector<std::vector<double>> nodeData;
  const auto names = fields_->outputNames();
  for (const auto& n : names) nodeData.push_back(fields_->ownedInterleaved(n));
  PointSetView nodes;
  nodes.name = "nodes";
  nodes.count = static_cast<std::size_t>(disc_.numOwnedNodes);
  nodes.globalIds = disc_.nodeGid.data();
  const std::vector<double>& pos = nodeData[0];  // "position" is registered first
  nodes.position = pos.data();
  for (std::size_t i = 1; i < names.size(); ++i)  // position is the geometry, not an attribute
    nodes.fields.push_back({names[i], fields_->components(names[i]), nodeData[i].data()});
  PointSetView points;
  points.name = "material_points";
  points.count = static_cast<std::size_t>(disc_.numPoints());
  points.globalIds = disc_.mpGid.data();
  points.position = disc_.mpX.data();
  for (const auto& n : points_.names(kPointOutput)) points.fields.push_back({n, points_.components(n), points_.data(n)});
  s.sets = {nodes, points};
  for (std::size_t k = 0; k < outputs_.size(); ++k) {
    if (!due[k]) continue;
    const std::vector<double> probes = outputs_[k].second->probePoints();
    if (probes.empty()) {
      outputs_[k].second->write(s);
      continue;
    }
    // The writer's probes: the temperature interpolated at each (rank 0 holds them all).
    gatherOverlapPositions();
    auto T = fields_->overlap("temperature").getLocalViewHost(Tpetra::Access::ReadOnly);
    const ProbeValues pv = evaluateProbes(*comm_, disc_, connectivity_->parameters().lme, probes, overlapX_, {T.data()});
    if (pv.failed > 0 && !probeWarned_) {
      probeWarned_ = true;
      log_.line("warning: " + std::to_string(pv.failed) + " probe(s) of output '" + outputs_[k].first +
                "' are not inside a body (no LME weights): written as NaN");
    }
    const bool root = comm_->getRank() == 0;
    std::vector<long long> ids(root ? probes.size() / 3 : 0);
    std::iota(ids.begin(), ids.end(), 0LL);
    PointSetView ps;
    ps.name = "probes";
    ps.count = ids.size();
    ps.globalIds = ids.data();
    ps.position = probes.data();
    ps.fields = {{"temperature", 1, root ? pv.values.data() : nullptr}};
    Snapshot withProbes = s;
    withProbes.sets.push_back(ps);
    outputs_[k].second->write(withProbes);
  }
}

void Simulation::reserveRunDirectory() {
  if (!restartFrom_.empty() || runDirectory_) return;
  runOnRoot(*comm_, [&] {
    runDirectory_ = std::make_unique<RunDirectory>();
    runDirectory_->stage(runDir_, overwrite_);
  });
}

RunSummary Simulation::run() {
  try {
    return runLoop();
  } catch (const std::exception& e) {
    log_.fileOnly(std::string("hotm: ") + e.what());  // the driver prints it to stderr
    throw;
  }
}

RunSummary Simulation::runLoop() {
  if (!setupDone_) throw Error(ExitCode::Internal, "Simulation::run() before setup()");
  const auto wallStart = std::chrono::steady_clock::now();
  TimeHistory history;
  const bool restart = !restartFrom_.empty();
  MPI_Comm rawComm = *Teuchos::rcp_dynamic_cast<const Teuchos::MpiComm<int>>(comm_)->getRawMpiComm();
  lastOutputTime_.assign(outputs_.size(), 0.0);
  lastOutputStep_.assign(outputs_.size(), 0);
  if (restart) {
    // Into the same directory: the log goes on, the time history and the writers' files are cut back to the
    // checkpoint (what a killed run wrote after it goes), and this run's input is kept beside the first one.
    PhaseTimer::Scope scope(timer_, "restart");
    runOnRoot(*comm_, [&] {
      runDirectory_ = std::make_unique<RunDirectory>();  // locks the run directory (exit 5 if another run holds it)
      runDir_ = runDirectory_->adopt(runDir_);
      log_.attach(runDir_ + "/run.log", true);
    });
    broadcastString(*comm_, runDir_);
    restoreCheckpoint();
    runOnRoot(*comm_, [&] {
      std::ofstream copy(runDir_ + "/input_restart_" + std::to_string(stepNow_) + ".xml");
      copy << inputText_;
      if (!copy.flush()) throw Error(ExitCode::Output, "output error: cannot write the input copy into " + runDir_);
      history.reopen(runDir_ + "/time_history.csv", historyPosition_);
    });
    for (std::size_t k = 0; k < outputs_.size(); ++k)
      outputs_[k].second->reopen(runDir_, outputs_[k].first, rawComm, writerStates_[k]);
  }
  if (!restart) {
    PhaseTimer::Scope scope(timer_, "output");
    // The run writes into a new directory beside the run directory; it replaces a previous run only once the
    // first output is written (below).
    std::string writeDir;
    runOnRoot(*comm_, [&] {
      if (!runDirectory_) {
        runDirectory_ = std::make_unique<RunDirectory>();
        writeDir = runDirectory_->stage(runDir_, overwrite_);
      } else {
        writeDir = runDirectory_->writePath();  // staged by reserveRunDirectory()
      }
    });
    broadcastString(*comm_, writeDir);
    runDir_ = writeDir;
    runOnRoot(*comm_, [&] {
      log_.attach(runDir_ + "/run.log");
      std::ofstream copy(runDir_ + "/input.xml");
      copy << inputText_;
      if (!copy.flush()) throw Error(ExitCode::Output, "output error: cannot write " + runDir_ + "/input.xml");
      std::vector<std::string> columns = {"step", "time_s", "dt_s", "mass_kg", "volume_m3", "kinetic_energy_J",
                                                   "momentum_x_kg_m_per_s", "momentum_y_kg_m_per_s",
                                                   "momentum_z_kg_m_per_s", "min_volume_ratio", "heat_input_W",
                                                   "traction_force_x_N", "traction_force_y_N", "traction_force_z_N",
                                                   "enthalpy_J", "heat_input_integral_J"};
      for (const auto& c : historyExtraColumns()) columns.push_back(c);
      history.open(runDir_ + "/time_history.csv", columns);
    });
    for (auto& o : outputs_) o.second->open(runDir_, o.first, *Teuchos::rcp_dynamic_cast<const Teuchos::MpiComm<int>>(comm_)->getRawMpiComm());
  }
  const std::string finalRunDir = normaliseRunDirectory(input_->sublist("Output").get<std::string>("Run Directory"));
  log_.line("  run directory: " + finalRunDir);

  // Planned steps in floating point first: Final Time / Time Step can exceed a long long.
  // With mechanics the count is an estimate from the first stable step (the step follows the state).
  const double stepsNeeded = finalTime_ > 0 ? std::ceil(finalTime_ / (mech_ ? nextMechDt_ : timeStep_) - 1e-9) : 0.0;
  // A restart keeps the mechanics' estimate (it came from the first step); the fixed-step count follows the input.
  if (!(restart && mech_)) plannedSteps_ = stepsNeeded >= double(maxSteps_) ? maxSteps_ : static_cast<long long>(stepsNeeded);
  const long long plannedSteps = plannedSteps_;
  const long long statusEvery = statusInterval_ > 0 ? statusInterval_ : std::max<long long>(1, plannedSteps / 20);
  // A long run (often a typo in Final Time or Time Step) says so at once and shows its first step, so that it
  // never looks hung.
  const bool manySteps = plannedSteps > 1000000;
  if (manySteps)
    log_.line("  this run takes " + std::to_string(plannedSteps) + " steps (Final Time " + sci(finalTime_) + " s / step " +
              sci(mech_ ? nextMechDt_ : timeStep_) + " s" + (stepsNeeded > double(maxSteps_) ? ", capped by Maximum Steps" : "") +
              "); the first step's status follows");
  const int historyEvery = input_->sublist("Output").get<int>("Time History Interval");

  double t = restart ? tNow_ : 0.0;
  long long step = restart ? stepNow_ : 0;
  std::vector<double>& lastOutputTime = lastOutputTime_;
  std::vector<long long>& lastOutputStep = lastOutputStep_;
  if (!restart) {
    if (!mech_) advanceTo(0);
    const std::vector<bool> all(outputs_.size(), true);
    writeSnapshot(0, 0, all);
    if (meltPool_) meltNow_ = updateMeltPool();
    auto g = globalQuantities(0, 0, 0);
    initialEnthalpy_ = g[14];
    if (mech_) initialMechBalance_ = g[20];  // mechanical_energy_balance_J
    runOnRoot(*comm_, [&] { history.row(g); });
    nextDt_ = timeStep_;
  }
  if (!restart) runOnRoot(*comm_, [&] { runDirectory_->commit(); });  // the first output is written: swap the new run in
  const auto loopStart = std::chrono::steady_clock::now();
  auto lastCheckpoint = loopStart;
  installSignalHandlers();
  int stopSignal = 0;
  // The thermal part of a status line: since the last status line, Newton iterations per (sub-)step and Krylov
  // iterations per Newton iteration; the hottest node; the melt pool now.
  long long newtonMark = 0, krylovMark = 0, subMark = 0;
  const auto thermalStatus = [&]() -> std::string {
    if (!thermal_) return "";
    const double subs = double(std::max<long long>(1, thermalSubsteps_ - subMark));
    const double newt = double(thermalNewton_ - newtonMark);
    std::string out = " | T max " + fixed(lastMaxTemperature_, 0) + " K, Newton " + fixed(newt / subs, 1) + "/step, Krylov " +
                      fixed(double(thermalKrylov_ - krylovMark) / std::max(1.0, newt), 1) + "/Newton";
    newtonMark = thermalNewton_;
    krylovMark = thermalKrylov_;
    subMark = thermalSubsteps_;
    if (meltPool_)
      out += " | pool " + fixed(1e6 * meltNow_.length, 0) + " x " + fixed(1e6 * meltNow_.width, 0) + " x " +
             fixed(1e6 * meltNow_.depth, 0) + " um";
    return out;
  };
  const bool timeDriven = adaptive_ || mech_;
  const auto finished = [&] { return timeDriven ? (t >= finalTime_ || step >= maxSteps_) : step >= plannedSteps; };
  while (!finished()) {
    // One step, as the paper's algorithm (sec. 3.1, appendix A): the mechanical stages at the temperature of the
    // last thermal step, then the thermal step on the deformed configuration when it is due.
    const double tNext = nextTime(t, step);
    const double dt = tNext - t;
    {
      PhaseTimer::Scope scope(timer_, "step");
      moveNodes(tNext, dt);              // central difference x += dt v, or the prescribed motion
      t = tNext;
      tNow_ = t;
      ++step;
      ++sinceThermal_;
      if (updatePoints(step)) {      // OTM: x_p, F, V, rho, h with the previous shape functions
        reconnectStage(step);            // neighbours, LME, lumped mass, corrected gradients, loads' geometry
        if (mech_) {
          if (mech_->settings().relumpMomentum) lumpMomentum(dt);  // eq. 29
          updateStress(step, dt);        // stress models and artificial viscosity
          if (mech_->settings().fixedStep <= 0) nextMechDt_ = mechanicalStep();
          applyForces(step, dt);         // f_ext - f_int -> v_n+3/2; boundary conditions; instability checks
        }
      }
    }
    const bool thermalRan = thermalDue(t, step);
    if (thermalRan) {
      PhaseTimer::Scope scope(timer_, "thermal step");
      thermalStep(step, t, mech_ ? t - tThermal_ : dt);
      tThermal_ = t;
      sinceThermal_ = 0;
    }
    // The pool is measured when the temperatures change: with mechanics, at the thermal steps only (between them
    // the nodes move the isotherm by at most the flow speed times the thermal step, and the measure cost a third
    // of the melt track's run when taken at each of its ~30 mechanical steps per thermal step).
    if (meltPool_ && (thermalRan || !mech_)) {
      PhaseTimer::Scope scope(timer_, "melt pool");
      meltNow_ = updateMeltPool();
    }
    {
      // The global sums only when a row is written (they cost a surface-heat and a traction evaluation); without
      // the thermal solver they also integrate the heat input, so every step.
      PhaseTimer::Scope scope(timer_, "history");
      if (step % historyEvery == 0 || !thermal_) {
        auto g = globalQuantities(t, dt, step);
        if (step % historyEvery == 0) runOnRoot(*comm_, [&] { history.row(g); });
      } else {
        lastMaxTemperature_ = maxTemperature();  // for the status line
      }
    }
    std::vector<bool> due(outputs_.size(), false);
    bool anyDue = false;
    for (std::size_t k = 0; k < outputs_.size(); ++k) {
      const Output& o = *outputs_[k].second;
      const bool byStep = o.stepInterval() > 0 && step % o.stepInterval() == 0;
      const bool byTime = o.timeInterval() > 0 && t - lastOutputTime[k] >= o.timeInterval() * (1 - 1e-9);
      const bool last = finished() && lastOutputStep[k] != step;  // the final state is always written
      if (byStep || byTime || last) {
        due[k] = anyDue = true;
        // The final snapshot does not move the time schedule: a restart that extends the run keeps it.
        if (byStep || byTime) lastOutputTime[k] = t;
        lastOutputStep[k] = step;
      }
    }
    if (anyDue) writeSnapshot(step, t, due);
    if (step % statusEvery == 0 || finished() || (manySteps && step == 1)) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart).count();
      const double eta = timeDriven ? (t > 0 ? wall * (finalTime_ - t) / t : 0.0)
                                   : wall * double(plannedSteps - step) / double(step);
      const double pts = std::max<double>(1.0, double(lastDiag_.points));
      log_.line("step " + std::to_string(step) + (timeDriven ? std::string() : "/" + std::to_string(plannedSteps)) + "  t = " + sci(t) +
                " s  dt = " + sci(dt, 2) + " s  wall " + fixed(wall) + " s  ETA " + fixed(eta) + " s  | LME " +
                fixed(double(lastDiag_.neighbors) / pts, 1) + " nodes/pt, " +
                fixed(double(lastDiag_.newtonIterations) / pts, 2) + " its/pt (max " +
                std::to_string(lastDiag_.maxIterations) + ")" + thermalStatus());
      if (mech_ && mech_->settings().fixedStep <= 0)
        log_.fileOnly("  step limits: points' CFL " + sci(lastStepLimits_[0], 3) + " s, nodes " +
                      sci(lastStepLimits_[1], 3) + " s (node " + std::to_string(lastStepNode_) + "), tractions " +
                      sci(lastStepLimits_[2], 3) + " s");
    }
    // Checkpoint stage: the signal flags and the wall clock, polled on all ranks together once per step.
    const bool wallDue = checkpointWall_ > 0 &&
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - lastCheckpoint).count() >= checkpointWall_;
    bool asked = false;
    const SignalRequest req = pollSignals(rawComm, wallDue, &stopSignal, &asked);
    if (req == SignalRequest::Stop) {
      // A snapshot for every writer that has none of this step (not counted as scheduled: a restart keeps the
      // schedule of the uninterrupted run), then the checkpoint.
      std::vector<bool> extra(outputs_.size(), false);
      bool any = false;
      for (std::size_t k = 0; k < outputs_.size(); ++k) any = (extra[k] = lastOutputStep[k] != step) || any;
      if (any) writeSnapshot(step, t, extra);
      historyPosition_ = 0;
      runOnRoot(*comm_, [&] { historyPosition_ = history.position(); });
      checkpointStage(step, t, signalName(stopSignal), true);
      lastCheckpoint = std::chrono::steady_clock::now();
      break;
    }
    const bool byStep = checkpointEvery_ > 0 && step % checkpointEvery_ == 0;
    if (byStep || asked || (checkpointAtEnd_ && finished())) {
      historyPosition_ = 0;
      if (comm_->getRank() == 0) historyPosition_ = history.position();
      const char* why = finished() ? "end" : byStep ? "step interval" : wallDue ? "wall time" : "SIGUSR1";
      checkpointStage(step, t, why, finished() || std::string(why) == "SIGUSR1");
      lastCheckpoint = std::chrono::steady_clock::now();
    }
  }
  restoreSignalHandlers();
  if (meltPool_) writeMeltPoolSummary();
  if (step >= maxSteps_ && t < finalTime_)
    log_.line("stopped at Maximum Steps = " + std::to_string(maxSteps_) + " before Final Time");
  for (auto& o : outputs_) o.second->close();

  RunSummary sum;
  sum.steps = step;
  sum.finalTime = t;
  sum.runDirectory = finalRunDir;
  sum.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  const auto g = globalQuantities(t, 0, step);
  log_.line("summary: " + std::to_string(step) + " steps to t = " + sci(t) + " s; mass " + sci(g[3], 6) +
            " kg; volume " + sci(g[4], 6) + " m^3; kinetic energy " + sci(g[5], 6) + " J; min V/V0 " + fixed(g[9], 6));
  if (contact_)
    log_.line("contact: " + std::to_string(contact_->seizures()) + " seizures (point, body) over the run" +
              (contact_->overflow() > 0 ? ", " + std::to_string(contact_->overflow()) + " refused (slots full)" : "") +
              "; at the end " + std::to_string(contact_->crossEntries()) + " support entries across bodies, " +
              std::to_string(contact_->surfaceNodesInContact()) + " surface nodes in contact (no surface loads)");
  if (mech_) {
    const auto mq = mechanicsQuantities();
    log_.line("mechanics: stored energy " + sci(mq[0], 6) + " J, dissipated " + sci(mq[1], 6) + " J, gravity potential " +
              sci(mq[2], 6) + " J, traction work " + sci(mq[3], 6) + " J; balance KE + W + potential + dissipated - work " +
              sci(g[5] + mq[0] + mq[2] + mq[1] - mq[3], 6) + " J (initial " + sci(initialMechBalance_, 6) + " J)");
    if (mech_->settings().fixedStep <= 0)
      log_.line("  step limits: " + std::to_string(stepLimits_[0]) + " steps set by the points' CFL step, " +
                std::to_string(stepLimits_[1]) + " by the nodes' stable step, " + std::to_string(stepLimits_[2]) +
                " by the tractions'");
    if (correctionCalls_ > 0)
      log_.line("  gradient correction: " + std::to_string(correctionCalls_) + " connectivities, " +
                std::to_string(correctionSolves_) + " solves, " +
                fixed(double(correctionIterations_) / double(std::max(1LL, correctionSolves_)), 1) +
                " CG iterations per solve, " + std::to_string(correctionCoarseBuilds_) + " coarse levels built, largest defect used " +
                sci(correctionMaxDefect_) + ", " +
                std::to_string(correctionUnconverged_) + " not converged to Correction Tolerance, " +
                std::to_string(correctionFallbacks_) + " with Jacobi-preconditioned CG");
    long long left = 0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, surfaceNodesLeft_, Teuchos::outArg(left));
    if (left > 0)
      log_.line("  surface geometry: " + std::to_string(left) + " surface-node updates kept the previous area vector "
                "(a triangle's vertex was not on the rank)");
  }
  log_.line("meshfree: " + std::to_string(ghostRebuilds_) + " ghost-layer rebuilds; " + std::to_string(totalEnlarged_) +
            " support enlargements; " + std::to_string(totalNotConverged_) + " LME evaluations not converged");
  if (thermal_) {
    log_.line("thermal: " + thermal_->integrator() + ", " + std::to_string(thermalSubsteps_) + " steps (" +
              std::to_string(thermalRejected_) + " rejected), " + std::to_string(thermalNewton_) + " Newton and " +
              std::to_string(thermalKrylov_) + " Krylov iterations; heat input " + sci(heatInputIntegral_, 6) +
              " J, enthalpy change " + sci(g[14] - initialEnthalpy_, 6) + " J" +
              (thermal_->integrator() == "BDF2"
                   ? " (they differ by " + sci(std::abs(g[14] - initialEnthalpy_ - heatInputIntegral_) /
                                                  std::max(std::abs(heatInputIntegral_), 1e-300), 2) +
                         " relative: BDF2 conserves energy only to its O(dt^2) truncation error, Backward Euler exactly)"
                   : ""));
    long long massless = 0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, transferMassless_, Teuchos::outArg(massless));
    if (enthalpyTransfer_[0])
      log_.line("  temperatures carried across the reconnections conservatively (enthalpy transfer); " +
                std::to_string(massless) + " node visits without mass kept their temperature");
    // A heat flux that brought nothing over the run: its beam, box, normals or time window never met the surface.
    for (std::size_t m = 0; m < heatFluxes_.size(); ++m)
      if (!heatFluxes_[m]->prescribesTemperature() && moduleHeatIntegral_[m] == 0.0 && step > 0)
        log_.line("warning: the heat flux '" + heatFluxNames_[m] + "' brought no heat during the run (its beam, box, "
                  "normals or time window never met the surface)");
    const double us = 1e6 * comm_->getSize() / std::max(1.0, double(disc_.numGlobalNodes)) / double(std::max<long long>(1, thermalSubsteps_));
    log_.line("  thermal cost per node per step (core-us, rank 0 time x ranks): pattern " +
              fixed(us * thermalTimes_[0], 3) + ", assembly " + fixed(us * thermalTimes_[1], 3) + ", solve " +
              fixed(us * thermalTimes_[2], 3) + ", residual " + fixed(us * thermalTimes_[3], 3));
  }
  log_.line(std::string("time per phase (rank 0, ") + PhaseTimer::clockName() + "):");
  for (const auto& n : timer_.names()) log_.line("  " + n + ": " + fixed(timer_.total(n), 3) + " s");
  if (step > 0 && disc_.numGlobalPoints > 0) {
    // Rank 0's times times the rank count: core-microseconds if the ranks are balanced. The connectivity is built
    // step + 1 times (once at set-up), the kinematic update and the step step times.
    const double us = 1e6 * comm_->getSize() / double(disc_.numGlobalPoints);
    log_.line("  cost per material point (core-us, rank 0 time x ranks): step " +
              fixed(us * timer_.total("step") / double(step), 4) + ", neighbour search " +
              fixed(us * timer_.total("  of which neighbour search") / double(step + 1), 4) + ", LME " +
              fixed(us * timer_.total("  of which LME shape functions") / double(step + 1), 4) + ", kinematic update " +
              fixed(us * timer_.total("kinematic update") / double(step), 4));
    log_.line("  LME at the last step: " + fixed(double(lastDiag_.neighbors) / double(lastDiag_.points), 1) +
              " support nodes per point, " + fixed(double(lastDiag_.newtonIterations) / double(lastDiag_.points), 2) +
              " Newton iterations per point (max " + std::to_string(lastDiag_.maxIterations) + ")");
  }
  std::string files = "time_history.csv, run.log, input.xml";
  for (const auto& o : outputs_)
    for (const auto& f : o.second->files()) files += ", " + f;
  log_.line("results in " + sum.runDirectory + ": " + files);
  if (stopSignal != 0) {
    sum.interrupted = true;
    log_.line("interrupted at step " + std::to_string(step) + ", t = " + sci(t, 6) + " s (" + signalName(stopSignal) +
              "): snapshot and checkpoint written; restart with: hotm --restart " + sum.runDirectory +
              (comm_->getSize() > 1 ? " (under mpirun as before)" : ""));
  }
  return sum;
}

}  // namespace hotm

namespace hotm {

namespace {

// The first place where two validated inputs differ in something a restart may not change ("" if none).
// path: the list path below HOTM; mayDiffer says which paths a restart may change.
std::string firstDifference(const Teuchos::ParameterList& was, const Teuchos::ParameterList& now,
                            std::vector<std::string>& path,
                            const std::function<bool(const std::vector<std::string>&)>& mayDiffer) {
  const auto where = [&](const std::string&) {  // path holds the entry's name already
    std::string s = "HOTM";
    for (const auto& p : path) s += " -> " + p;
    return s;
  };
  for (auto it = now.begin(); it != now.end(); ++it) {
    const std::string& name = now.name(it);
    path.push_back(name);
    const bool free = mayDiffer(path);
    std::string d;
    if (!was.isParameter(name)) {
      if (!free || now.entry(it).isList()) d = where(name) + " is new (the checkpoint's input has no such entry)";
    } else if (now.entry(it).isList() && was.getEntry(name).isList()) {
      d = firstDifference(was.sublist(name), now.sublist(name), path, mayDiffer);
    } else if (!free && !(now.entry(it) == was.getEntry(name))) {
      std::ostringstream a, b;
      a << was.getEntry(name).getAny(false);
      b << now.entry(it).getAny(false);
      d = where(name) + " is " + b.str() + ", the checkpoint's run had " + a.str();
    }
    path.pop_back();
    if (!d.empty()) return d;
  }
  for (auto it = was.begin(); it != was.end(); ++it) {
    path.push_back(was.name(it));
    const bool free = mayDiffer(path) && !was.entry(it).isList();
    path.pop_back();
    if (!now.isParameter(was.name(it)) && !free)
      return where(was.name(it)) + " is missing (the checkpoint's input has it)";
  }
  return "";
}

}  // namespace

std::string Simulation::validatedInputXml() const {
  std::ostringstream os;
  Teuchos::writeParameterListToXmlOStream(*input_, os);
  return os.str();
}

void Simulation::checkRestartInput(const CheckpointInfo& info) const {
  // Both sides through the same XML round trip, so that equal inputs compare equal.
  Teuchos::RCP<Teuchos::ParameterList> was, now = Teuchos::getParametersFromXmlString(validatedInputXml());
  try {
    was = Teuchos::getParametersFromXmlString(info.input);
  } catch (const std::exception&) {
    throw Error(ExitCode::Input, formatFileError("restart", restartFrom_, "the checkpoint's input cannot be read"));
  }
  // What a restart may change: the end of the run, output and checkpoint settings, the loads' parameters (a laser
  // path, a power) but not which loads there are (they are time-history columns) nor their Types.
  const auto mayDiffer = [](const std::vector<std::string>& p) {
    if (p.empty()) return false;
    if (p[0] == "Checkpoint") return true;
    if (p[0] == "Time") return p.size() == 2 && (p[1] == "Final Time" || p[1] == "Maximum Steps");
    if (p[0] == "Output") return p.size() == 2 || p[2] != "Type";
    if (p[0] == "Heat Fluxes" || p[0] == "Tractions") return p.size() >= 3 && p[2] != "Type";
    return false;
  };
  std::vector<std::string> path;
  const std::string d = firstDifference(*was, *now, path, mayDiffer);
  if (!d.empty())
    throw Error(ExitCode::Input,
                formatFileError("restart", inputPath_, "the input differs from the run being continued: " + d,
                                "a restart may change Time/Final Time, Time/Maximum Steps, the Output settings and "
                                "writers' intervals, the parameters of Heat Fluxes and Tractions (a laser path), and "
                                "Checkpoint; not the geometry, mesh, materials, regions, stress models, solvers, "
                                "time stepping, nor which loads and writers there are (docs/restart.md)"));
}

std::uint64_t Simulation::meshFingerprint() const {
  std::uint64_t h = 0, g = 0;
  for (LO i = 0; i < disc_.numOwnedNodes; ++i) h += hashEntity(disc_.nodeGid[i], &disc_.nodeX0[3 * i], 3);
  for (LO p = 0; p < disc_.numPoints(); ++p) h += hashEntity(~disc_.mpGid[p], &disc_.mpVolume0[p], 1);
  MPI_Allreduce(&h, &g, 1, MPI_UINT64_T, MPI_SUM, *Teuchos::rcp_dynamic_cast<const Teuchos::MpiComm<int>>(comm_)->getRawMpiComm());
  return g;
}

void Simulation::registerRestartState() {
  // The clock and step control, the integrals and counters of the summary, the writers' and the time history's
  // positions. Fields live in the registries (NodalFields, PointFields) and are not listed here.
  RestartState& r = restart_;
  r.addCount("step", &stepNow_);
  r.addDouble("time", &tNow_);
  r.addDouble("next_adaptive_step", &nextDt_);
  r.addDouble("next_mechanical_step", &nextMechDt_);
  r.addDouble("last_thermal_time", &tThermal_);
  r.addCount("steps_since_thermal", &sinceThermal_);
  r.addCount("planned_steps", &plannedSteps_);
  r.addDouble("dissipated_energy", &dissipated_);
  r.addDouble("traction_work", &tractionWork_);
  r.addDouble("mechanical_heat_integral", &mechHeatIntegral_);
  r.addDouble("heat_input_integral", &heatInputIntegral_);
  r.addDouble("constraint_heat_integral", &constraintHeatIntegral_);
  r.addDoubles("module_heat_integrals", &moduleHeatIntegral_);
  r.addDouble("last_heat_input", &lastHeatInput_);
  r.addDouble("initial_enthalpy", &initialEnthalpy_);
  r.addDouble("initial_mechanical_balance", &initialMechBalance_);
  r.addDouble("last_max_temperature", &lastMaxTemperature_);
  r.addDouble("ghost_radius", &ghostRadius_);
  const std::pair<const char*, long long*> counters[] = {
      {"thermal_newton", &thermalNewton_}, {"thermal_krylov", &thermalKrylov_}, {"thermal_substeps", &thermalSubsteps_},
      {"thermal_rejected", &thermalRejected_}, {"ghost_rebuilds", &ghostRebuilds_},
      {"support_enlargements", &totalEnlarged_}, {"lme_not_converged", &totalNotConverged_},
      {"correction_iterations", &correctionIterations_}, {"correction_solves", &correctionSolves_},
      {"correction_unconverged", &correctionUnconverged_}, {"correction_fallbacks", &correctionFallbacks_},
      {"enthalpy_transfer_massless", &transferMassless_}};
  for (const auto& c : counters) r.addCount(c.first, c.second);
  if (contact_) r.addCount("contact_seizures", &contact_->seizures());
  r.addDouble("melt_pool_length", &meltNow_.length);
  r.addDouble("melt_pool_width", &meltNow_.width);
  r.addDouble("melt_pool_depth", &meltNow_.depth);
  r.addDouble("melt_pool_volume", &meltNow_.volume);
  r.addDoubles("writer_last_output_time", &lastOutputTime_);
  r.addCounts("writer_last_output_step", &lastOutputStep_);
  r.addCount("time_history_bytes", &historyPosition_);
  writerStates_.assign(outputs_.size(), "");
  for (std::size_t k = 0; k < outputs_.size(); ++k)
    r.addText("writer:" + outputs_[k].first, [this, k] { return outputs_[k].second->restartState(); },
              [this, k](const std::string& s) { writerStates_[k] = s; });
}

std::vector<CheckpointSet> Simulation::checkpointSets() {
  std::vector<CheckpointSet> sets(3);
  CheckpointSet& nodes = sets[0];
  nodes.name = "nodes";
  nodes.count = static_cast<std::size_t>(disc_.numOwnedNodes);
  nodes.globalIds = disc_.nodeGid.data();
  for (const std::string& n : fields_->restartNames())
    nodes.columns.push_back({n, fields_->components(n), [this, n](std::vector<double>& out) { out = fields_->ownedInterleaved(n); },
                             [this, n](const std::vector<double>& in) { fields_->setOwnedInterleaved(n, in); }});
  for (const NodalFields::State& st : fields_->states()) nodes.columns.push_back({st.name, st.components, st.save, st.load});
  CheckpointSet& points = sets[1];
  points.name = "material_points";
  points.count = static_cast<std::size_t>(disc_.numPoints());
  points.globalIds = disc_.mpGid.data();
  for (const std::string& n : points_.names(kPointRestart)) {
    const int c = points_.components(n);
    const std::size_t len = points.count * static_cast<std::size_t>(c);
    points.columns.push_back({n, c, [this, n, len](std::vector<double>& out) { out.assign(points_.data(n), points_.data(n) + len); },
                              [this, n](const std::vector<double>& in) { std::copy(in.begin(), in.end(), points_.data(n)); }});
    if (points_.spec(n).flags & kPointKeepOld)
      points.columns.push_back({n + ":old", c,
                                [this, n, len](std::vector<double>& out) { out.assign(points_.old(n), points_.old(n) + len); },
                                [this, n](const std::vector<double>& in) { std::copy(in.begin(), in.end(), points_.old(n)); }});
  }
  // The surface's moved geometry (mechanics moves the area vectors by Nanson's formula).
  CheckpointSet& surf = sets[2];
  surf.name = "surface_nodes";
  surf.count = surfaceNodeGid_.size();
  surf.globalIds = surfaceNodeGid_.data();
  for (auto* a : {&disc_.surfaceAreaVector, &disc_.surfaceArea, &disc_.surfaceNormal}) {
    const int c = a == &disc_.surfaceArea ? 1 : 3;
    surf.columns.push_back({a == &disc_.surfaceArea ? "area" : a == &disc_.surfaceNormal ? "normal" : "area_vector", c,
                            [a](std::vector<double>& out) { out = *a; }, [a](const std::vector<double>& in) { *a = in; }});
  }
  return sets;
}

void Simulation::checkpointStage(long long step, double t, const std::string& why, bool toScreen) {
  PhaseTimer::Scope scope(timer_, "checkpoint");
  const auto t0 = std::chrono::steady_clock::now();
  stepNow_ = step;
  tNow_ = t;
  CheckpointInfo info;
  info.step = step;
  info.time = t;
  info.ranks = comm_->getSize();
  info.version = version();
  info.input = validatedInputXml();
  info.meshFingerprint = meshFingerprint();
  info.nodes = static_cast<long long>(disc_.numGlobalNodes);
  info.points = static_cast<long long>(disc_.numGlobalPoints);
  std::uintmax_t bytes = 0;
  const std::string path = writeCheckpoint(runDir_ + "/checkpoints", *Teuchos::rcp_dynamic_cast<const Teuchos::MpiComm<int>>(comm_)->getRawMpiComm(),
                                           info, restart_, checkpointSets(), static_cast<int>(checkpointKeep_), &bytes);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string line = "checkpoint (" + why + ") at step " + std::to_string(step) + ", t = " + sci(t) + " s: " +
                           std::filesystem::path(path).filename().string() + ", " + fixed(double(bytes) / 1048576.0, 2) +
                           " MiB in " + fixed(secs, 3) + " s";
  if (toScreen) log_.line(line);
  else log_.fileOnly(line);
}

void Simulation::restoreCheckpoint() {
  MPI_Comm raw = *Teuchos::rcp_dynamic_cast<const Teuchos::MpiComm<int>>(comm_)->getRawMpiComm();
  CheckpointInfo info;
  runOnRoot(*comm_, [&] { info = readCheckpointInfo(restartFrom_); });
  long long counts[2] = {info.nodes, info.points};
  MPI_Bcast(counts, 2, MPI_LONG_LONG, 0, raw);
  std::uint64_t fp = info.meshFingerprint;
  MPI_Bcast(&fp, 1, MPI_UINT64_T, 0, raw);
  const std::uint64_t mine = meshFingerprint();
  if (counts[0] != static_cast<long long>(disc_.numGlobalNodes) || counts[1] != static_cast<long long>(disc_.numGlobalPoints) ||
      fp != mine)
    throw Error(ExitCode::Input, formatFileError("restart", restartFrom_,
                                                 "the mesh differs from the checkpoint's (" + std::to_string(counts[0]) + " nodes, " +
                                                     std::to_string(counts[1]) + " material points there; " +
                                                     std::to_string(disc_.numGlobalNodes) + " and " +
                                                     std::to_string(disc_.numGlobalPoints) + " now" +
                                                     (fp != mine ? ", or other positions or volumes" : "") + ")",
                                                 "the mesh of the run being continued: a restart may not change it"));
  readCheckpoint(restartFrom_, raw, restart_, checkpointSets());
  // What the step derived from that state and does not save: the connectivity (from the saved LME warm start),
  // the mechanics' corrected gradients (from the saved correction warm start), the loads' view of the surface.
  // The same inputs give the same values bit for bit.
  replaying_ = true;
  reconnect(stepNow_, true);
  if (mech_) correctGradients();
  replaying_ = false;
  if (thermal_) {
    BodyContact::BoundaryScope free(contact_.get(), disc_);
    thermal_->finishRestart(disc_, *connectivity_);
  }
  updateLoadGeometry(std::numeric_limits<double>::quiet_NaN());
  // The replay moved counters and the ghost layer's reference (and may move state a module registers later):
  // everything registered comes back as saved.
  readCheckpoint(restartFrom_, raw, restart_, checkpointSets());
  log_.line("restarted from " + restartFrom_ + ": step " + std::to_string(stepNow_) + ", t = " + sci(tNow_) + " s (written on " +
            std::to_string(info.ranks) + " rank(s), continued on " + std::to_string(comm_->getSize()) + ")");
}

}  // namespace hotm
