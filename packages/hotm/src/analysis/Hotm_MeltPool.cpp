#include "analysis/Hotm_MeltPool.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "parallel/Hotm_Distribution.hpp"

namespace hotm {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Half the edge of the cube of a point's volume: the extent a liquid point adds beyond its centre.
double halfCell(double volume) { return 0.5 * std::cbrt(volume); }
}  // namespace

std::shared_ptr<const ParameterSchema> MeltPoolAnalysis::schema() {
  static std::shared_ptr<const ParameterSchema> s = [] {
    auto m = std::make_shared<ParameterSchema>(
        "Melt-pool metrics of a laser track (present = on; needs the Thermal Solver). A material point is liquid "
        "when its temperature is at or above its material's Melting Temperature. Every step: the pool's length "
        "along the scan, width across it, depth below the substrate top and molten volume (time_history.csv). At "
        "the end: the track of every point that has been liquid, its width and depth per cross-section "
        "(melt_pool_track.csv) with their mean and maximum, and the melted-particle ratio (volume fraction of the "
        "powder particles that melted entirely; the paper's sec. 5). z is up.");
    m->addDoubleArray("Scan Direction", {1, 0, 0},
                      "Direction of the track {x, y, z}; only its horizontal part counts (normalised here): length "
                      "is measured along it, width across it in the horizontal plane.", "-")
        .lengthAtLeast(3);
    m->addStringArray("Substrate Regions", {"Substrate"},
                      "Regions that form the substrate (the depth is measured in them); every body without a point "
                      "in these regions is a powder particle.");
    m->addDouble("Substrate Top",
                 "Height z of the substrate's top surface, from which the depth is measured. Default: the highest "
                 "node of the substrate regions in the reference configuration.", "m");
    m->addDouble("Section Length", 5e-6,
                 "Length along the scan of the track's cross-sections (melt_pool_track.csv).", "m")
        .positive();
    m->addDouble("Track Start",
                 "Sections whose centre lies before this coordinate along the scan direction (x . e) are left out "
                 "of the track's mean width and depth (the start transient). Default: none left out.", "m");
    m->addDouble("Track End",
                 "Sections whose centre lies after this coordinate along the scan direction are left out of the "
                 "mean (the end of the track). Default: none left out.", "m");
    m->addDoubleArray("Particle Box Lower",
                      "Lower corner {x, y, z} of the box of particle centroids (reference configuration) counted in "
                      "the melted-particle ratio (the scanned region). Default: no lower bound.", "m")
        .lengthAtLeast(3);
    m->addDoubleArray("Particle Box Upper",
                      "Upper corner {x, y, z} of that box. Default: no upper bound.", "m")
        .lengthAtLeast(3);
    return m;
  }();
  return s;
}

MeltPoolAnalysis::MeltPoolAnalysis(const Teuchos::ParameterList& p, const InputContext& ctx) : ctx_(ctx) {
  const auto& dir = p.get<Teuchos::Array<double>>("Scan Direction");
  if (dir.size() != 3)
    throw InputError(ctx, "Scan Direction", "has " + std::to_string(dir.size()) + " entries", "exactly 3 entries {x, y, z}");
  const double n = std::hypot(dir[0], dir[1]);
  if (!(n > 1e-12 * std::max(1.0, std::abs(dir[2]))))
    throw InputError(ctx, "Scan Direction", "has no horizontal part", "a direction with a non-zero x or y component");
  e_[0] = dir[0] / n;
  e_[1] = dir[1] / n;
  for (const auto& s : p.get<Teuchos::Array<std::string>>("Substrate Regions")) substrateNames_.push_back(s);
  topGiven_ = p.isParameter("Substrate Top");
  if (topGiven_) top_ = p.get<double>("Substrate Top");
  section_ = p.get<double>("Section Length");
  startGiven_ = p.isParameter("Track Start");
  endGiven_ = p.isParameter("Track End");
  if (startGiven_) start_ = p.get<double>("Track Start");
  if (endGiven_) end_ = p.get<double>("Track End");
  if (startGiven_ && endGiven_ && !(end_ > start_))
    throw InputError(ctx, "Track End", "is not after Track Start", "a coordinate greater than Track Start");
  for (const char* key : {"Particle Box Lower", "Particle Box Upper"}) {
    if (!p.isParameter(key)) continue;
    const auto& a = p.get<Teuchos::Array<double>>(key);
    if (a.size() != 3) throw InputError(ctx, key, "has " + std::to_string(a.size()) + " entries", "exactly 3 entries {x, y, z}");
    double* b = std::string(key) == "Particle Box Lower" ? boxLower_ : boxUpper_;
    for (int c = 0; c < 3; ++c) b[c] = a[c];
    (b == boxLower_ ? boxLowerGiven_ : boxUpperGiven_) = true;
  }
  if (boxLowerGiven_ && boxUpperGiven_)
    for (int c = 0; c < 3; ++c)
      if (boxUpper_[c] < boxLower_[c])
        throw InputError(ctx, "Particle Box Upper", "is below Particle Box Lower in component " + std::to_string(c),
                         "an upper corner not below the lower corner");
}

