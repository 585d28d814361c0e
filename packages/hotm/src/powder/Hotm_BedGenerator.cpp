#include "powder/Hotm_BedGenerator.hpp"

#include <Teuchos_Array.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "powder/Hotm_ParticleShape.hpp"
#include "powder/Hotm_PowderRandom.hpp"
#include "powder/Hotm_RandomInsertion.hpp"
#include "powder/Hotm_SizeDistribution.hpp"

namespace hotm::powder {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Random sequential insertion of spheres jams near a solid fraction of 0.38; above ~0.35 the attempts explode.
constexpr double kMaxInsertionFill = 0.35;

std::shared_ptr<const ParameterSchema> sizeSchema() {
  auto s = std::make_shared<ParameterSchema>(
      "The particle size distribution. Diameters are drawn by number; with Basis = Volume the distribution given is "
      "that of the powder's volume (mass) over diameter.");
  s->addString("Type", "'Truncated Gaussian' (Mean Diameter, Standard Deviation), 'Log Normal' (Median Diameter, "
               "Geometric Standard Deviation), both with Minimum and Maximum Diameter; or 'Measured' (File).")
      .isRequired()
      .oneOf({"Truncated Gaussian", "Log Normal", "Measured"});
  s->addString("Basis", "Number", "What the distribution counts: 'Number' of particles or 'Volume' (mass) of powder.")
      .oneOf({"Number", "Volume"});
  s->addDouble("Mean Diameter", "Truncated Gaussian: mean of the untruncated normal distribution.", "m").positive();
  s->addDouble("Standard Deviation", "Truncated Gaussian: standard deviation of the untruncated normal.", "m").positive();
  s->addDouble("Median Diameter", "Log Normal: the median exp(mu) of the untruncated distribution.", "m").positive();
  s->addDouble("Geometric Standard Deviation", "Log Normal: exp(sigma) of ln d, larger than 1.", "-").greaterThan(1.0);
  s->addDouble("Minimum Diameter", "Truncated Gaussian and Log Normal: the smallest diameter drawn.", "m").positive();
  s->addDouble("Maximum Diameter", "Truncated Gaussian and Log Normal: the largest diameter drawn; above Minimum "
               "Diameter.", "m").positive();
  s->addString("File", "Measured: a CSV file of rows 'diameter_m,cumulative_fraction' (a header line allowed), "
               "diameters (m) increasing, cumulative fractions (-) non-decreasing from 0 to 1; relative to the input "
               "file's directory.").nonEmpty();
  return s;
}

std::shared_ptr<const ParameterSchema> shapeSchema() {
  auto s = std::make_shared<ParameterSchema>(
      "Particle shapes: solid spheres by default; fractions hollow, multisphere clumps, satellite particles and "
      "irregular (elongated) particles, drawn at random per particle; the four fractions sum to at most 1.");
  s->addDouble("Hollow Fraction", 0.0, "Fraction of the particles (by number) that are hollow spheres.", "-").atLeast(0).atMost(1);
  s->addDouble("Hollow Inner Radius Ratio", 0.6, "Void radius of a hollow sphere over its outer radius (the wall is "
               "(1 - ratio) times the radius thick).", "-").positive().lessThan(1);
  s->addDouble("Clump Fraction", 0.0, "Fraction of the particles (by number) that are multisphere clumps.", "-").atLeast(0).atMost(1);
  s->addDouble("Clump Aspect Ratio", 1.5, "Length over width of a clump: a chain of Clump Spheres equal spheres of "
               "the drawn diameter along a line, overall length ratio times the diameter; below Clump Spheres so "
               "that neighbours overlap.", "-").greaterThan(1);
  s->addInt("Clump Spheres", 2, "Spheres in a chain clump.").atLeast(2).atMost(16);
  s->addDoubleArray("Clump Template", "An explicit clump instead of the chain: {x1, y1, z1, r1, x2, ...}, centres and "
                    "radii in units of the drawn radius (d/2); at least 2 spheres, each overlapping another.", "-");
  // Defective particles: satellites (small spheres fused onto a particle) and irregular, elongated particles.
  s->addDouble("Satellite Fraction", 0.0, "Fraction of the particles (by number) that carry satellites: small spheres "
               "fused onto a sphere of the drawn diameter, in random directions.", "-").atLeast(0).atMost(1);
  s->addInt("Satellites Per Particle", 1, "Satellites on each satellite particle.").atLeast(1).atMost(8);
  s->addDouble("Satellite Radius Ratio", 0.3, "Radius of a satellite over its host's radius (the drawn d/2).", "-")
      .positive().lessThan(1);
  s->addDouble("Satellite Embedding", 0.25, "Depth a satellite sinks into its host over the satellite's diameter "
               "(0: touching, 1: inside); its centre lies d/2 + r (1 - 2 embedding) from the host's.", "-")
      .positive().lessThan(1);
  s->addDouble("Irregular Fraction", 0.0, "Fraction of the particles (by number) that are irregular, elongated "
               "clumps: Irregular Spheres spheres along a line with random aspect ratio, radii and lateral offsets.",
               "-").atLeast(0).atMost(1);
  s->addInt("Irregular Spheres", 3, "Spheres of an irregular particle.").atLeast(2).atMost(16);
  s->addDouble("Irregular Aspect Ratio Minimum", 1.2, "Smallest aspect ratio of an irregular particle: the span of "
               "its sphere centres plus d, over d; drawn uniformly between the minimum and the maximum.", "-").greaterThan(1);
  s->addDouble("Irregular Aspect Ratio Maximum", 2.0, "Largest aspect ratio of an irregular particle; at least the "
               "minimum.", "-").greaterThan(1);
  s->addDouble("Irregular Radius Variation", 0.2, "v: each sphere of an irregular particle has a radius drawn "
               "uniformly in [(1 - v) d/2, d/2] and its centre moved sideways by up to v d/2 in y and in z (each "
               "uniform); neighbouring spheres must still overlap at the largest aspect ratio.", "-").atLeast(0).lessThan(1);
  return s;
}

std::shared_ptr<const ParameterSchema> compactionSchema() {
  auto s = std::make_shared<ParameterSchema>(
      "DEM compaction of the inserted particles onto the substrate top (rigid particles, normal contact, optional "
      "friction, gravity). It stops at the target packing density in the layer, or when the bed is at rest, or at "
      "Maximum Steps.");
  s->addBool("Enabled", true, "Run the DEM; false keeps the loose inserted bed.");
  s->addString("Contact Model", "Hertz", "'Hertz' (with Tsuji's damping for the restitution) or 'Linear Spring "
               "Dashpot' (needs Normal Stiffness).").oneOf({"Hertz", "Linear Spring Dashpot"});
  s->addDouble("Young's Modulus", 1e8, "Young's modulus of the particles and the substrate for the Hertz contact. "
               "DEM codes commonly reduce it (real Ti-6Al-4V: 1.1e11 Pa): the time step scales as E^-0.4 and the "
               "overlaps as E^-0.4 too.", "Pa").positive();
  s->addDouble("Poisson's Ratio", 0.3, "Poisson's ratio for the Hertz contact.", "-").greaterThan(-1).lessThan(0.5);
  s->addDouble("Normal Stiffness", "Linear Spring Dashpot: the spring constant k_n.", "N/m").positive();
  s->addDouble("Restitution", 0.5, "Normal coefficient of restitution of a collision.", "-").positive().atMost(1);
  s->addDouble("Friction Coefficient", 0.0, "Coulomb sliding friction (regularized: viscous below the Coulomb "
               "limit, no tangential spring); 0: frictionless.", "-").atLeast(0);
  s->addDoubleArray("Gravity", {0.0, 0.0, -9.81}, "Gravitational acceleration {gx, gy, gz}.", "m/s^2").lengthAtLeast(3);
  s->addDouble("Background Damping", 0.0, "A drag force -c m v on every particle (like air); 0: none.", "1/s").atLeast(0);
  s->addDoubleArray("Initial Velocity", {0.0, 0.0, 0.0}, "Velocity {vx, vy, vz} of every particle after insertion.",
                    "m/s").lengthAtLeast(3);
  s->addDouble("Target Packing Density", 0.0, "Stop when the packing density in the layer reaches this (particle "
               "envelope volume in the layer over the layer's volume); at most 0.74, the densest packing of equal "
               "spheres; 0: no target, run until at rest.", "-").atLeast(0).atMost(0.74);
  s->addDouble("Layer Thickness", 0.0, "Thickness of the layer above the substrate top that the packing density "
               "refers to; 0: up to the top of the highest particle (the bed height).", "m").atLeast(0);
  s->addDouble("Rest Speed", 1e-3, "At rest: the rms particle speed sqrt(2 E_kin / m) below this, no particle faster "
               "than 10 times it, and every particle touching another, the substrate or a wall, or "
               "closer to one than a quarter of the smallest radius (a rattler caged in the packing).", "m/s").positive();
  s->addDouble("Time Step", "Fixed time step; default Time Step Fraction times the contact time of the two smallest "
               "particles.", "s").positive();
  s->addDouble("Time Step Fraction", 0.05, "Time step over the contact time of the two smallest particles (Hertz: at "
               "the speed of a fall through the box height plus the initial speed).", "-").positive().atMost(0.5);
  s->addInt("Maximum Steps", 2000000, "The DEM stops after this many steps at most.").positive();
  s->addInt("Progress Interval", 20000, "Steps between progress lines on the screen; 0: none.").atLeast(0);
  return s;
}

std::array<double, 3> three(const Teuchos::ParameterList& p, const std::string& name) {
  const auto& a = p.get<Teuchos::Array<double>>(name);
  return {a[0], a[1], a[2]};
}

std::string um(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v * 1e6 << " um";
  return os.str();
}

SizeDistribution readDistribution(const Teuchos::ParameterList& s, const InputContext& ctx) {
  const std::string type = s.get<std::string>("Type");
  const SizeBasis basis = s.get<std::string>("Basis") == "Volume" ? SizeBasis::Volume : SizeBasis::Number;
  const std::vector<std::string> gaussian{"Mean Diameter", "Standard Deviation", "Minimum Diameter", "Maximum Diameter"};
  const std::vector<std::string> lognormal{"Median Diameter", "Geometric Standard Deviation", "Minimum Diameter", "Maximum Diameter"};
  const std::vector<std::string> measured{"File"};
  const std::vector<std::string>& need = type == "Truncated Gaussian" ? gaussian : type == "Log Normal" ? lognormal : measured;
  for (const char* cname : {"Mean Diameter", "Standard Deviation", "Median Diameter", "Geometric Standard Deviation",
                             "Minimum Diameter", "Maximum Diameter", "File"}) {
    const std::string name = cname;
    const bool needed = std::find(need.begin(), need.end(), name) != need.end();
    if (needed && !s.isParameter(name))
      throw InputError(ctx, name, std::string("missing: Type '") + type + "' needs it", "the parameters " + [&] {
        std::string t;
        for (const auto& n : need) t += (t.empty() ? "'" : ", '") + n + "'";
        return t;
      }() + " for Type '" + type + "'");
    if (!needed && s.isParameter(name))
      throw InputError(ctx, name, std::string("is not a parameter of Type '") + type + "'", "for Type '" + type + "': " + [&] {
        std::string t;
        for (const auto& n : need) t += (t.empty() ? "'" : ", '") + n + "'";
        return t;
      }() + ", 'Basis'");
  }
  if (type == "Measured") return SizeDistribution::readCsv(ctx.resolve(s.get<std::string>("File")), basis, ctx, "File");
  const double dMin = s.get<double>("Minimum Diameter"), dMax = s.get<double>("Maximum Diameter");
  if (!(dMin < dMax))
    throw InputError(ctx, "Minimum Diameter", "Minimum Diameter " + numberText(dMin) + " m is not below Maximum Diameter " +
                     numberText(dMax) + " m", "0 < Minimum Diameter < Maximum Diameter (m)");
  if (type == "Truncated Gaussian") {
    const double mean = s.get<double>("Mean Diameter"), sd = s.get<double>("Standard Deviation");
    // The truncation must keep a representable probability (more than 1e-12 of the normal inside [min, max]).
    const double lo = 0.5 * std::erfc(-(dMin - mean) / (sd * std::sqrt(2.0))), hi = 0.5 * std::erfc(-(dMax - mean) / (sd * std::sqrt(2.0)));
    if (!(hi - lo > 1e-12))
      throw InputError(ctx, "Mean Diameter", "[Minimum Diameter, Maximum Diameter] lies more than 7 standard deviations "
                       "from the mean: no diameter can be drawn", "a mean within a few standard deviations of the range (m)");
    return SizeDistribution::truncatedGaussian(mean, sd, dMin, dMax, basis);
  }
  return SizeDistribution::logNormal(s.get<double>("Median Diameter"), s.get<double>("Geometric Standard Deviation"),
                                     dMin, dMax, basis);
}

}  // namespace

