#pragma once
// One HOTM run, from a validated input to the written results. The phases are kept apart so that every error a
// user can cause is found before anything is written:
//   Simulation sim(input, ...);   // loads plugins, validates every list, builds the modules
//   sim.setup();                  // geometry and mesh (rank 0), discretization, partition, distribution, checks
//   sim.run();                    // creates the run directory, steps, writes fields, log and time history
#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>
#include <vector>

#include "core/Hotm_ParameterSchema.hpp"
#include "core/Hotm_PhaseTimer.hpp"
#include "core/Hotm_PointFields.hpp"
#include "boundary/Hotm_SurfaceState.hpp"
#include "core/Hotm_PluginLoader.hpp"
#include "io/Hotm_Checkpoint.hpp"
#include "io/Hotm_RunLog.hpp"
#include "analysis/Hotm_MeltPool.hpp"
#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "parallel/Hotm_Distribution.hpp"

namespace hotm {

class GeometrySource;
class Material;
class Traction;
class HeatFlux;
struct PointState;
class Output;
class NodalFields;
class MeshfreeConnectivity;
class ThermalSolver;
class MeltPoolAnalysis;
class StressModel;
class ExplicitMechanics;

struct RunSummary {
  long long steps = 0;
  double finalTime = 0;
  std::string runDirectory;
  double wallSeconds = 0;
  bool interrupted = false;  // stopped by SIGTERM/SIGINT after writing a checkpoint (the driver exits 7)
};

class Simulation {
 public:
  // The top-level schema (fixed sublists; the named sublists are validated by their registries).
  static std::shared_ptr<const ParameterSchema> schema();

  // restartDirectory: continue the run in that directory from its newest checkpoint (docs/restart.md); the input
  // may differ from the checkpoint's only where a restart allows it (checked here, before anything is written).
  Simulation(Teuchos::RCP<Teuchos::ParameterList> input, const std::string& inputPath, const std::string& inputText,
             Teuchos::RCP<const Teuchos::Comm<int>> comm, const std::string& restartDirectory = "");
  ~Simulation();

  // Locks the run directory now (stages the new run beside it, rank 0), before the set-up meshes, so that a
  // second run into the same directory stops at once (exit 5). Not for --check (it writes nothing); a run that
  // did not call it stages in run(). Nothing for a restart (run() locks the directory it continues).
  void reserveRunDirectory();
  void setup();
  RunSummary run();

  const LocalDiscretization& discretization() const { return disc_; }
  const PointFields& pointFields() const { return points_; }
  NodalFields& nodalFields() { return *fields_; }
  void setQuiet(bool q) { log_.setQuiet(q); }

 private:
  struct Motion;
  // The stages of one step, in the order runLoop calls them (paper sec. 3.1 and appendix A).
  double nextTime(double t, long long step);          // t + the mechanical stable step, or the thermal/fixed step
  void moveNodes(double tNext, double dt);            // x_a += dt v_a (central difference) or the prescribed motion
  bool updatePoints(long long step);                  // OTM: x_p, F, V, rho, h with the previous shape functions
  void reconnectStage(long long step);                // LME in the current configuration, lumped mass, loads' geometry
  void moveSurfaceGeometry();
  void correctGradients();                            // the symmetric correction of the current connectivity
  void nodalMomenta(double out[6]);                   // collective: total linear and angular momentum of the nodes                         // area vectors, areas, normals by eq. 58
  void lumpMomentum(double dt);                       // eq. 29: nodal momentum re-lumped from the points
  void updateStress(long long step, double dt);       // stress models and artificial viscosity
  void applyForces(long long step, double dt);        // forces -> acceleration -> velocity (central difference)
  bool thermalDue(double t, long long step) const;
  void advanceTo(double t);
  void setupMechanics();
  void applyVelocityConditions();
  std::vector<double> mechanicsQuantities();
  void reconnect(long long step, bool forceGhostRebuild);
  void updatePointTemperatures();
  void gatherOverlapPositions();
  void updateLoadGeometry(double t);  // collective: the heat fluxes' view of the moved surface (shadows)
  // Advances the temperature from t to t + dt on the current geometry (in sub-steps when Adaptive rejects).
  void thermalStep(long long step, double t, double dt);
  // Point sources averaged over [tStart, tWindowEnd]; prescribed temperatures at t (the end of the step).
  void thermalLoads(double t, double tStart, double tWindowEnd, std::vector<double>& pointHeat,
                    std::vector<double>& fixedOverlap);
  // Loads of the step [tStart, t] (tStart = t: instantaneous values).
  void surfaceHeat(double t, double tStart, const double* ownedT, double* heat, double* dHeatdT);
  SurfaceState surfaceState(double t, std::vector<double>& positions, double tStart);
  // surfaceState at tNow_ plus what the tractions need: temperatures, liquid fractions, nodal masses and the
  // surface cloud (owned and ghost surface nodes); buffers in surf_.
  SurfaceState tractionState(std::vector<double>& positions);
  double tractionStableStep();  // collective: the smallest stable step the tractions allow (s)
  // Collective: the mechanical step, the least of the points' CFL step, the nodes' stable step (lumped masses)
  // and the tractions'; *bound: the least of their bounds before the safety factors; counts which one set it.
  double mechanicalStep(double* bound = nullptr);
  std::vector<double> globalQuantities(double t, double dt, long long step);
  void writeSnapshot(long long step, double t, const std::vector<bool>& due);
  RunSummary runLoop();
  InputContext ctx(const std::string& list) const;
  // Restart (io/Hotm_Checkpoint, docs/restart.md).
  void registerRestartState();                        // the global values, at the end of setup
  std::vector<CheckpointSet> checkpointSets();        // the registries' restart fields as the file's sets
  void checkpointStage(long long step, double t, const std::string& why, bool toScreen);
  void restoreCheckpoint();                           // state of the checkpoint, then what the step derived from it
  void checkRestartInput(const CheckpointInfo& info) const;
  std::uint64_t meshFingerprint() const;              // collective
  std::string validatedInputXml() const;

