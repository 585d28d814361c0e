#pragma once
// Melt-pool metrics of a laser track ("Melt Pool" list), from the material points' phase (liquid when the point's
// temperature is at or above its material's melting temperature):
//  - every step, the pool now: length along the scan, width across it, depth below the substrate top, molten
//    volume;
//  - at the end, the track (every point that has been liquid at some step): its width and depth per cross-section
//    along the scan, their mean and maximum, and the melted-particle ratio of the paper's sec. 5 (the volume
//    fraction of the powder particles that melted entirely).
// Extents are those of the union of the points' cells: a point stands for a cube of its own volume, so an extent
// is (max + half a cell) - (min - half a cell) over the liquid points. The resolution is therefore about one
// point spacing (docs/analysis.md).
#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>
#include <vector>

#include "core/Hotm_Error.hpp"
#include "core/Hotm_ParameterSchema.hpp"

namespace hotm {

struct LocalDiscretization;

struct MeltPoolSize {
  double length = 0, width = 0, depth = 0, volume = 0;  // m, m, m, m^3
};

struct TrackSection {
  double s = 0;      // centre of the section along the scan direction (m)
  double width = 0;  // m; 0 where nothing melted
  double depth = 0;  // m below the substrate top; 0 where the substrate did not melt
};

struct TrackSummary {
  std::vector<TrackSection> sections;  // only sections where something melted
  int sectionsCounted = 0;             // sections inside Track Start / Track End, used for the means
  double meanWidth = 0, maxWidth = 0, meanDepth = 0, maxDepth = 0;  // m
  int particles = 0, meltedParticles = 0, touchedParticles = 0;     // in the particle region
  double particleVolume = 0, meltedParticleVolume = 0;              // m^3
  double meltedParticleRatio = 0;                                   // meltedParticleVolume / particleVolume
};

class MeltPoolAnalysis {
 public:
  static std::shared_ptr<const ParameterSchema> schema();

  // `p` validated against schema().
  MeltPoolAnalysis(const Teuchos::ParameterList& p, const InputContext& ctx);

  // After the distribution (collective): checks the region names, finds the substrate top and the particles.
  void setup(const LocalDiscretization& d, const Teuchos::Comm<int>& comm);

  // Every step, after the temperatures (collective): records the liquid points; returns the pool now.
  MeltPoolSize update(const LocalDiscretization& d, const double* phase, const Teuchos::Comm<int>& comm);

  // At the end (collective; the result is significant on every rank).
  TrackSummary track(const LocalDiscretization& d, const Teuchos::Comm<int>& comm) const;

  double substrateTop() const { return top_; }
  // The track so far, 1 per owned point that has been liquid at some step, else 0: restart state (a point field).
  std::vector<double>& meltedState() { return melted_; }

 private:
  void frame(const double* x, double& s, double& c) const {  // along / across the scan, horizontal
    s = x[0] * e_[0] + x[1] * e_[1];
    c = -x[0] * e_[1] + x[1] * e_[0];
  }
  InputContext ctx_;
  double e_[2] = {1, 0};
  std::vector<std::string> substrateNames_;
  std::vector<char> regionIsSubstrate_;
  bool topGiven_ = false;
  double top_ = 0, section_ = 5e-6;
  bool startGiven_ = false, endGiven_ = false;
  double start_ = 0, end_ = 0;
  bool boxLowerGiven_ = false, boxUpperGiven_ = false;
  double boxLower_[3] = {0, 0, 0}, boxUpper_[3] = {0, 0, 0};
  std::vector<double> melted_;    // per owned point: 1 if liquid at some step (double: a registered point field)
  std::vector<char> inRegion_;    // per body: a particle whose reference centroid is inside the particle box
  std::vector<char> isParticle_;  // per body: not a substrate body
};

}  // namespace hotm
