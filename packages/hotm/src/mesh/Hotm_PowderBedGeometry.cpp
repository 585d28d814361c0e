// Geometry Type "Powder Bed": a bed of powder particles on a substrate block, meshed by Gmsh so that every particle
// is a body of its own (its own Gmsh model: no node shared with a neighbour) and the substrate a graded box below.
//
// The particles come from "Particles File" (the CSV of powder/Hotm_ParticleBed.hpp) or from a "Generator" sublist,
// handed to the bed generator hotm::powder::generateBed (validated by its own schema at input time; the bed is
// generated, compacted and reported in the run log when the mesh is built).
#include <Teuchos_Array.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "core/Hotm_Format.hpp"
#include "mesh/Hotm_ContactCuts.hpp"
#include "mesh/Hotm_GeometrySource.hpp"
#include "mesh/Hotm_GmshGenerator.hpp"
#include "powder/Hotm_BedGenerator.hpp"
#include "mesh/Hotm_MeshQuality.hpp"
#include "mesh/Hotm_MeshSizeField.hpp"
#include "mesh/Hotm_MeshTopology.hpp"
#include "powder/Hotm_PackingDensity.hpp"
#include "powder/Hotm_ParticleCsv.hpp"

namespace hotm {
namespace {

std::string num(double v, int precision = 6) { return formatNumber(v, precision); }

std::shared_ptr<const ParameterSchema> substrateSchema() {
  auto s = std::make_shared<ParameterSchema>(
      "The substrate block below the bed: an axis-aligned box whose top (Upper Corner z) is the floor the particles "
      "rest on, meshed with sizes graded from 'Top Element Size' at its top to at most 'Bottom Element Size' (a "
      "graded Box with a refinement of its z+ face).");
  s->addDoubleArray("Lower Corner", "Corner with the smallest x, y and z: {x, y, z}.", "m").isRequired().lengthAtLeast(3);
  s->addDoubleArray("Upper Corner", "Corner with the largest x, y and z: {x, y, z}; its z is the substrate top.", "m")
      .isRequired()
      .lengthAtLeast(3);
  s->addString("Region Name", "Substrate", "Region of the substrate's tetrahedra (mapped to a material in \"Regions\"); "
               "must differ from the bed's sublist name, the particles' region.").nonEmpty();
  s->addDouble("Top Element Size", "Element size at the substrate top. Default: the smallest particle element size.", "m")
      .positive();
  s->addDouble("Bottom Element Size", "Largest element size, reached away from the top (at the bottom if the block is "
               "deep enough); above Top Element Size.", "m").isRequired().positive();
  s->addDouble("Growth Rate", 1.3, "Size ratio of neighbouring elements from the top downwards (> 1).", "-").greaterThan(1.0);
  s->addDouble("Fine Depth", 0.0, "Depth below the top over which the size stays Top Element Size.", "m").nonNegative();
  return s;
}

class PowderBedGeometry : public GeometrySource {
 public:
  static ParameterSchema schema() {
    ParameterSchema s(
        "A powder bed on a substrate block. Every particle (a sphere, a multisphere clump fused into one body, or a "
        "hollow sphere with its void) is meshed on its own, so that it is a body of its own; all particles form the "
        "region named after this sublist, the substrate the region 'Region Name' of \"Substrate\". Particles that "
        "touch or overlap a neighbour or the substrate lose flat caps so that 'Contact Gap' separates them "
        "(docs/powder_bed_meshing.md). The run log prints the tetrahedra, nodes, worst quality and volumes.");
    s.addString("Particles File", "The particle list (or a 'Generator' sublist instead), a "
                "CSV file 'id,sphere,x_m,y_m,z_m,radius_m,inner_radius_m,qw,qx,qy,qz' (one row per sphere, SI units; "
                "powder/Hotm_ParticleBed.hpp); a relative path is relative to the directory of the XML input file.")
        .nonEmpty();
    s.addPassThroughSublist("Generator", "The bed generator (docs/powder_bed.md; its parameters are those of "
                            "hotm-powder's \"Generator\" list): the particles are drawn, inserted and compacted by DEM "
                            "instead of read from 'Particles File'. Its Box Lower z must be the substrate's top.");
    s.addDouble("Relative Element Size", 0.1, "Element size of a particle over the diameter of its largest sphere, "
                "but at most the larger of this times and a quarter of its smallest sphere's diameter (a satellite "
                "keeps four elements across), and at most a hollow sphere's wall thickness.", "-").positive().atMost(1.0);
    s.addDouble("Contact Gap", "Distance kept between the surfaces of neighbouring particles and between a particle and "
                "the substrate top where they touch or overlap. Default: 1% of the smallest sphere radius.", "m")
        .positive();
    s.addDouble("Maximum Overlap", 0.05, "Largest overlap of two particles (or a particle and the substrate) accepted, as "
                "a fraction of the smaller radius; more is an input error.", "-").nonNegative().atMost(0.5);
    s.addSublist("Substrate", substrateSchema(), true);
    return s;
  }