  Teuchos::RCP<Teuchos::ParameterList> input_;
  std::string inputPath_, inputText_;
  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  RunLog log_;
  PhaseTimer timer_;

  std::vector<LoadedPlugin> plugins_;
  std::vector<std::pair<std::string, std::unique_ptr<GeometrySource>>> geometry_;
  std::vector<std::string> meshReport_;  // the geometry sources' report lines (rank 0), logged after set-up
  std::vector<std::string> materialNames_;
  std::vector<std::string> materialFiles_;  // log lines: which materials came from which file
  std::vector<std::unique_ptr<Material>> materials_;
  std::vector<std::unique_ptr<Traction>> tractions_;
  std::vector<std::unique_ptr<HeatFlux>> heatFluxes_;
  std::vector<std::string> heatFluxNames_;  // their names in "Heat Fluxes", in the same order
  std::vector<std::pair<std::string, std::unique_ptr<Output>>> outputs_;
  std::unique_ptr<Motion> motion_;
  std::unique_ptr<MeshfreeConnectivity> connectivity_;
  std::unique_ptr<class BodyContact> contact_;  // body-aware supports (docs/contact.md); null: one body or Welded
  std::unique_ptr<ThermalSolver> thermal_;
  std::unique_ptr<MeltPoolAnalysis> meltPool_;
  MeltPoolSize meltNow_;
  double lastMaxTemperature_ = 0;  // K, of the last time-history row
  double maxTemperature() const;  // collective: the largest nodal temperature (K)
  double moltenVolume() const;    // collective: volume of the liquid material points (m^3)
  void writeMeltPoolSummary();    // collective: log lines and melt_pool_track.csv
  MeltPoolSize updateMeltPool();
  void checkProbes();             // collective: every probe in or on a body, else an InputError  // collective: the melt pool's measures on the current temperature field
  long long thermalNewton_ = 0, thermalKrylov_ = 0, thermalSubsteps_ = 0, thermalRejected_ = 0;
  double thermalTimes_[4] = {0, 0, 0, 0};  // pattern, assembly, solve, residual (s, rank 0)
  bool probeWarned_ = false, adaptive_ = false, prescribedT_ = false, pointSources_ = false;
  double lastHeatInput_ = 0, initialEnthalpy_ = 0, maxChange_ = 0, minDt_ = 0, maxDt_ = 0, growth_ = 1, nextDt_ = 0;
  double heatInputIntegral_ = 0, constraintHeatIntegral_ = 0;
  std::vector<double> moduleHeatIntegral_;
  std::vector<std::string> historyExtraColumns() const;
  double totalEnthalpy(const std::vector<const Material*>& pointMaterial);
  PointState pointLoadState(double stepStart, double time) const;  // for the heat fluxes' point sources
  // The conservative transfer of the nodal temperatures across a reconnection: called before the new
  // connectivity is built and after its lumped masses (thermal/Hotm_EnthalpyTransfer.hpp).
  void transferEnthalpy(bool beforeRebuild);
  std::unique_ptr<class EnthalpyTransfer> enthalpyTransfer_[2];  // T^n, BDF2's T^n-1
  long long transferMassless_ = 0;
  std::vector<double> ghostReference_, overlapX_, connectedX_;
  double ghostRadius_ = 0;
  long long ghostRebuilds_ = 0, totalEnlarged_ = 0, totalNotConverged_ = 0;
  long long stepLimits_[3] = {0, 0, 0};  // mechanical steps set by the points' CFL, the nodes, the tractions
  long long lastStepNode_ = -1;          // the node that set the last nodal limit
  double lastStepLimits_[3] = {0, 0, 0}; // the last step's three limits (s)
  ConnectivityDiagnostics lastDiag_;  // global sums of the last reconnection

