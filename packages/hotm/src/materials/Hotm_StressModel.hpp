#pragma once
// Stress models: the "Stress Models" list's sublists, referenced by name from "Regions" ("Stress Model"). A model
// is a plugin of its own registry (kind "Stress Model"), one file and one HOTM_REGISTER line each. The mechanics
// step calls update() once per step for each contiguous batch of the material points that use the model, on flat
// arrays; the model returns the Cauchy stress, the wave speed that limits the explicit step, the effective shear
// viscosity (for the artificial viscosity and the viscous step limit) and the dissipated power that heats the
// point (paper eq. A7). Internal variables (plastic deformation, equivalent plastic strain, ...) are point fields
// the model declares (core/Hotm_PointFields.hpp): it reads their values at t_n and writes those at t_n+1.
#include <cstddef>
#include <string>
#include <vector>

#include "core/Hotm_PointFields.hpp"
#include "core/Hotm_Registry.hpp"

namespace hotm {

// Inputs over a batch of `count` points (arrays point to the batch's first point). Tensors are 3x3 row-major.
struct StressUpdateInput {
  std::size_t count = 0;
  const double* F = nullptr;               // 9 per point: deformation gradient F_n+1 (from the reference)
  const double* dF = nullptr;              // 9 per point: incremental deformation gradient F_n->n+1
  const double* temperature = nullptr;     // K, the point temperature of the last thermal step
  const double* liquidFraction = nullptr;  // -, in [0, 1], from the point's thermal material (Material::liquidFraction)
  const double* density = nullptr;         // kg/m^3, current (rho_0 / det F)
  const double* spacing = nullptr;         // m, the point's size h
  double dt = 0;                           // s, t_n+1 - t_n (> 0)
  // Wave-speed ceiling (m/s, 0 = none): where sqrt((K + 4/3 mu) / rho) exceeds it, a model scales K and mu by
  // the same factor so that the wave speed equals it (weakly compressible liquid, softened solid). See
  // scaleModuliToCeiling().
  double waveSpeedCeiling = 0;
  // The same for the solid phase (m/s, 0 = none): solid-only models use it, the phase-aware model blends the two
  // by the liquid fraction (ceilingFor()), so that unmelted parts can keep more of their stiffness.
  double solidWaveSpeedCeiling = 0;
  // The ceiling of a point with liquid fraction fl: the solid's at 0, the liquid's at 1, linear between when both
  // are set; none (0) for a partly molten point when either phase has none.
  double ceilingFor(double fl) const {
    if (fl <= 0) return solidWaveSpeedCeiling;
    if (fl >= 1) return waveSpeedCeiling;
    if (waveSpeedCeiling <= 0 || solidWaveSpeedCeiling <= 0) return 0.0;
    return fl * waveSpeedCeiling + (1.0 - fl) * solidWaveSpeedCeiling;
  }
};

// Outputs over the same batch. Optional outputs are nullptr when not wanted.
struct StressUpdateOutput {
  double* stress = nullptr;       // 9 per point: Cauchy stress sigma_n+1 (Pa), symmetric
  double* waveSpeed = nullptr;    // m/s: sqrt((K + 4/3 mu) / rho) with the moduli actually used (> 0)
  double* viscosity = nullptr;    // Pa s: effective shear viscosity (0 for a solid without viscosity)
  double* dissipation = nullptr;  // W/m^3 of current volume: plastic plus viscous dissipated power (>= 0)
  double* energy = nullptr;       // optional, J/m^3 of reference volume: stored (free) energy density W(F, T)
};

// The model's declared fields at this batch, in the order of stateFields(): the value at t_n (read) and the
// value at t_n+1 (written). Both point at the batch's first point; components as declared.
struct StressModelState {
  std::vector<const double*> old;
  std::vector<double*> now;
};

class StressModel {
 public:
  virtual ~StressModel() = default;
  // Internal variables, registered as point fields (kPointKeepOld is added by the framework).
  virtual std::vector<PointFieldSpec> stateFields() const { return {}; }
  // Stress, wave speed, viscosity and dissipation at t_n+1. Must not throw for a physically possible state;
  // a non-finite or det F <= 0 input is detected by the framework before the call.
  virtual void update(const StressUpdateInput& in, const StressModelState& state,
                      const StressUpdateOutput& out) const = 0;
  // The largest wave speed (m/s) the model can give at density rho and temperature T, before the ceiling: for
  // the first step and the fixed-step check against the CFL bound.
  virtual double waveSpeed(double rho, double T, double liquidFraction) const = 0;
  // Whether the model can carry a point above its solidus (it has a viscosity there). The set-up refuses a
  // melting material with a model that cannot.
  virtual bool supportsLiquid() const { return false; }
};

// K and mu scaled by one factor s <= 1 such that sqrt((sK + 4/3 s mu) / rho) <= ceiling (no change if ceiling is 0
// or already met). Returns s.
inline double scaleModuliToCeiling(double& K, double& mu, double rho, double ceiling) {
  if (ceiling <= 0) return 1.0;
  const double m = K + 4.0 / 3.0 * mu;
  const double cap = rho * ceiling * ceiling;
  if (m <= cap) return 1.0;
  const double s = cap / m;
  K *= s;
  mu *= s;
  return s;
}

template <>
Registry<StressModel>& Registry<StressModel>::instance();

}  // namespace hotm
