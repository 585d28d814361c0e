#include "analysis/Hotm_MeltPool.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "analysis/Hotm_CellFraction.hpp"
#include "materials/Hotm_Material.hpp"
#include "parallel/Hotm_Distribution.hpp"

namespace hotm {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// A line is searched up to this many spacings h beyond its liquid point (the isotherm is within about one point
// spacing, h / 2, of the outermost liquid point); lines whose linear estimate is more than kMargin h short of the
// best estimate are not searched (the estimate's error, the field's curvature over up to 1.5 h, varies between the
// lines by more than 0.25 h: with kMargin = 0.25 the depth of case i read up to 0.6% below the field's isotherm at
// some steps; with 1, within 0.14% of it, the resolution of the probes that located it). Crossings are found to
// kRootTol h, the body's edge to kEdgeTol h.
constexpr double kRootTol = 1e-10, kEdgeTol = 1e-8;
constexpr double kReach = 1.5, kMargin = 1.0;
// The best line of each extent is shifted across its direction (golden sections of kGolden samples over +-h / 2,
// one per transverse axis): lines from fixed starts sample an extreme between them, an error up to
// (offset)^2 / (2 R) (R the isotherm's radius of curvature) that made the per-step width read low by 0.1-0.2%.
constexpr int kGolden = 10;
}  // namespace

std::shared_ptr<const ParameterSchema> MeltPoolAnalysis::schema() {
  static std::shared_ptr<const ParameterSchema> s = [] {
    auto m = std::make_shared<ParameterSchema>(
        "Melt-pool metrics of a laser track (present = on; needs the Thermal Solver), measured on the isotherm T_m "
        "(each material's Melting Temperature, or Isotherm Temperature) of the LME temperature field, located "
        "between the points by root-finding on the interpolant. Every step: the pool's length along the scan, width "
        "across it, depth below the substrate top and molten volume (with latent heat the lumped liquid volume of "
        "the nodal enthalpies, else the volume at or above Isotherm Temperature; time_history.csv). At the end: the track (the union of the pools), its width and depth per cross-section "
        "(melt_pool_track.csv) with their mean and maximum, and the melted-particle ratio (volume fraction of the "
        "powder particles whose points all have been liquid; the paper's sec. 5). z is up. Accuracy: "
        "docs/analysis.md.");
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
                 "Length along the scan of the track's cross-sections (melt_pool_track.csv); section k covers "
                 "k L <= x . e < (k + 1) L.", "m")
        .positive();
    m->addDouble("Isotherm Temperature",
                 "Temperature of the isotherm measured, the same for every material (e.g. to measure a pool in a "
                 "material without latent heat, or another isotherm); the molten volume is then the volume at or "
                 "above it (the temperature linear in each cell). Default: each material's Melting Temperature "
                 "(points of a material without one never count), and the molten volume is the lumped liquid "
                 "volume sum_p V_p sum_a N_a(x_p) f_l(T_a) of the nodal temperatures (the latent enthalpy over "
                 "rho L).", "K")
        .positive();
    m->addStringArray("Symmetry Planes", std::vector<std::string>{},
                      "Planes of symmetry of the domain, each 'x = <value in m>' or 'y = <value in m>' (e.g. {y = 0} "
                      "for a half domain cut along the scan): the pool is mirrored in them, so that length, width and "
                      "molten volume are those of the whole pool. A plane must contain the scan direction (it "
                      "mirrors widths) or be perpendicular to it (it mirrors the length; the track's sections are not "
                      "mirrored in it).");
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
  if (p.isParameter("Isotherm Temperature")) isotherm_ = p.get<double>("Isotherm Temperature");
  const std::string planeAllowed =
      "'x = <value>' or 'y = <value>' (m), a vertical plane that contains the scan direction or is perpendicular to it";
  for (const auto& text : p.get<Teuchos::Array<std::string>>("Symmetry Planes")) {
    std::string t;
    for (char ch : text)
      if (!std::isspace(static_cast<unsigned char>(ch))) t += ch;
    const bool axisOk = t.size() > 2 && (t[0] == 'x' || t[0] == 'y') && t[1] == '=';
    double v = 0;
    std::size_t used = 0;
    bool numOk = false;
    if (axisOk) {
      try {
        v = std::stod(t.substr(2), &used);
        numOk = used == t.size() - 2 && std::isfinite(v);
      } catch (const std::exception&) {
        numOk = false;
      }
    }
    if (!axisOk || !numOk) throw InputError(ctx, "Symmetry Planes", "entry '" + text + "' is not a plane", planeAllowed);
    // The plane's normal is the axis a: it mirrors c if the normal is across the scan, s if along it.
    const double na[2] = {t[0] == 'x' ? 1.0 : 0.0, t[0] == 'y' ? 1.0 : 0.0};
    const double along = na[0] * e_[0] + na[1] * e_[1];         // normal . e
    const double across = -na[0] * e_[1] + na[1] * e_[0];       // normal . (e_z x e)
    Mirror m;
    m.text = text;
    if (std::abs(std::abs(along) - 1) < 1e-9) {
      m.along = true;
      m.value = along * v;
    } else if (std::abs(std::abs(across) - 1) < 1e-9) {
      m.value = across * v;
    } else {
      throw InputError(ctx, "Symmetry Planes", "plane '" + text + "' is neither along nor across the Scan Direction",
                       planeAllowed);
    }
    mirrors_.push_back(m);
  }
}