  LocalDiscretization disc_;
  std::unique_ptr<NodalFields> fields_;
  PointFields points_;  // per material point state: output and restart iterate it
  std::vector<double> regionD_, bodyD_, materialD_;  // the discretization's integer point data as doubles (views)
  // Mechanics.
  std::unique_ptr<ExplicitMechanics> mech_;
  std::vector<std::unique_ptr<StressModel>> stressModels_;
  std::vector<std::string> stressModelNames_;
  std::vector<const StressModel*> pointStressModel_;
  std::vector<double> Fold_, Xold_, dF_, mechHeat_, correctedGrad_;
  std::vector<double> pointVelocity_;  // eq. 27's v_p from the old shape functions (lumpMomentum)
  std::vector<LO> bcNode_;
  struct TractionBuffers {
    std::vector<double> T, fl, mass, K, cloudX, cloudN, cloudT;
    std::vector<int> cloudBody;
    std::vector<std::int64_t> cloudIndex;
  } surf_;
  long long surfaceNodesLeft_ = 0;             // surface nodes whose triangles were not all on the rank
  std::vector<char> surfaceFlag_;  // overlap nodes whose incremental F the surface update needs
  std::vector<int> bcMask_;
  std::vector<double> bcVelocity_;
  double nextMechDt_ = 0, tThermal_ = 0, dissipated_ = 0, tractionWork_ = 0, mechHeatIntegral_ = 0;
  long long sinceThermal_ = 0, plannedSteps_ = 0, correctionIterations_ = 0, correctionSolves_ = 0,
            correctionUnconverged_ = 0, correctionCalls_ = 0, correctionCoarseBuilds_ = 0;
  double correctionMaxDefect_ = 0;  // the largest divergence-theorem defect the corrected gradients were used with
  double tNow_ = 0, initialMechBalance_ = 0;
  std::unique_ptr<class SymmetricCorrection> mechCorrection_, jacobiCorrection_;  // two-level CG, its fallback
  const SymmetricCorrection* activeCorrection_ = nullptr;  // whose gradients the forces and dF use
  long long correctionFallbacks_ = 0;
  const double* forceGradients() const;  // the corrected gradients, or the plain LME ones
  std::vector<int> nodeMaterial_;  // material of each owned node (from its region)
  std::vector<const Material*> pointMaterial_;  // material of each material point
  double finalTime_ = 0, timeStep_ = 0;
  long long maxSteps_ = 0;
  std::string runDir_;
  bool overwrite_ = false;
  double worstQuality_ = 1;  // rank 0: the worst tetrahedron of the mesh (mesh/Hotm_MeshCheck.hpp)
  std::string worstQualityBody_;
  std::unique_ptr<class RunDirectory> runDirectory_;  // rank 0: the new run beside a previous one, then swapped in
  // What made a thermal step non-finite (collective): the load and node, for the exit-6 message.
  std::string nonFiniteCause(long long residualNode, double w0, double w1, const std::vector<double>& pointHeat);
  int statusInterval_ = 0;
  bool setupDone_ = false;
  // Restart state and checkpoints.
  RestartState restart_;
  std::string restartFrom_;                       // checkpoint being restarted from ("" for a new run)
  long long checkpointEvery_ = 0, checkpointKeep_ = 2, historyPosition_ = 0, stepNow_ = 0;
  double checkpointWall_ = 0;                     // s of wall time between checkpoints (0: none by time)
  bool checkpointAtEnd_ = true, replaying_ = false;
  std::vector<double> lastOutputTime_;            // per writer: time and step of its last snapshot
  std::vector<long long> lastOutputStep_;
  std::vector<std::string> writerStates_;         // restart: each writer's state from the checkpoint
  std::vector<double> mechWarmIn_;                // the mechanics correction's warm start before its last solve
  std::vector<double> mechHistoryIn_;             // and its xi history then (6 per owned node), count of it valid
  long long mechHistoryCountIn_ = 0, mechHistoryComponentsIn_ = -1;
  std::vector<double> mechCoarseGlobal_, mechCoarseNodal_;  // its kept coarse level (restart state)
  long long mechCoarseVersion_ = -1;              // the coarse level's version mechCoarseGlobal_ holds
  void registerCorrectionRestart();               // the correction's restart state
  std::vector<GO> surfaceNodeGid_;                // global id of each owned surface node (checkpoint set)
};

}  // namespace hotm