std::shared_ptr<const ParameterSchema> generatorSchema() {
  static std::shared_ptr<const ParameterSchema> schema = [] {
    auto s = std::make_shared<ParameterSchema>(
        "A powder bed generated as in the paper's sec. 2: sizes from a distribution, random insertion into the box "
        "without overlap, DEM compaction onto the substrate top (z of Box Lower).");
    s->addInt("Number of Particles", "How many particles to generate.").isRequired().positive();
    s->addInt("Seed", 1, "Seed of the random numbers: the same seed and input give the same bed.").atLeast(0);
    s->addDoubleArray("Box Lower", "Corner {x, y, z} with the smallest coordinates; its z is the substrate top (the "
                      "floor of the bed).", "m").isRequired().lengthAtLeast(3);
    s->addDoubleArray("Box Upper", "Corner {x, y, z} with the largest coordinates. x and y give the bed's final "
                      "lateral extent; z the top of the insertion box, tall enough to insert the particles loosely "
                      "(they may fill at most 0.35 of the box).", "m").isRequired().lengthAtLeast(3);
    s->addString("Sides", "Walls", "The box's four sides: 'Walls' (the particles stay inside) or 'Periodic' (in x "
                 "and y).").oneOf({"Walls", "Periodic"});
    s->addDouble("Material Density", "Mass density of the particles' material (hollow spheres weigh less).", "kg/m^3")
        .isRequired().positive();
    s->addInt("Insertion Attempts", 10000, "Random positions tried per particle before the box counts as too small.").positive();
    s->addSublist("Size Distribution", sizeSchema(), true);
    s->addSublist("Shapes", shapeSchema());
    s->addSublist("Compaction", compactionSchema());
    return std::shared_ptr<const ParameterSchema>(s);
  }();
  return schema;
}