  PowderBedGeometry(const Teuchos::ParameterList& p, const InputContext& ctx)
      : hasGenerator_(p.isSublist("Generator")),
        relativeSize_(p.get<double>("Relative Element Size")),
        maxOverlap_(p.get<double>("Maximum Overlap")) {
    // The bed comes from exactly one of "Particles File" and "Generator" (validated here by its own schema, so a
    // bad generator input is refused before anything is written; the bed itself is generated when the mesh is
    // built, on rank 0).
    if (hasGenerator_ == p.isParameter("Particles File"))
      throw InputError(ctx, hasGenerator_ ? "Particles File" : "Generator",
                       hasGenerator_ ? "given together with a \"Generator\" sublist" : "missing: the bed needs its particles",
                       "exactly one of 'Particles File' (the path of a particle CSV file) and a \"Generator\" sublist");
    if (hasGenerator_) {
      generator_ = p.sublist("Generator");
      powder::generatorSchema()->validate(generator_, ctx.child("Generator"));
    } else {
      particlesFile_ = ctx.resolve(p.get<std::string>("Particles File"));
    }
    if (p.isParameter("Contact Gap")) gap_ = p.get<double>("Contact Gap");
    const Teuchos::ParameterList& sub = p.sublist("Substrate");
    lower_ = sub.get<Teuchos::Array<double>>("Lower Corner").toVector();
    upper_ = sub.get<Teuchos::Array<double>>("Upper Corner").toVector();
    substrateRegion_ = sub.get<std::string>("Region Name");
    if (sub.isParameter("Top Element Size")) topSize_ = sub.get<double>("Top Element Size");
    bottomSize_ = sub.get<double>("Bottom Element Size");
    growth_ = sub.get<double>("Growth Rate");
    fineDepth_ = sub.get<double>("Fine Depth");
    if (hasGenerator_) {
      const auto& lo = generator_.get<Teuchos::Array<double>>("Box Lower");
      if (lo.size() < 3 || std::abs(lo[2] - upper_[2]) > 1e-9 * std::abs(upper_[2]) + 1e-15)
        throw InputError(ctx.child("Generator"), "Box Lower",
                         "its z (" + (lo.size() >= 3 ? num(lo[2]) : std::string("missing")) +
                             " m), the floor the particles settle on, is not the substrate's top (Upper Corner z = " +
                             num(upper_[2]) + " m)",
                         "Box Lower z equal to the Substrate's Upper Corner z");
    }
  }

