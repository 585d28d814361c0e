#pragma once
// The DEM run of the paper's sec. 2, step 2: steps a DemSystem until the packing density in the layer reaches the
// target, or the bed is at rest (rms speed below a threshold, no particle faster than 10 times it, every particle
// touching something or within half the Verlet skin of it), or a step limit; prints progress.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "powder/Hotm_DemSystem.hpp"
#include "powder/Hotm_PackingDensity.hpp"

namespace hotm::powder {

struct CompactionControl {
  double targetDensity = 0;        // -, 0: no target (run to rest)
  double layerThickness = 0;       // m, 0: the bed height
  double restSpeed = 1e-3;         // m/s
  std::int64_t maxSteps = 2000000;
  std::int64_t progressInterval = 0;  // steps between progress lines, 0: none
  int densityInterval = 10;           // steps between packing-density evaluations
  std::vector<double> sphereWeights;  // per sphere of the system: the clump volume weight (1 for spheres)
};

enum class StopReason { Target, Rest, MaxSteps };
const char* stopReasonText(StopReason r);

struct CompactionResult {
  StopReason reason = StopReason::MaxSteps;
  std::int64_t steps = 0;
  double time = 0;             // s, simulated
  double density = 0;          // -, at the stop
  double layerHeight = 0;      // m, the layer's thickness the density refers to
  double rmsSpeed = 0;         // m/s, at the stop
  std::int64_t contactChecks = 0;
  std::int64_t listBuilds = 0;
  double cpuSeconds = 0;       // process CPU time of the run
};

double packingDensity(const DemSystem& dem, const CompactionControl& c, double* height = nullptr);
CompactionResult compact(DemSystem& dem, const CompactionControl& c, std::ostream* progress);

// CPU time of this process (s).
double processCpuSeconds();

}  // namespace hotm::powder