void MeltPoolAnalysis::direction(int k, double* dir) const {
  const double n[2] = {-e_[1], e_[0]};
  dir[2] = 0;
  switch (k) {
    case 0: dir[0] = e_[0]; dir[1] = e_[1]; break;
    case 1: dir[0] = -e_[0]; dir[1] = -e_[1]; break;
    case 2: dir[0] = n[0]; dir[1] = n[1]; break;
    case 3: dir[0] = -n[0]; dir[1] = -n[1]; break;
    default: dir[0] = 0; dir[1] = 0; dir[2] = -1; break;
  }
}

void MeltPoolAnalysis::setup(const LocalDiscretization& d, const double* nodeX,
                             const std::vector<const Material*>& materials, const Teuchos::Comm<int>& comm) {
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
  const LO np = d.numPoints();
  melted_.assign(static_cast<std::size_t>(np), 0);
  materials_ = materials;
  pointIso_.assign(static_cast<std::size_t>(np), 0.0);
  for (LO p = 0; p < np; ++p) {
    const int m = d.mpMaterial.empty() ? -1 : d.mpMaterial[p];
    pointIso_[p] = isotherm_ > 0 ? isotherm_
                   : (m >= 0 && static_cast<std::size_t>(m) < materials_.size() && materials_[m]) ? materials_[m]->meltingTemperature()
                                                                                                   : 0.0;
  }
  // Per region the isotherm (for surface nodes), per owned node the largest spacing of the points of its tets.
  regionIso_.assign(d.regionNames.size(), 0.0);
  for (LO p = 0; p < np; ++p) regionIso_[static_cast<std::size_t>(d.mpRegion[p])] = pointIso_[p];
  {
    std::vector<double> g(regionIso_.size(), 0.0);
    if (!g.empty()) Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, static_cast<int>(g.size()), regionIso_.data(), g.data());
    regionIso_ = g;
  }
  // A node's tets may lie on several ranks: the largest over all of them (owners' copies by ABSMAX), so that its
  // lines reach as far on any partition.
  const std::size_t nov = static_cast<std::size_t>(d.numOverlapNodes());
  std::vector<double> hOv(nov, 0.0);
  if (d.mpNodes.size() == 4 * static_cast<std::size_t>(np))
    for (LO p = 0; p < np; ++p)
      for (int v = 0; v < 4; ++v) {
        const LO a = d.mpNodes[4 * p + v];
        if (a >= 0 && static_cast<std::size_t>(a) < nov) hOv[a] = std::max(hOv[a], d.mpSpacing[p]);
      }
  if (comm.getSize() > 1 && d.nodeImporter) {
    mv_t own(d.ownedNodeMap, 1), ov(d.overlapNodeMap, 1);
    {
      auto v = ov.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (std::size_t a = 0; a < nov; ++a) v(a, 0) = hOv[a];
    }
    own.putScalar(0.0);
    own.doExport(ov, *d.nodeImporter, Tpetra::ABSMAX);
    auto v = own.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO a = 0; a < d.numOwnedNodes; ++a) hOv[a] = v(a, 0);
  }
  nodeH_.assign(hOv.begin(), hOv.begin() + d.numOwnedNodes);
  // Symmetry planes: the domain must lie on one side; the side towards the plane needs no search (its extreme is
  // the mirror image of the other side's).
  for (auto& mr : mirrors_) {
    double lo = kInf, hi = -kInf, glo, ghi;
    for (LO p = 0; p < np; ++p) {
      double s, c;
      frame(&d.mpX[3 * p], s, c);
      const double u = mr.along ? s : c;
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
    hi = -hi;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, lo, Teuchos::outArg(glo));
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, hi, Teuchos::outArg(ghi));
    ghi = -ghi;
    if (glo >= mr.value) mr.side = 1;
    else if (ghi <= mr.value) mr.side = -1;
    else
      throw InputError(ctx_, "Symmetry Planes",
                       "the plane '" + mr.text + "' passes through the domain (material points on both sides)",
                       "planes on a face of the domain, the domain on one side");
    skip_[(mr.along ? 0 : 2) + (mr.side > 0 ? 1 : 0)] = true;
  }
  // Each point's cell: its tetrahedron, whose barycentre it is, relative to the point.
  cell_.clear();
  if (nodeX && d.mpNodes.size() == 4 * static_cast<std::size_t>(np)) {
    cell_.resize(12 * static_cast<std::size_t>(np));
    for (LO p = 0; p < np; ++p)
      for (int v = 0; v < 4; ++v)
        for (int c = 0; c < 3; ++c)
          cell_[12 * p + 3 * v + c] = nodeX[3 * static_cast<std::size_t>(d.mpNodes[4 * p + v]) + c] - d.mpX[3 * p + c];
  }

  // Bodies: a particle has no point in a substrate region; its centroid decides whether it is in the box.
  const int nb = d.numBodies;
  std::vector<double> local(5 * static_cast<std::size_t>(nb), 0.0), global(local.size());
  for (LO p = 0; p < np; ++p) {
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

// Distance along direction k from a liquid start to the isotherm (or to the body's boundary, where the LME has no
// weights), at most kReach h. guess: the linear estimate of that distance.
double MeltPoolAnalysis::crossing(const MeltPoolField& f, const Start& st, int k, double guess) {
  double dir[3];
  direction(k, dir);
  const double h = st.h, reach = kReach * h, iso = st.iso;
  const double* x0 = st.x;
  const auto value = [&](double t, double& T) {
    const double x[3] = {x0[0] + t * dir[0], x0[1] + t * dir[1], x0[2] + t * dir[2]};
    return sampler_.sample(x, h, f.nodeT, &T);
  };
  sampler_.resetWarmStart();  // the samples of one line warm-start each other
  double ta = 0, fa = st.T - iso, T = 0;
  if (value(0, T)) fa = T - iso;
  // First try just beyond the linear estimate, then march on in steps of h / 4.
  const double step = 0.25 * h;
  double tb = std::clamp(1.05 * guess + 0.01 * h, 0.01 * h, reach), fb = 0;
  bool boundary = false, found = false;
  for (;;) {
    if (!value(tb, T)) {
      boundary = true;
      break;
    }
    fb = T - iso;
    if (fb < 0) {
      found = true;
      break;
    }
    ta = tb;
    fa = fb;
    if (tb >= reach) break;
    tb = std::min(tb + step, reach);
  }
  double t = ta;
  if (found && fa >= 0) {
    // Illinois (regula falsi with halving): fa >= 0 > fb; the interval shrinks to round-off.
    int side = 0;
    for (int it = 0; it < 100 && tb - ta > kRootTol * h; ++it) {
      const double tm = fa == fb ? 0.5 * (ta + tb) : std::clamp(ta + fa * (tb - ta) / (fa - fb), ta, tb);
      double fm;
      if (!value(tm, T)) {  // the body ends inside the bracket: the boundary is the limit
        tb = tm;
        boundary = true;
        found = false;
        break;
      }
      fm = T - iso;
      if (std::abs(fm) <= 1e-14 * iso) {  // on the isotherm to round-off
        ta = tb = tm;
        fa = fb = 0;
        break;
      }
      if (fm >= 0) {
        ta = tm;
        fa = fm;
        if (side == 1) fb *= 0.5;
        side = 1;
      } else {
        tb = tm;
        fb = fm;
        if (side == -1) fa *= 0.5;
        side = -1;
      }
    }
    t = found ? (ta == tb || fa == fb ? 0.5 * (ta + tb) : std::clamp(ta + fa * (tb - ta) / (fa - fb), ta, tb)) : ta;
  }
  if (boundary) {
    // Bisection on "has LME weights" between ta (inside) and tb (outside): the edge of the body.
    for (int it = 0; it < 60 && tb - ta > kEdgeTol * h; ++it) {
      const double tm = 0.5 * (ta + tb);
      double Tm;
      if (value(tm, Tm) && Tm >= iso) ta = tm;
      else tb = tm;
    }
    t = ta;
  }
  return t;
}

double MeltPoolAnalysis::refineExtreme(const MeltPoolField& f, const Start& st, int k, double base) {
  double dir[3], axes[3][3];
  direction(k, dir);
  direction(0, axes[0]);
  direction(2, axes[1]);
  axes[2][0] = axes[2][1] = 0;
  axes[2][2] = 1;
  const int skipAxis = k <= 1 ? 0 : (k <= 3 ? 1 : 2);
  Start cur = st;
  double best = base;
  // The extreme coordinate of the line from st shifted by t along axis a; -inf if that start is not in the pool.
  const auto lineAt = [&](const Start& from, int a, double t, Start& moved) {
    moved = from;
    for (int c = 0; c < 3; ++c) moved.x[c] = from.x[c] + t * axes[a][c];
    sampler_.resetWarmStart();
    if (!sampler_.sample(moved.x, moved.h, f.nodeT, &moved.T) || !(moved.T >= moved.iso)) return -kInf;
    const double u = moved.coordinate(dir);
    return u + crossing(f, moved, k, std::max(0.0, best - u));
  };
  constexpr double kInvPhi = 0.6180339887498949;
  for (int a = 0; a < 3; ++a) {
    if (a == skipAxis) continue;
    double lo = -0.5 * st.h, hi = 0.5 * st.h;
    double t1 = hi - kInvPhi * (hi - lo), t2 = lo + kInvPhi * (hi - lo);
    Start s1, s2;
    double g1 = lineAt(cur, a, t1, s1), g2 = lineAt(cur, a, t2, s2);
    Start bestStart = cur;
    for (int it = 0; it < kGolden; ++it) {
      if (g1 > best) best = g1, bestStart = s1;
      if (g2 > best) best = g2, bestStart = s2;
      if (g1 >= g2) {
        hi = t2;
        t2 = t1;
        g2 = g1;
        s2 = s1;
        t1 = hi - kInvPhi * (hi - lo);
        g1 = lineAt(cur, a, t1, s1);
      } else {
        lo = t1;
        t1 = t2;
        g1 = g2;
        s1 = s2;
        t2 = lo + kInvPhi * (hi - lo);
        g2 = lineAt(cur, a, t2, s2);
      }
    }
    if (g1 > best) best = g1, bestStart = s1;
    if (g2 > best) best = g2, bestStart = s2;
    cur = bestStart;  // the next axis searches around the best start so far
  }
  return best;
}

double MeltPoolAnalysis::cellVolume(const LocalDiscretization& d, const MeltPoolField& f, LO p, const double* g) const {
  const double iso = pointIso_[p], V = d.mpVolume[p];
  double lo = iso, hi = iso;
  const Material* mat = nullptr;
  if (isotherm_ <= 0) {
    mat = materials_[static_cast<std::size_t>(d.mpMaterial[p])];
    lo = std::min(iso, mat->solidusTemperature());
    hi = 2 * iso - lo;
  }
  if (mat && f.shape && f.offsets && f.nodes) {
    // With latent heat: the point's share of the lumped liquid volume, V_p sum_a N_a(x_p) f_l(T_a), so that the
    // volume is the latent enthalpy over rho L, which the solver conserves. The mean of f_l(T) over the cell does
    // not converge as the smoothing narrows with h (0.7% high on the Stefan problem): the solid ahead of the front
    // rises slowly towards T_m, and f_l of the interpolated temperature there is not the enthalpy's liquid.
    double fl = 0;
    for (std::int64_t j = f.offsets[p]; j < f.offsets[p + 1]; ++j) fl += f.shape[j] * mat->liquidFraction(f.nodeT[f.nodes[j]]);
    return V * fl;
  }
  const double Tp = f.pointT[p];
  if (cell_.empty()) {  // no cell: the point's own value
    return V * (mat ? mat->liquidFraction(Tp) : (Tp >= iso ? 1.0 : 0.0));
  }
  // The cell's vertices in the current configuration, x_v - x_p = F (X_v - X_p); T linear over it.
  const double* F = &d.mpF[9 * p];
  double t[4];
  for (int v = 0; v < 4; ++v) {
    const double* r = &cell_[12 * p + 3 * v];
    double dT = 0;
    for (int i = 0; i < 3; ++i) dT += g[i] * (F[3 * i] * r[0] + F[3 * i + 1] * r[1] + F[3 * i + 2] * r[2]);
    t[v] = Tp + dT;
  }
  if (!mat) return V * tetMeanOf(t, nullptr, iso, iso);
  return V * tetMeanOf(t, [mat](double T) { return mat->liquidFraction(T); }, lo, hi);
}

MeltPoolSize MeltPoolAnalysis::update(const LocalDiscretization& d, const MeltPoolField& f, const Teuchos::Comm<int>& comm) {
  const LO np = d.numPoints();
  const std::size_t nn = static_cast<std::size_t>(d.numOverlapNodes());
  double rcMax = 0;
  for (LO p = 0; p < np; ++p) rcMax = std::max(rcMax, cutoffRadius(d.mpSpacing[p], f.lme));
  sampler_.build(f.nodeX, d.nodeGid.data(), nn, rcMax, f.lme);

  // 1. The liquid points, their temperature gradients and the molten volume; per direction the linear estimate
  //    of the isotherm beyond each liquid point.
  std::vector<Start> starts;
  double vol = 0;
  const bool useGrad = f.gradient && f.offsets && f.nodes;
  for (LO p = 0; p < np; ++p) {
    const double iso = pointIso_[p];
    if (!(iso > 0)) continue;
    double g[3] = {0, 0, 0};
    if (useGrad)
      for (std::int64_t j = f.offsets[p]; j < f.offsets[p + 1]; ++j)
        for (int c = 0; c < 3; ++c) g[c] += f.gradient[3 * j + c] * f.nodeT[f.nodes[j]];
    vol += cellVolume(d, f, p, g);
    if (!(f.pointT[p] >= iso)) continue;
    melted_[p] = 1;
    Start st;
    for (int c = 0; c < 3; ++c) st.x[c] = d.mpX[3 * p + c];
    st.h = d.mpSpacing[p];
    st.T = f.pointT[p];
    st.iso = iso;
    st.substrate = regionIsSubstrate_[static_cast<std::size_t>(d.mpRegion[p])];
    for (int k = 0; k < 5; ++k) {
      double dir[3];
      direction(k, dir);
      const double slope = g[0] * dir[0] + g[1] * dir[1] + g[2] * dir[2];
      const double reach = kReach * st.h;
      st.est[k] = st.coordinate(dir) + (slope < 0 ? std::min(reach, (st.T - iso) / -slope) : reach);
    }
    starts.push_back(st);
  }

  // 2. Liquid surface nodes near the pool: the extremes of a surface-heated pool lie on the surface, which no
  //    material point reaches. Their estimate is the upper bound, a full reach.
  double box[4] = {-kInf, -kInf, -kInf, -kInf}, gbox[4];
  for (const auto& st : starts)
    for (int k = 0; k < 4; ++k) {
      double dir[3];
      direction(k, dir);
      box[k] = std::max(box[k], st.coordinate(dir) + 2 * kReach * st.h);
    }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 4, box, gbox);
  if (gbox[0] > -kInf)
    for (std::size_t q = 0; q < d.surfaceNode.size(); ++q) {
      const LO a = d.surfaceNode[q];
      const double iso = regionIso_[static_cast<std::size_t>(d.nodeRegion[a])];
      const double h = nodeH_.empty() ? 0.0 : nodeH_[a];
      if (!(iso > 0) || !(h > 0)) continue;
      Start st;
      for (int c = 0; c < 3; ++c) st.x[c] = f.nodeX[3 * a + c];
      bool inBox = true;
      for (int k = 0; k < 4 && inBox; ++k) {
        double dir[3];
        direction(k, dir);
        inBox = st.coordinate(dir) <= gbox[k];
      }
      if (!inBox) continue;
      sampler_.resetWarmStart();
      if (!sampler_.sample(st.x, h, f.nodeT, &st.T) || !(st.T >= iso)) continue;
      st.h = h;
      st.iso = iso;
      st.node = true;
      st.substrate = regionIsSubstrate_[static_cast<std::size_t>(d.nodeRegion[a])];
      for (int k = 0; k < 5; ++k) {
        double dir[3];
        direction(k, dir);
        st.est[k] = st.coordinate(dir) + kReach * h;
      }
      starts.push_back(st);
    }
  const std::size_t nl = starts.size();
  for (auto& st : starts)
    if (!st.substrate) st.est[4] = -kInf;  // the depth is the substrate's

  // 3. The sections the pool touches now (the same window on every rank).
  long long kw[2] = {std::numeric_limits<long long>::max(), std::numeric_limits<long long>::max()}, gkw[2];
  std::vector<long long> secOf(nl);
  for (std::size_t i = 0; i < nl; ++i) {
    double s, c;
    frame(starts[i].x, s, c);
    secOf[i] = static_cast<long long>(std::floor(s / section_));
    kw[0] = std::min(kw[0], secOf[i]);
    kw[1] = std::min(kw[1], -secOf[i]);
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, 2, kw, gkw);
  const bool any = gkw[0] != std::numeric_limits<long long>::max();
  const long long k0 = any ? gkw[0] : 0, k1 = any ? -gkw[1] : -1;
  const std::size_t ns = any ? static_cast<std::size_t>(std::min<long long>(k1 - k0 + 1, 1000000)) : 0;
  const auto sectionIndex = [&](std::size_t i) {
    return static_cast<std::size_t>(std::clamp<long long>(secOf[i] - k0, 0, static_cast<long long>(ns) - 1));
  };

  // 4. Best estimates: for the pool (5 directions) and per section (c, -c, -z: directions 2, 3, 4), separately for
  //    the points and the surface nodes. A surface node's estimate is an upper bound (a full reach): on a face
  //    inside the pool (a symmetry plane) the nodes' bounds would otherwise exclude the points' lines, whose
  //    estimates are close, and the depth of case i read up to 0.8% below its field's.
  //    Then the starts' own largest coordinates and the domain's (over all nodes): where a start lies on the
  //    domain's extreme, no line can reach farther and that direction is not searched (a pool across the whole
  //    domain, as in the Stefan column, would otherwise search a line from every start near a wall).
  const std::size_t nb = 5 + 3 * ns;
  std::vector<double> best(3 * nb + 5, -kInf), gbest(best.size());
  double* startMax = &best[2 * nb];
  for (std::size_t i = 0; i < nl; ++i) {
    const std::size_t sk = sectionIndex(i), g = starts[i].node ? nb : 0;
    for (int k = 0; k < 5; ++k) best[g + k] = std::max(best[g + k], starts[i].est[k]);
    for (int k = 0; k < 3; ++k) best[g + 5 + 3 * sk + k] = std::max(best[g + 5 + 3 * sk + k], starts[i].est[2 + k]);
    for (int k = 0; k < 5; ++k) {
      if (k == 4 && !starts[i].substrate) continue;
      double dir[3];
      direction(k, dir);
      const double u = starts[i].coordinate(dir);
      startMax[k] = std::max(startMax[k], u);
      if (k >= 2) startMax[5 + 3 * sk + (k - 2)] = std::max(startMax[5 + 3 * sk + (k - 2)], u);
    }
  }
  for (std::size_t a = 0; a < nn; ++a)
    for (int k = 0; k < 5; ++k) {
      double dir[3];
      direction(k, dir);
      const double* x = &f.nodeX[3 * a];
      best[3 * nb + k] = std::max(best[3 * nb + k], dir[0] * x[0] + dir[1] * x[1] + dir[2] * x[2]);
    }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, static_cast<int>(best.size()), best.data(), gbest.data());
  const double* gStartMax = &gbest[2 * nb];
  const double* domainMax = &gbest[3 * nb];

  // 5. Root-finding along the lines whose estimate comes close to the best one (or to the section's record).
  std::vector<double> ext(5 + 3 * ns, -kInf), gext(ext.size());
  std::size_t bestLine[5] = {nl, nl, nl, nl, nl};  // per direction: the local line of the largest extent
  double bestLineX[5] = {-kInf, -kInf, -kInf, -kInf, -kInf};
  for (std::size_t i = 0; i < nl; ++i) {
    const Start& st = starts[i];
    const double h = st.h;
    const std::size_t sk = sectionIndex(i);
    const double* gb = &gbest[st.node ? nb : 0];
    const auto rec = sections_.find(k0 + static_cast<long long>(sk));
    for (int k = 0; k < 5; ++k) {
      const double e = st.est[k];
      if (e == -kInf || skip_[k]) continue;
      const bool forPool = e >= gb[k] - kMargin * h && gStartMax[k] < domainMax[k];
      bool forSection = false;
      if (k >= 2) {
        const double record = rec == sections_.end() ? -kInf : rec->second.m[k - 2];
        forSection = e >= gb[5 + 3 * sk + (k - 2)] - kMargin * h && e > record - kMargin * h &&
                     gStartMax[5 + 3 * sk + (k - 2)] < domainMax[k];
      }
      if (!forPool && !forSection) continue;
      double dir[3];
      direction(k, dir);
      const double u = st.coordinate(dir);
      const double x = u + crossing(f, st, k, e - u);
      if (forPool && x > ext[k]) {
        ext[k] = x;
        bestLine[k] = i;
        bestLineX[k] = x;
      }
      if (forSection) ext[5 + 3 * sk + (k - 2)] = std::max(ext[5 + 3 * sk + (k - 2)], x);
    }
  }
  // A liquid start is itself inside the pool: the extents are at least its coordinates.
  for (std::size_t i = 0; i < nl; ++i) {
    const std::size_t sk = sectionIndex(i);
    for (int k = 0; k < 5; ++k) {
      if (k == 4 && !starts[i].substrate) continue;
      double dir[3];
      direction(k, dir);
      const double u = starts[i].coordinate(dir);
      ext[k] = std::max(ext[k], u);
      if (k >= 2) ext[5 + 3 * sk + (k - 2)] = std::max(ext[5 + 3 * sk + (k - 2)], u);
    }
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, static_cast<int>(ext.size()), ext.data(), gext.data());
  // The pool's extremes between the starts: the rank(s) holding the best line shift it (the same computation on
  // any rank that holds that start, so the result does not depend on the partition).
  double refined[5], grefined[5];
  for (int k = 0; k < 5; ++k) {
    refined[k] = -kInf;
    if (bestLine[k] < nl && bestLineX[k] == gext[k]) refined[k] = refineExtreme(f, starts[bestLine[k]], k, gext[k]);
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, 5, refined, grefined);
  for (int k = 0; k < 5; ++k) gext[k] = std::max(gext[k], grefined[k]);
  double gvol = 0;
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, vol, Teuchos::outArg(gvol));

  // 5. The track's records.
  for (std::size_t sk = 0; sk < ns; ++sk) {
    const double* g = &gext[5 + 3 * sk];
    if (g[0] == -kInf && g[1] == -kInf && g[2] == -kInf) continue;
    auto it = sections_.find(k0 + static_cast<long long>(sk));
    if (it == sections_.end()) it = sections_.emplace(k0 + static_cast<long long>(sk), Section{{-kInf, -kInf, -kInf}}).first;
    for (int k = 0; k < 3; ++k) it->second.m[k] = std::max(it->second.m[k], g[k]);
  }

  // 6. The pool now, mirrored in the symmetry planes.
  MeltPoolSize m;
  double factor = 1;
  for (std::size_t i = 0; i < mirrors_.size(); ++i) factor *= 2;
  m.volume = factor * gvol;
  if (gext[0] > -kInf) {
    double smax = gext[0], smin = -gext[1], cmax = gext[2], cmin = -gext[3];
    for (const auto& mr : mirrors_) {
      double& hi = mr.along ? smax : cmax;
      double& lo = mr.along ? smin : cmin;
      const double h2 = std::max(hi, 2 * mr.value - lo), l2 = std::min(lo, 2 * mr.value - hi);
      hi = h2;
      lo = l2;
    }
    m.length = smax - smin;
    m.width = cmax - cmin;
  }
  if (gext[4] > -kInf) m.depth = std::max(0.0, top_ + gext[4]);
  return m;
}

