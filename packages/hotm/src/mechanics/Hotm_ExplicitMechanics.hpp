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
  double nodalSafety = 0.9;               // safety factor on the nodal (Gershgorin) stable step (-)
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

  // The nodal stable step: the CFL above knows the points' sizes, not the lumped nodal masses, and a node that
  // has lost most of its mass (a surface node whose points flowed away: 7% of the median in the melt track)
  // needs a smaller step. Each point adds its share of a Gershgorin bound of the rows of the stiffness and of
  // the viscous damping of its support nodes (2 per overlap node, summed into the owners by the caller):
  //   rows[2a]   += V_p (rho_p c_p^2 + |sigma_p|) |G_a(x_p)| sum_b |G_b(x_p)|
  //   rows[2a+1] += V_p 2 nu_p |G_a(x_p)| sum_b |G_b(x_p)|
  // (rho c^2 = K + 4/3 mu bounds the elastic block's norm, |sigma| (Frobenius) the initial-stress stiffness,
  // 2 nu the viscous stress 2 nu d's.)
  void addNodalStiffness(const LocalDiscretization& d, const PointFields& pf, const std::int64_t* offsets,
                         const LO* nodes, const double* grad, double* rows) const;
  // Collective: the central difference's stable step of the owned nodes from those rows and the lumped masses,
  // min_a 2 / (omega_a + c_a / m_a) with omega_a^2 = rows[2a] / m_a, c_a = rows[2a+1] (a lower bound of the
  // damped oscillator's 2 / omega (sqrt(1 + xi^2) - xi)), times the Nodal Safety Factor; the bound itself in
  // *bound, the limiting node's global id in *limitingNode. Nodes without mass (or fixed: fixed[a] != 0, may be
  // null) set no limit.
  double nodalStableStep(std::size_t numOwned, const double* mass, const double* rows, const GO* nodeGid,
                         const unsigned char* fixed, const Teuchos::Comm<int>& comm, double* bound = nullptr,
                         long long* limitingNode = nullptr) const;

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