void MeltPoolAnalysis::setup(const LocalDiscretization& d, const Teuchos::Comm<int>& comm) {
  regionIsSubstrate_.assign(d.regionNames.size(), 0);
  for (const auto& name : substrateNames_) {
    const auto it = std::find(d.regionNames.begin(), d.regionNames.end(), name);
    if (it == d.regionNames.end()) {
      std::string known;
      for (std::size_t i = 0; i < d.regionNames.size(); ++i) known += (i ? ", '" : "'") + d.regionNames[i] + "'";
      const std::string hint = closestMatch(name, d.regionNames);
      throw InputError(ctx_, "Substrate Regions",
                       "no region named '" + name + "' in the mesh" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
                       "names of mesh regions: " + known);
    }
    regionIsSubstrate_[static_cast<std::size_t>(it - d.regionNames.begin())] = 1;
  }
  if (!topGiven_) {
    double local = -kInf;
    for (LO i = 0; i < d.numOwnedNodes; ++i)
      if (regionIsSubstrate_[static_cast<std::size_t>(d.nodeRegion[i])]) local = std::max(local, d.nodeX0[3 * i + 2]);
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, local, Teuchos::outArg(top_));
  }
  melted_.assign(static_cast<std::size_t>(d.numPoints()), 0);

  // Bodies: a particle has no point in a substrate region; its centroid decides whether it is in the box.
  const int nb = d.numBodies;
  std::vector<double> local(5 * static_cast<std::size_t>(nb), 0.0), global(local.size());
  for (LO p = 0; p < d.numPoints(); ++p) {
    double* b = &local[5 * static_cast<std::size_t>(d.mpBody[p])];
    const double v = d.mpVolume0[p];
    b[0] += v;
    for (int c = 0; c < 3; ++c) b[1 + c] += v * d.mpX[3 * p + c];
    if (regionIsSubstrate_[static_cast<std::size_t>(d.mpRegion[p])]) b[4] = 1;
  }
  if (nb > 0) Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(), global.data());
  isParticle_.assign(static_cast<std::size_t>(nb), 0);
  inRegion_.assign(static_cast<std::size_t>(nb), 0);
  for (int b = 0; b < nb; ++b) {
    const double* g = &global[5 * static_cast<std::size_t>(b)];
    isParticle_[b] = g[4] == 0 && g[0] > 0;
    bool in = isParticle_[b];
    for (int c = 0; c < 3 && in; ++c) {
      const double x = g[1 + c] / g[0];
      if (boxLowerGiven_ && x < boxLower_[c]) in = false;
      if (boxUpperGiven_ && x > boxUpper_[c]) in = false;
    }
    inRegion_[b] = in;
  }
}

MeltPoolSize MeltPoolAnalysis::update(const LocalDiscretization& d, const double* phase, const Teuchos::Comm<int>& comm) {
  // Minima of: -s_max, s_min, -c_max, c_min, z_min (substrate); and the molten volume.
  double mins[5] = {kInf, kInf, kInf, kInf, kInf}, gmins[5], vol = 0, gvol = 0;
  for (LO p = 0; p < d.numPoints(); ++p) {
    if (!(phase[p] >= 0.5)) continue;
    melted_[p] = 1;
    const double* x = &d.mpX[3 * p];
    const double r = halfCell(d.mpVolume[p]);
    double s, c;
    frame(x, s, c);
    mins[0] = std::min(mins[0], -(s + r));
    mins[1] = std::min(mins[1], s - r);
    mins[2] = std::min(mins[2], -(c + r));
    mins[3] = std::min(mins[3], c - r);
    if (regionIsSubstrate_[static_cast<std::size_t>(d.mpRegion[p])]) mins[4] = std::min(mins[4], x[2] - r);
    vol += d.mpVolume[p];
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, 5, mins, gmins);
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, vol, Teuchos::outArg(gvol));
  MeltPoolSize m;
  m.volume = gvol;
  if (gmins[1] < kInf) {
    m.length = -gmins[0] - gmins[1];
    m.width = -gmins[2] - gmins[3];
  }
  if (gmins[4] < kInf) m.depth = std::max(0.0, top_ - gmins[4]);
  return m;
}