TrackSummary MeltPoolAnalysis::track(const LocalDiscretization& d, const Teuchos::Comm<int>& comm) const {
  TrackSummary t;
  double sumW = 0, sumD = 0;
  for (const auto& [k, sec] : sections_) {
    if (sec.m[0] == -kInf) continue;
    double cmax = sec.m[0], cmin = -sec.m[1];
    for (const auto& mr : mirrors_) {
      if (mr.along) continue;
      const double h2 = std::max(cmax, 2 * mr.value - cmin), l2 = std::min(cmin, 2 * mr.value - cmax);
      cmax = h2;
      cmin = l2;
    }
    TrackSection s;
    s.s = (static_cast<double>(k) + 0.5) * section_;
    s.width = cmax - cmin;
    s.depth = sec.m[2] > -kInf ? std::max(0.0, top_ + sec.m[2]) : 0.0;
    t.sections.push_back(s);
    if ((startGiven_ && s.s < start_) || (endGiven_ && s.s > end_)) continue;
    ++t.sectionsCounted;
    sumW += s.width;
    sumD += s.depth;
    t.maxWidth = std::max(t.maxWidth, s.width);
    t.maxDepth = std::max(t.maxDepth, s.depth);
  }
  if (t.sectionsCounted > 0) {
    t.meanWidth = sumW / t.sectionsCounted;
    t.meanDepth = sumD / t.sectionsCounted;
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