ParticleBed generateBed(const Teuchos::ParameterList& generator, const InputContext& ctx) {
  return generateBed(generator, ctx, nullptr, &std::cout);
}

ParticleBed generateBed(const Teuchos::ParameterList& generatorIn, const InputContext& ctx, GenerationReport* report,
                        std::ostream* progress) {
  Teuchos::ParameterList g(generatorIn);
  generatorSchema()->validate(g, ctx);
  const Teuchos::ParameterList& sizeList = g.sublist("Size Distribution");
  const Teuchos::ParameterList& shapeList = g.sublist("Shapes");
  const Teuchos::ParameterList& dem = g.sublist("Compaction");
  const InputContext sizeCtx = ctx.child("Size Distribution"), shapeCtx = ctx.child("Shapes"), demCtx = ctx.child("Compaction");

  // --- validation beyond single parameters, all before any work ---
  const SizeDistribution dist = readDistribution(sizeList, sizeCtx);
  const auto lo = three(g, "Box Lower"), hi = three(g, "Box Upper");
  for (int k = 0; k < 3; ++k)
    if (!(hi[k] > lo[k]))
      throw InputError(ctx, "Box Upper", "entry " + std::to_string(k) + " (" + numberText(hi[k]) + ") is not larger than "
                       "the same entry of Box Lower (" + numberText(lo[k]) + ")", "Box Upper > Box Lower in x, y and z (m)");
  const double hollowFrac = shapeList.get<double>("Hollow Fraction"), clumpFrac = shapeList.get<double>("Clump Fraction");
  const double satFrac = shapeList.get<double>("Satellite Fraction"), irrFrac = shapeList.get<double>("Irregular Fraction");
  if (hollowFrac + clumpFrac + satFrac + irrFrac > 1 + 1e-12)
    throw InputError(shapeCtx, irrFrac > 0 ? "Irregular Fraction" : satFrac > 0 ? "Satellite Fraction" : "Clump Fraction",
                     "Hollow Fraction + Clump Fraction + Satellite Fraction + Irregular Fraction = " +
                     numberText(hollowFrac + clumpFrac + satFrac + irrFrac) + " is above 1", "fractions (-) summing to at most 1");
  const int satN = shapeList.get<int>("Satellites Per Particle");
  const double satRatio = shapeList.get<double>("Satellite Radius Ratio"), satEmbed = shapeList.get<double>("Satellite Embedding");
  const int irrN = shapeList.get<int>("Irregular Spheres");
  const double irrMin = shapeList.get<double>("Irregular Aspect Ratio Minimum");
  const double irrMax = shapeList.get<double>("Irregular Aspect Ratio Maximum");
  const double irrVar = shapeList.get<double>("Irregular Radius Variation");
  if (irrFrac > 0) {
    if (irrMax < irrMin)
      throw InputError(shapeCtx, "Irregular Aspect Ratio Maximum", numberText(irrMax) + " is below Irregular Aspect Ratio "
                       "Minimum " + numberText(irrMin), "a maximum at least the minimum (-)");
    // Worst case of two neighbours (units d/2): centres (a - 1) 2 / (n - 1) apart along the axis and 2 sqrt(2) v
    // sideways, radii (1 - v) each; they must overlap for the particle to be one body.
    const double along = 2 * (irrMax - 1) / (irrN - 1), worst = std::sqrt(along * along + 8 * irrVar * irrVar);
    if (!(worst < 2 * (1 - irrVar)))
      throw InputError(shapeCtx, "Irregular Aspect Ratio Maximum", "with " + std::to_string(irrN) + " spheres, aspect ratio " +
                       numberText(irrMax) + " and radius variation " + numberText(irrVar) + " the centres of neighbouring spheres "
                       "can be " + numberText(std::round(1000 * worst) / 1000) + " d/2 apart, beyond their smallest radius sum " +
                       numberText(2 * (1 - irrVar)) + " d/2",
                       "a smaller aspect ratio or variation, or more Irregular Spheres: sqrt((2 (a_max - 1)/(n - 1))^2 + "
                       "8 v^2) < 2 (1 - v)");
  }
  const double innerRatio = shapeList.get<double>("Hollow Inner Radius Ratio");
  const double aspect = shapeList.get<double>("Clump Aspect Ratio");
  const int chainN = shapeList.get<int>("Clump Spheres");
  std::vector<std::array<double, 4>> tmpl;
  if (shapeList.isParameter("Clump Template")) {
    const auto& a = shapeList.get<Teuchos::Array<double>>("Clump Template");
    if (a.size() < 8 || a.size() % 4 != 0)
      throw InputError(shapeCtx, "Clump Template", "has " + std::to_string(a.size()) + " entries", "4 entries {x, y, z, r} per sphere, at least 2 spheres (-)");
    for (std::size_t i = 0; i < std::size_t(a.size()); i += 4) {
      if (!(a[i + 3] > 0)) throw InputError(shapeCtx, "Clump Template", "sphere " + std::to_string(i / 4) + " has radius " + numberText(a[i + 3]), "radii > 0 (-)");
      tmpl.push_back({a[i], a[i + 1], a[i + 2], a[i + 3]});
    }
    for (std::size_t i = 0; i < tmpl.size(); ++i) {  // every sphere overlaps another: one rigid body
      bool touches = false;
      for (std::size_t j = 0; j < tmpl.size() && !touches; ++j) {
        if (i == j) continue;
        const double dx = tmpl[i][0] - tmpl[j][0], dy = tmpl[i][1] - tmpl[j][1], dz = tmpl[i][2] - tmpl[j][2];
        touches = std::sqrt(dx * dx + dy * dy + dz * dz) < tmpl[i][3] + tmpl[j][3];
      }
      if (!touches) throw InputError(shapeCtx, "Clump Template", "sphere " + std::to_string(i) + " overlaps no other sphere", "spheres each overlapping another (-)");
    }
  } else if (clumpFrac > 0 && !(aspect < chainN)) {
    throw InputError(shapeCtx, "Clump Aspect Ratio", "a chain of " + std::to_string(chainN) + " spheres with aspect ratio " +
                     numberText(aspect) + " has spheres that do not overlap", "1 < Clump Aspect Ratio < Clump Spheres (-)");
  }
  const bool periodic = g.get<std::string>("Sides") == "Periodic";
  const double density = g.get<double>("Material Density");
  const int n = g.get<int>("Number of Particles");

  // --- sizes and shapes ---
  PowderRandom rng(std::uint64_t(g.get<int>("Seed")));
  std::vector<ParticleShape> shapes;
  shapes.reserve(std::size_t(n));
  double envelope = 0, maxExtent = 0;
  for (int i = 0; i < n; ++i) {
    const double d = dist.sample(rng);
    const double u = rng.uniform();
    if (u < hollowFrac) {
      shapes.push_back(sphereShape(d, innerRatio));
    } else if (u < hollowFrac + clumpFrac) {
      shapes.push_back(tmpl.empty() ? chainClump(d, aspect, chainN) : templateClump(d, tmpl));
    } else if (u < hollowFrac + clumpFrac + satFrac) {
      std::vector<std::array<double, 3>> dirs;  // uniform on the unit sphere (Archimedes: z uniform in [-1, 1])
      for (int k = 0; k < satN; ++k) {
        const double z = 2 * rng.uniform() - 1, phi = 2 * kPi * rng.uniform(), rho = std::sqrt(std::max(0.0, 1 - z * z));
        dirs.push_back({rho * std::cos(phi), rho * std::sin(phi), z});
      }
      shapes.push_back(satelliteClump(d, satRatio, satEmbed, dirs));
    } else if (u < hollowFrac + clumpFrac + satFrac + irrFrac) {
      const double a = irrMin + (irrMax - irrMin) * rng.uniform();
      std::vector<double> f;
      std::vector<std::array<double, 2>> off;
      for (int k = 0; k < irrN; ++k) {
        f.push_back(1 - irrVar * rng.uniform());
        const double oy = irrVar * (2 * rng.uniform() - 1), oz = irrVar * (2 * rng.uniform() - 1);
        off.push_back({oy, oz});
      }
      shapes.push_back(irregularClump(d, a, f, off));
    } else {
      shapes.push_back(sphereShape(d));
    }
    envelope += shapes.back().envelopeVolume;
    maxExtent = std::max(maxExtent, 2 * shapes.back().boundingRadius);
  }
  const double L[3] = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  const double boxVolume = L[0] * L[1] * L[2];
  for (int k = 0; k < 3; ++k) {
    const double need = (periodic && k < 2) ? 2 * maxExtent : maxExtent;
    if (L[k] < need)
      throw InputError(ctx, "Box Upper", std::string("box too small for the particles: its ") + "xyz"[k] + " extent " + um(L[k]) +
                       " is below " + (periodic && k < 2 ? "twice " : "") + "the largest particle's extent " + um(maxExtent),
                       std::string("a box at least ") + um(maxExtent) + " (twice that across periodic sides) in every direction (m)");
  }
  if (envelope > kMaxInsertionFill * boxVolume)
    throw InputError(ctx, "Box Upper", "box too small for the particles: they would fill " + numberText(std::round(1000 * envelope / boxVolume) / 1000) +
                     " of it, more than random insertion can place (" + numberText(kMaxInsertionFill) + ")",
                     "a box with z extent at least " + um(envelope / (kMaxInsertionFill * L[0] * L[1])) + " for these particles (m)");
  const bool compactOn = dem.get<bool>("Enabled");
  const double target = dem.get<double>("Target Packing Density"), layerT = dem.get<double>("Layer Thickness");
  const bool linear = dem.get<std::string>("Contact Model") == "Linear Spring Dashpot";
  if (compactOn && linear && !dem.isParameter("Normal Stiffness"))
    throw InputError(demCtx, "Normal Stiffness", "missing: Contact Model 'Linear Spring Dashpot' needs it", "a value of type double > 0 (N/m)");
  if (compactOn && !linear && dem.isParameter("Normal Stiffness"))
    throw InputError(demCtx, "Normal Stiffness", "is given but Contact Model is 'Hertz', which takes Young's Modulus", "no Normal Stiffness with 'Hertz'");
  if (compactOn && target > 0 && layerT > 0 && envelope < target * L[0] * L[1] * layerT)
    throw InputError(demCtx, "Target Packing Density", "unreachable: the particles' volume " + numberText(envelope) +
                     " m^3 fills only " + numberText(std::round(1e4 * envelope / (L[0] * L[1] * layerT)) / 1e4) +
                     " of the layer of " + um(layerT), "a target below that, a thinner Layer Thickness or more particles");
  if (compactOn && layerT > L[2])
    throw InputError(demCtx, "Layer Thickness", um(layerT) + " is taller than the box (" + um(L[2]) + ")", "at most the box height (m)");

  // --- step 1: random insertion ---
  GenerationReport rep;
  rep.targetDensity = target, rep.layerThickness = layerT;
  const double cpu0 = processCpuSeconds();
  InsertionBox box;
  box.lower = lo, box.upper = hi, box.periodic = periodic;
  const InsertionResult ins = insertRandomly(shapes, box, rng, g.get<int>("Insertion Attempts"));
  rep.insertionAttempts = ins.attempts, rep.obbTests = ins.obbTests, rep.sphereTests = ins.sphereTests;
  rep.insertionCpuSeconds = processCpuSeconds() - cpu0;
  if (ins.failed >= 0) {
    throw InputError(ctx, "Box Upper", "box too small for the particles: a particle of " + um(shapes[std::size_t(ins.failed)].equivalentDiameter()) +
                     " found no free place in " + std::to_string(g.get<int>("Insertion Attempts")) + " random positions (the particles fill " +
                     numberText(std::round(1000 * envelope / boxVolume) / 1000) + " of the box)",
                     "a taller box (Box Upper z) or more Insertion Attempts");
  }

  // --- step 2: DEM ---
  std::vector<Pose> poses = ins.poses;
  DemParameters p;
  p.model = linear ? ContactModel::LinearSpringDashpot : ContactModel::Hertz;
  p.youngsModulus = dem.get<double>("Young's Modulus");
  p.poissonRatio = dem.get<double>("Poisson's Ratio");
  if (linear) p.normalStiffness = dem.get<double>("Normal Stiffness");
  p.restitution = dem.get<double>("Restitution");
  p.friction = dem.get<double>("Friction Coefficient");
  p.density = density;
  p.gravity = three(dem, "Gravity");
  p.backgroundDamping = dem.get<double>("Background Damping");
  p.periodic = periodic;
  p.lower = lo, p.upper = hi;
  CompactionControl cc;
  cc.targetDensity = target;
  cc.layerThickness = layerT;
  cc.restSpeed = dem.get<double>("Rest Speed");
  cc.maxSteps = dem.get<int>("Maximum Steps");
  cc.progressInterval = progress ? dem.get<int>("Progress Interval") : 0;
  for (const ParticleShape& s : shapes) {
    double sum = 0;
    for (const Sphere& sp : s.spheres) sum += 4.0 / 3.0 * kPi * sp.radius * sp.radius * sp.radius;
    for (std::size_t k = 0; k < s.spheres.size(); ++k) cc.sphereWeights.push_back(s.isClump() ? s.envelopeVolume / sum : 1.0);
  }
  if (compactOn) {
    // The time step from the contact of the two lightest particles (smallest sphere radius for R*).
    double mMin = 1e300, rMin = 1e300;
    for (const ParticleShape& s : shapes) {
      mMin = std::min(mMin, density * s.solidVolume);
      for (const Sphere& sp : s.spheres) rMin = std::min(rMin, sp.radius);
    }
    const auto v0 = three(dem, "Initial Velocity");
    const double gNorm = std::sqrt(p.gravity[0] * p.gravity[0] + p.gravity[1] * p.gravity[1] + p.gravity[2] * p.gravity[2]);
    const double vChar = std::max(std::sqrt(2 * gNorm * L[2]) + std::sqrt(v0[0] * v0[0] + v0[1] * v0[1] + v0[2] * v0[2]), 1e-2);
    rep.contactTime = linear ? linearContactTime(0.5 * mMin, p.normalStiffness, p.restitution)
                             : hertzContactTime(0.5 * mMin, 0.5 * rMin, effectiveModulus(p), vChar);
    p.timeStep = dem.isParameter("Time Step") ? dem.get<double>("Time Step") : dem.get<double>("Time Step Fraction") * rep.contactTime;
    rep.timeStep = p.timeStep;
    DemSystem sys(shapes, poses, p);
    sys.setAllVelocities(v0);
    rep.insertedDensity = packingDensity(sys, CompactionControl{0, 0, 0, 0, 0, 1, cc.sphereWeights});
    if (progress)
      *progress << "powder bed: " << n << " particles inserted (" << ins.attempts << " attempts, " << ins.obbTests
                << " OBB tests); DEM " << (linear ? "linear spring-dashpot" : "Hertz") << ", time step " << p.timeStep
                << " s (" << (dem.isParameter("Time Step") ? "given" : "fraction of the contact time ") << rep.contactTime << " s)\n";
    rep.compaction = compact(sys, cc, progress);
    rep.compacted = true;
    poses = sys.poses();
  }

  // --- the bed ---
  ParticleBed bed;
  bed.boxLower = lo, bed.boxUpper = hi, bed.substrateTop = lo[2];
  bed.particles.resize(shapes.size());
  for (std::size_t b = 0; b < shapes.size(); ++b) {
    Particle& part = bed.particles[b];
    part.id = std::int64_t(b);
    part.kind = shapes[b].kind;
    part.orientation = shapes[b].isClump() ? poses[b].orientation : std::array<double, 4>{1, 0, 0, 0};
    for (const Sphere& s : shapes[b].spheres) {
      Sphere w = s;
      const auto r = rotate(poses[b].orientation, s.center);
      for (int k = 0; k < 3; ++k) w.center[k] = poses[b].position[k] + (shapes[b].isClump() ? r[k] : 0.0);
      part.spheres.push_back(w);
    }
  }
  if (!compactOn) rep.insertedDensity = packingDensity(bed, 0.0);
  if (report) *report = rep;
  return bed;
}

}  // namespace hotm::powder
