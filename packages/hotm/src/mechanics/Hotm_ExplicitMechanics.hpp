#pragma once
// The explicit OTM mechanics of the step (paper eqs. 25, 32-34, A1, A3-A6): the stages the time loop calls, on
// flat arrays of material points and nodes.
//   stress update   sigma_p, wave speed, viscosity and dissipation from each point's stress model (batched per
//                   model), plus the artificial viscosity of eqs. 32-34
//   stable step     dt = safety * min_p h_p / (c_p + 2 nu_p / (rho_p h_p))   (CFL with the viscous limit)
//   internal forces f_a = sum_p V_p sigma_p . G_a(x_p), with G the gradients the caller passes (the corrected
//                   ones pass the mechanical patch test: a uniform stress leaves interior nodes unloaded)
// The nodal update (central difference), the momentum re-lumping (eq. 29) and the boundary conditions are the
// time loop's (core/Hotm_Simulation), since they work on the nodal fields.
#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>
#include <vector>

#include "core/Hotm_ParameterSchema.hpp"
#include "core/Hotm_PointFields.hpp"
#include "core/Hotm_Types.hpp"

namespace hotm {

struct LocalDiscretization;
class StressModel;

struct MechanicsSettings {
  std::vector<double> gravity{0, 0, 0};  // m/s^2
  double safety = 0.3;                    // CFL safety factor (-)
  double fixedStep = 0;                   // s, 0: the stable step
  double c1 = 0.1, c2 = 1.0;              // artificial viscosity (eq. 33)
  bool artificialViscosity = true;
  double waveSpeedCeiling = 0;            // m/s, 0: none (the liquid's)
  double solidWaveSpeedCeiling = 0;       // m/s, 0: none (the solid's)
  double maxSpeed = 1e4;                  // m/s: a node faster than this stops the run
  bool correctedGradients = true;
  double correctionTolerance = 1e-4;      // relative CG tolerance of the symmetric correction
  double correctionReuseTolerance = 1e-4; // relative defect up to which the last xi is reused (default: the tolerance)
  bool relumpMomentum = false;
  std::string surfaceGeometry = "Triangles";  // "Triangles" or "Nanson" (Mechanics/Surface Geometry)
  int thermalEvery = 0;                   // thermal step every N mechanical steps (0: by the thermal interval)
  static ParameterSchema schema();
  static MechanicsSettings fromList(const Teuchos::ParameterList& p, const InputContext& ctx);
};

struct StressReport {
  long long badPoint = -1;  // global id of the first point with a non-finite stress (-1: none)
};

class ExplicitMechanics {
 public:
  explicit ExplicitMechanics(MechanicsSettings s) : s_(std::move(s)) {}
  const MechanicsSettings& settings() const { return s_; }

  // pointModel[p]: the stress model of material point p. Registers the point fields: stress, wave speed,
  // viscosity, dissipation, stored energy and each model's internal variables.
  void setup(const LocalDiscretization& d, PointFields& pf, const std::vector<const StressModel*>& pointModel);

  // Stress at t_n+1 from F (disc), the incremental dF (9 per point) and the point temperatures and liquid
  // fractions in pf; dt > 0.
  StressReport updateStress(const LocalDiscretization& d, PointFields& pf, const double* dF, double dt);

  // Collective: the stable step of the current state (the largest, before the safety factor, is returned in
  // *bound if non-null), and the point that sets it.
  double stableStep(const LocalDiscretization& d, const PointFields& pf, const Teuchos::Comm<int>& comm,
                    double* bound = nullptr, long long* limitingPoint = nullptr) const;

  // Adds f_int (N) to force (3 per overlap node): force_a -= sum_p V_p sigma_p G_a(x_p) (the sign of a force on
  // the node). offsets/nodes/grad: the connectivity with 3 gradient components per entry.
  void addInternalForces(const LocalDiscretization& d, const PointFields& pf, const std::int64_t* offsets,
                         const LO* nodes, const double* grad, double* force) const;

  // Collective: sum_p V0_p W_p (J), the stored energy of the last stress update.
  double storedEnergy(const LocalDiscretization& d, const PointFields& pf, const Teuchos::Comm<int>& comm) const;

 private:
  MechanicsSettings s_;
  struct Batch {
    std::size_t begin, end;
    const StressModel* model;
  };
  std::vector<Batch> batches_;
  std::vector<std::vector<std::string>> stateNames_;  // per batch's model, its fields
};

}  // namespace hotm