  TetMesh build(const std::string& regionName, const InputContext& ctx) const override {
    const InputContext subCtx = ctx.child("Substrate");
    if (substrateRegion_ == regionName)
      throw InputError(subCtx, "Region Name", "is '" + regionName + "', the particles' region (this sublist's name)",
                       "a different name for the substrate's region");
    const auto lo = threeVector(lower_, subCtx, "Lower Corner");
    const auto hi = threeVector(upper_, subCtx, "Upper Corner");
    for (int k = 0; k < 3; ++k)
      if (!(hi[k] > lo[k]))
        throw InputError(subCtx, "Upper Corner",
                         "entry " + std::to_string(k) + " (" + num(hi[k]) + ") is not larger than the same entry of "
                         "Lower Corner (" + num(lo[k]) + ")", "Upper Corner > Lower Corner in x, y and z (m)");

    powder::ParticleBed bed = readBed(ctx);

    // Element sizes: relative to each particle's largest sphere, but fine enough for four elements across the
    // diameter of its smallest (a satellite's) and for a hollow sphere's wall.
    double smallestRadius = 1e300, smallestSize = 1e300, estimate = 0;
    std::vector<double> sizes(bed.particles.size());
    long clumps = 0, hollow = 0;
    for (std::size_t i = 0; i < bed.particles.size(); ++i) {
      const auto& part = bed.particles[i];
      double rMin = 1e300, rMax = 0, h = 1e300, v = 0;
      bool isHollow = false;
      for (const auto& sp : part.spheres) {
        rMin = std::min(rMin, sp.radius), rMax = std::max(rMax, sp.radius);
        if (sp.innerRadius > 0) h = std::min(h, sp.radius - sp.innerRadius), isHollow = true;
        v += 4.0 / 3.0 * M_PI * (std::pow(sp.radius, 3) - std::pow(sp.innerRadius, 3));
      }
      // Equal spheres: Relative Element Size times their diameter, as before; a satellite of radius 0.3 R gets
      // 0.15 R instead of 0.06 R at the default 0.1 (15 times fewer tets in that particle).
      sizes[i] = std::min(h, std::min(relativeSize_ * 2 * rMax, std::max(relativeSize_ * 2 * rMin, 0.5 * rMin)));
      smallestRadius = std::min(smallestRadius, rMin);
      smallestSize = std::min(smallestSize, sizes[i]);
      estimate += estimatedTetCount(v, sizes[i]);
      clumps += part.spheres.size() > 1;
      hollow += isHollow;
    }
    const double gap = gap_ > 0 ? gap_ : 0.01 * smallestRadius;

    GradedSize graded;
    graded.maxSize = bottomSize_;
    SizeRefinement top;
    top.kind = SizeRefinement::Kind::Plane;
    top.point = {lo[0], lo[1], hi[2]};
    top.direction = {0, 0, 1};
    top.fineSize = topSize_ > 0 ? topSize_ : smallestSize;
    top.fineDistance = fineDepth_;
    top.growthRate = growth_;
    if (!(top.fineSize < bottomSize_))
      throw InputError(subCtx, topSize_ > 0 ? "Top Element Size" : "Bottom Element Size",
                       "the top element size " + num(top.fineSize) + " m" +
                           (topSize_ > 0 ? "" : " (the smallest particle element size, the default)") +
                           " is not below the Bottom Element Size " + num(bottomSize_) + " m",
                       "Top Element Size < Bottom Element Size (m): fine at the top, coarse below");
    graded.refinements.push_back(top);
    estimate += estimatedTetCount(graded, lo.data(), hi.data());
    if (estimate > kMaxGeneratedTets)
      throw InputError(ctx, "Relative Element Size",
                       "the bed would be meshed with about " + num(estimate) + " tetrahedra (limit " +
                           num(kMaxGeneratedTets) + ")",
                       "a larger Relative Element Size or substrate sizes, or fewer particles");

    ContactSettings cs;
    cs.gap = gap;
    cs.maxOverlap = maxOverlap_;
    cs.substrate = true;
    cs.substrateTop = hi[2];
    cs.substrateLower = {lo[0], lo[1]};
    cs.substrateUpper = {hi[0], hi[1]};
    ContactCuts cuts;
    try {
      cuts = findContactCuts(bed, cs);
    } catch (const ContactError& e) {
      throw InputError(ctx, "Particles File", "'" + particlesFile_ + "': " + e.problem, e.allowed);
    }

    TetMesh substrate = generateBox(lo.data(), hi.data(), graded, substrateRegion_);
    const double substrateVolume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
    TetMesh particles;
    double nominal = 0, cutVolume = 0;
    for (std::size_t i = 0; i < bed.particles.size(); ++i) {
      ParticleVolumes v;
      particles.append(generateParticle(bed.particles[i].spheres, cuts.cuts[i], sizes[i], regionName,
                                        "particle " + std::to_string(bed.particles[i].id) + " of '" + particlesFile_ + "'", &v));
      nominal += v.nominal;
      cutVolume += v.cut;
    }
    const double particleMeshVolume = totalVolume(particles), substrateMeshVolume = totalVolume(substrate);
    const MeshQualityStats qp = meshQuality(particles);
    const std::string substrateLine = meshSummary(substrate, meshQuality(substrate));

    TetMesh mesh = std::move(substrate);
    mesh.append(particles);
    // Each particle was meshed alone, so this holds unless Gmsh split one: then that particle is two bodies.
    const int bodies = findConnectedBodies(mesh).count;
    if (bodies != int(bed.particles.size()) + 1)
      throw Error(ExitCode::Mesh, formatFileError("mesh", "Powder Bed '" + regionName + "'",
                                                  "the mesh has " + std::to_string(bodies) + " bodies, not " +
                                                      std::to_string(bed.particles.size() + 1) + " (particles + substrate)",
                                                  "one connected mesh per particle"));
    const MeshQualityStats q = meshQuality(mesh);
    auto pct = [](double a, double b) { return num(100.0 * (a - b) / b, 3) + "%"; };
    long satellites = 0, irregular = 0;
    for (const auto& part : bed.particles)
      satellites += part.kind == powder::ParticleKind::Satellite, irregular += part.kind == powder::ParticleKind::Irregular;
    mesh.report.push_back("Powder Bed: " + std::to_string(bed.particles.size()) + " particles (" + std::to_string(clumps) +
                          " clumps, " + std::to_string(hollow) + " hollow) " +
                          (hasGenerator_ ? std::string("generated") : "from '" + particlesFile_ + "'") + "; " +
                          std::to_string(bed.particles.size() + 1) + " bodies expected (particles + substrate)" +
                          (satellites + irregular > 0 ? "; of the clumps " + std::to_string(satellites) + " satellite, " +
                                                            std::to_string(irregular) + " irregular" : std::string()));
    if (hasGenerator_) mesh.report.push_back("  " + generatedLine_);
    mesh.report.push_back("  contact gap " + num(gap) + " m: " + std::to_string(cuts.pairCuts) + " sphere pairs and " +
                          std::to_string(cuts.substrateCuts) + " substrate contacts cut; the caps remove " +
                          num(100.0 * (nominal - cutVolume) / nominal, 3) + "% of the particles' volume (" +
                          num(nominal - cutVolume) + " m^3)");
    mesh.report.push_back("  particles: element size " + num(smallestSize) + ".." +
                          num(*std::max_element(sizes.begin(), sizes.end())) + " m; " + meshSummary(particles, qp));
    mesh.report.push_back("  substrate: element size " + num(top.fineSize) + " m at the top .. " + num(bottomSize_) +
                          " m, growth " + num(growth_) + "; " + substrateLine);
    mesh.report.push_back("  volume: particles' mesh " + num(particleMeshVolume) + " m^3 against " + num(nominal) +
                          " m^3 as listed (" + pct(particleMeshVolume, nominal) + "; " + pct(particleMeshVolume, cutVolume) +
                          " against the cut particles); substrate " + pct(substrateMeshVolume, substrateVolume) +
                          "; all " + pct(particleMeshVolume + substrateMeshVolume, nominal + substrateVolume));
    mesh.report.push_back("  all: " + meshSummary(mesh, q));
    return mesh;
  }