TrackSummary MeltPoolAnalysis::track(const LocalDiscretization& d, const Teuchos::Comm<int>& comm) const {
  TrackSummary t;
  // The track's extent along the scan, then per section: -c_max, c_min, z_min of the substrate.
  double lo[2] = {kInf, kInf}, glo[2];
  for (LO p = 0; p < d.numPoints(); ++p) {
    if (!melted_[p]) continue;
    double s, c;
    frame(&d.mpX[3 * p], s, c);
    lo[0] = std::min(lo[0], s);
    lo[1] = std::min(lo[1], -s);
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, 2, lo, glo);
  if (glo[0] < kInf) {
    const double s0 = glo[0], s1 = -glo[1];
    const long long ns = std::min<long long>(1000000, static_cast<long long>(std::floor((s1 - s0) / section_)) + 1);
    const std::size_t n = static_cast<std::size_t>(ns);
    std::vector<double> local(3 * n, kInf), global(3 * n);
    for (LO p = 0; p < d.numPoints(); ++p) {
      if (!melted_[p]) continue;
      const double* x = &d.mpX[3 * p];
      const double r = halfCell(d.mpVolume[p]);
      double s, c;
      frame(x, s, c);
      const std::size_t k = std::min(n - 1, static_cast<std::size_t>(std::max(0.0, std::floor((s - s0) / section_))));
      double* b = &local[3 * k];
      b[0] = std::min(b[0], -(c + r));
      b[1] = std::min(b[1], c - r);
      if (regionIsSubstrate_[static_cast<std::size_t>(d.mpRegion[p])]) b[2] = std::min(b[2], x[2] - r);
    }
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, static_cast<int>(local.size()), local.data(), global.data());
    double sumW = 0, sumD = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double* b = &global[3 * k];
      if (!(b[1] < kInf)) continue;
      TrackSection sec;
      sec.s = s0 + (static_cast<double>(k) + 0.5) * section_;
      sec.width = -b[0] - b[1];
      sec.depth = b[2] < kInf ? std::max(0.0, top_ - b[2]) : 0.0;
      t.sections.push_back(sec);
      if ((startGiven_ && sec.s < start_) || (endGiven_ && sec.s > end_)) continue;
      ++t.sectionsCounted;
      sumW += sec.width;
      sumD += sec.depth;
      t.maxWidth = std::max(t.maxWidth, sec.width);
      t.maxDepth = std::max(t.maxDepth, sec.depth);
    }
    if (t.sectionsCounted > 0) {
      t.meanWidth = sumW / t.sectionsCounted;
      t.meanDepth = sumD / t.sectionsCounted;
    }
  }

  // Particles: volume, melted volume and unmelted point count per body.
  const std::size_t nb = static_cast<std::size_t>(d.numBodies);
  std::vector<double> local(3 * nb, 0.0), global(3 * nb, 0.0);
  for (LO p = 0; p < d.numPoints(); ++p) {
    double* b = &local[3 * static_cast<std::size_t>(d.mpBody[p])];
    b[0] += d.mpVolume0[p];
    if (melted_[p]) b[1] += d.mpVolume0[p];
    else b[2] += 1;
  }
  if (nb > 0) Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(), global.data());
  for (std::size_t b = 0; b < nb; ++b) {
    if (!inRegion_[b]) continue;
    const double* g = &global[3 * b];
    ++t.particles;
    t.particleVolume += g[0];
    if (g[1] > 0) ++t.touchedParticles;
    if (g[2] == 0) {
      ++t.meltedParticles;
      t.meltedParticleVolume += g[0];
    }
  }
  t.meltedParticleRatio = t.particleVolume > 0 ? t.meltedParticleVolume / t.particleVolume : 0.0;
  return t;
}

}  // namespace hotm
