#pragma once
// The powder-bed generator (the paper's sec. 2, steps 1 and 2): particle sizes from a distribution, shapes
// (spheres, hollow spheres, multisphere clumps), random insertion into a tall box, DEM compaction onto the
// substrate top. Its input is one XML list, "Generator" (schema: generatorSchema()); the "Powder Bed" geometry and
// the hotm-powder driver both hand that list to generateBed(). The writers of the bed are in Hotm_BedOutput.hpp.
#include <Teuchos_ParameterList.hpp>

#include <cstdint>
#include <iosfwd>
#include <memory>

#include "core/Hotm_Error.hpp"
#include "core/Hotm_ParameterSchema.hpp"
#include "powder/Hotm_BedOutput.hpp"
#include "powder/Hotm_Compaction.hpp"
#include "powder/Hotm_ParticleBed.hpp"

namespace hotm::powder {

// The "Generator" list: every parameter with its unit.
std::shared_ptr<const ParameterSchema> generatorSchema();

// What the generation did, for the screen and the statistics file.
struct GenerationReport {
  std::int64_t insertionAttempts = 0, obbTests = 0, sphereTests = 0;
  double insertionCpuSeconds = 0;
  double insertedDensity = 0;  // -, the packing density (bed-height measure) right after insertion
  bool compacted = false;
  double timeStep = 0;         // s
  double contactTime = 0;      // s, of the smallest pair, the time step's reference
  CompactionResult compaction;
  double targetDensity = 0, layerThickness = 0;
};

// Validates `generator` (a copy; unknown parameters are errors) and builds the bed. InputError, naming ctx, for
// any bad input, before any work is printed. Progress lines go to std::cout.
ParticleBed generateBed(const Teuchos::ParameterList& generator, const InputContext& ctx);
// The same with the report and the progress stream (null: silent).
ParticleBed generateBed(const Teuchos::ParameterList& generator, const InputContext& ctx, GenerationReport* report,
                        std::ostream* progress);

}  // namespace hotm::powder