 private:
  powder::ParticleBed readBed(const InputContext& ctx) const {
    if (hasGenerator_) {
      powder::GenerationReport rep;
      powder::ParticleBed bed = powder::generateBed(generator_, ctx.child("Generator"), &rep, &std::cout);
      const auto& c = rep.compaction;
      double height = 0;
      const double bedTop = powder::packingDensity(bed, 0.0, &height);
      generatedLine_ = "generator: " + (rep.compacted ? "DEM " + std::string(powder::stopReasonText(c.reason)) + " after " +
                                            std::to_string(c.steps) + " steps of " + num(rep.timeStep) + " s (" +
                                            num(c.cpuSeconds, 3) + " core-s)" : std::string("no DEM")) +
                       "; packing density " + num(bedTop, 4) + " up to the bed top (" + num(height) + " m)" +
                       (rep.layerThickness > 0 ? ", " + num(powder::packingDensity(bed, rep.layerThickness), 4) +
                                                     " in the layer of " + num(rep.layerThickness) + " m" : std::string());
      return bed;
    }
    try {
      return powder::readParticleCsv(particlesFile_);
    } catch (const powder::ParticleCsvError& e) {
      throw InputError(ctx, "Particles File", "'" + e.file + "' " + e.where(), e.allowed);
    }
  }

  bool hasGenerator_;
  mutable std::string generatedLine_;  // what the generator did, for the run log
  Teuchos::ParameterList generator_;  // validated copy of the "Generator" sublist
  std::string particlesFile_;
  double relativeSize_, maxOverlap_, gap_ = 0;
  std::vector<double> lower_, upper_;
  std::string substrateRegion_;
  double topSize_ = 0, bottomSize_ = 0, growth_ = 1.3, fineDepth_ = 0;
};

}  // namespace
}  // namespace hotm

HOTM_REGISTER(hotm::GeometrySource, hotm::PowderBedGeometry, "Powder Bed")
