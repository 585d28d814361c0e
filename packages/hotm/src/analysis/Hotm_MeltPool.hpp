#pragma once
// Melt-pool metrics of a laser track ("Melt Pool" list), measured on the isotherm T = T_m of the LME temperature
// field (T_m: the material's Melting Temperature, or the list's Isotherm Temperature), not on which points are
// above it:
//  - every step, the pool now: its length along the scan, width across it and depth below the substrate top, each
//    the extreme of the isotherm found by root-finding on the LME interpolant along lines through the outermost
//    liquid points; and the molten volume: with latent heat the lumped liquid volume of the nodal enthalpies,
//    sum_p V_p sum_a N_a(x_p) f_l(T_a) (the liquid the energy balance carries), for an Isotherm Temperature the
//    volume at or above it with the temperature linear in each cell (its value and gradient at the point);
//  - at the end, the track (the union of the pools): its width and depth per cross-section along the scan, their
//    mean and maximum, and the melted-particle ratio of the paper's sec. 5 (the volume fraction of the powder
//    particles whose points all have been liquid).
// Symmetry planes mirror the pool: a half (or quarter) domain reports the whole pool. Accuracy: docs/analysis.md.
#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "analysis/Hotm_FieldSampler.hpp"
#include "core/Hotm_Error.hpp"
#include "core/Hotm_ParameterSchema.hpp"
#include "discretization/Hotm_LmeShapeFunctions.hpp"

namespace hotm {

struct LocalDiscretization;
class Material;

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

// The LME temperature field of a rank, as the melt pool reads it.
struct MeltPoolField {
  const double* pointT = nullptr;   // per material point (K)
  const double* nodeT = nullptr;    // per overlap node: the LME coefficients (K)
  const double* nodeX = nullptr;    // 3 per overlap node, current positions (m)
  // The points' LME connectivity (overlap-local nodes, gradients of the shape functions, 3 per entry).
  const std::int64_t* offsets = nullptr;
  const LO* nodes = nullptr;
  const double* shape = nullptr;     // N_a(x_p) per entry: the lumped liquid volume (null: the cells' mean of f_l)
  const double* gradient = nullptr;
  LmeParameters lme;
};

class MeltPoolAnalysis {
 public:
  static std::shared_ptr<const ParameterSchema> schema();

  // `p` validated against schema().
  MeltPoolAnalysis(const Teuchos::ParameterList& p, const InputContext& ctx);

  // After the distribution, before the first ghost rebuild (collective): checks the region names, finds the
  // substrate top and the particles, keeps each point's tetrahedron (from d.mpNodes and the overlap positions
  // nodeX, 3 per overlap node) as its cell, and each owned node's spacing. materials: by material index (d.mpMaterial).
  void setup(const LocalDiscretization& d, const double* nodeX, const std::vector<const Material*>& materials,
             const Teuchos::Comm<int>& comm);

  // Every step, after the temperatures (collective): returns the pool now and extends the track.
  MeltPoolSize update(const LocalDiscretization& d, const MeltPoolField& f, const Teuchos::Comm<int>& comm);

  // At the end (collective; the result is significant on every rank).
  TrackSummary track(const LocalDiscretization& d, const Teuchos::Comm<int>& comm) const;

  double substrateTop() const { return top_; }
  // Per owned node, the spacing h of a surface node's lines: the largest of its tets' spacings over all ranks.
  const std::vector<double>& nodeSpacing() const { return nodeH_; }
  // The track so far, 1 per owned point that has been liquid at some step, else 0: restart state (a point field).
  std::vector<double>& meltedState() { return melted_; }

 private:
  struct Mirror {
    bool along = false;  // true: a plane across the scan (s = value); false: one containing it (c = value)
    double value = 0;    // m
    int side = 1;        // the domain lies at coordinates >= value (+1) or <= value (-1)
    std::string text;    // as written
  };
  struct Section {  // the track's extremes in one section, all maxima: c, -c, -z (substrate)
    double m[3];
  };
  void frame(const double* x, double& s, double& c) const {  // along / across the scan, horizontal
    s = x[0] * e_[0] + x[1] * e_[1];
    c = -x[0] * e_[1] + x[1] * e_[0];
  }
  struct Start {  // where a line starts: a liquid material point or a liquid surface node
    double x[3];
    double h, T, iso;  // spacing (m), temperature there and the isotherm's (K)
    bool substrate;
    bool node = false;  // a surface node: its estimates are the full reach, an upper bound
    double est[5];     // per direction: the estimated extreme coordinate beyond it (m)
    double coordinate(const double* dir) const { return dir[0] * x[0] + dir[1] * x[1] + dir[2] * x[2]; }
  };
  void direction(int k, double* dir) const;  // k = 0..4: +s, -s, +c, -c, -z
  double crossing(const MeltPoolField& f, const Start& st, int k, double guess);
  // The extreme along direction k of the lines from st shifted across k by up to h / 2, at least base.
  double refineExtreme(const MeltPoolField& f, const Start& st, int k, double base);
  double cellVolume(const LocalDiscretization& d, const MeltPoolField& f, LO p, const double* grad) const;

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
  double isotherm_ = 0;  // K; 0: each material's melting temperature
  std::vector<Mirror> mirrors_;
  bool skip_[5] = {false, false, false, false, false};  // directions towards a symmetry plane: mirrored, not searched
  std::vector<const Material*> materials_;
  std::vector<double> pointIso_;  // per point: T_m (K), 0 if its material does not melt
  std::vector<double> cell_;      // 12 per point: the tet's vertices relative to the point, reference (m); empty if none
  std::vector<double> melted_;    // per owned point: 1 if liquid at some step (double: a registered point field)
  std::vector<char> inRegion_;    // per body: a particle whose reference centroid is inside the particle box
  std::vector<char> isParticle_;  // per body: not a substrate body
  std::map<long long, Section> sections_;  // the track, by section index floor(s / Section Length); same on all ranks
  FieldSampler sampler_;
  std::vector<double> regionIso_;  // per region: T_m (K), 0 if it does not melt
  std::vector<double> nodeH_;      // per owned node: the spacing of its lines (m)
};

}  // namespace hotm
