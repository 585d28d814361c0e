#include "core/Hotm_Format.hpp"
#include "mesh/Hotm_GmshGenerator.hpp"

#include <gmsh.h>

#include <algorithm>
#include <clocale>
#include <cmath>
#include <functional>
#include <mutex>
#include <sstream>

#include "core/Hotm_Error.hpp"
#include "mesh/Hotm_MeshCheck.hpp"
#include "mesh/Hotm_MeshSizeField.hpp"

namespace hotm {
namespace {

std::mutex& gmshMutex() {
  static std::mutex m;
  return m;
}

std::string num(double v) { return formatNumber(v, 6); }

[[noreturn]] void generationFailed(const std::string& what, const std::string& problem) {
  throw Error(ExitCode::Mesh,
              formatFileError("mesh", what, problem,
                              "geometry sizes that Gmsh can mesh: an element size well below the body's size, a "
                              "fillet radius below half the edge"));
}

// Finalises Gmsh however the generation ends, and restores the C locale that Gmsh's initialisation changes.
struct GmshSession {
  std::string locale;
  GmshSession() {
    if (const char* l = std::setlocale(LC_ALL, nullptr)) locale = l;
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::logger::start();  // keeps messages for error reports
  }
  ~GmshSession() {
    try {
      gmsh::logger::stop();
      gmsh::finalize();
    } catch (...) {
      // Finalising cannot report anything useful; the mesh (or the original error) matters.
    }
    if (!locale.empty()) std::setlocale(LC_ALL, locale.c_str());
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

std::string lastGmshError() {
  std::string e;
  try {
    gmsh::logger::getLastError(e);
  } catch (...) {
  }
  return e;
}

// Meshes the model that `build` creates in scaled units (the body is O(1) around the origin) and maps the nodes
// back: x = origin + unit * x_scaled. Returns tets only, with nodes compacted in increasing Gmsh tag order.
// Sizes: a GradedSize (no refinements: uniform maxSize).
TetMesh generate(const std::string& what, const double origin[3], double unit, const GradedSize& sizes,
                 const std::string& region, const std::function<void()>& build) {
  const double elementSize = smallestSize(sizes);
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(origin[k])) generationFailed(what, "non-finite position");
  if (!(unit > 0) || !std::isfinite(unit)) generationFailed(what, "the body's size must be positive and finite");
  if (!(elementSize > 0) || !std::isfinite(elementSize))
    generationFailed(what, "element size " + num(elementSize) + " m must be positive and finite");

  std::lock_guard<std::mutex> lock(gmshMutex());
  std::vector<std::size_t> nodeTags, elementTags, tetNodeTags;
  std::vector<double> coords, parametric;
  try {
    GmshSession session;
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::option::setNumber("Mesh.MaxNumThreads1D", 1);
    gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
    gmsh::option::setNumber("Mesh.MaxNumThreads3D", 1);
    gmsh::option::setNumber("Mesh.RandomSeed", 1);
    gmsh::option::setNumber("Mesh.Algorithm", 6);    // Frontal-Delaunay surfaces
    gmsh::option::setNumber("Mesh.Algorithm3D", 1);  // Delaunay: deterministic in one thread
    gmsh::option::setNumber("Mesh.ElementOrder", 1);
    gmsh::option::setNumber("Mesh.Optimize", 1);
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gmsh::model::add("hotm");
    build();
    gmsh::model::occ::synchronize();
    installGmshSizeField(sizes, origin, unit);
    gmsh::model::mesh::generate(3);
    gmsh::model::mesh::getNodes(nodeTags, coords, parametric, -1, -1, false, false);
    gmsh::model::mesh::getElementsByType(4, elementTags, tetNodeTags, -1);
  } catch (const Error&) {
    throw;
  } catch (const std::string& e) {  // Gmsh 4.8 throws the message as a std::string
    generationFailed(what, "Gmsh failed: " + e);
  } catch (const std::exception& e) {
    generationFailed(what, std::string("Gmsh failed: ") + e.what());
  } catch (...) {
    generationFailed(what, "Gmsh failed: " + lastGmshError());
  }

  if (tetNodeTags.empty()) generationFailed(what, "Gmsh produced no tetrahedra");
  if (coords.size() != 3 * nodeTags.size() || tetNodeTags.size() != 4 * elementTags.size())
    generationFailed(what, "Gmsh returned inconsistent node or element arrays");

  // Gmsh tags are dense (1..N): a direct table maps tag -> position; keep used nodes in tag order.
  const std::size_t maxTag = *std::max_element(nodeTags.begin(), nodeTags.end());
  std::vector<std::int64_t> position(maxTag + 1, -1), newIndex(maxTag + 1, -1);
  for (std::size_t i = 0; i < nodeTags.size(); ++i) position[nodeTags[i]] = std::int64_t(i);
  for (std::size_t tag : tetNodeTags) {
    if (tag > maxTag || position[tag] < 0) generationFailed(what, "Gmsh returned a tetrahedron with an unknown node");
    newIndex[tag] = 0;
  }
  TetMesh mesh;
  std::int64_t next = 0;
  for (std::size_t tag = 0; tag <= maxTag; ++tag) {
    if (newIndex[tag] < 0) continue;
    newIndex[tag] = next++;
    const double* x = coords.data() + 3 * position[tag];
    for (int k = 0; k < 3; ++k) mesh.coords.push_back(origin[k] + unit * x[k]);
  }
  mesh.tets.reserve(tetNodeTags.size());
  for (std::size_t tag : tetNodeTags) mesh.tets.push_back(newIndex[tag]);
  mesh.tetRegion.assign(elementTags.size(), 0);
  mesh.regionNames = {region};
  checkTetMesh(mesh, what);
  return mesh;
}

GradedSize uniform(double elementSize) {
  GradedSize s;
  s.maxSize = elementSize;
  return s;
}

}  // namespace

TetMesh generateBox(const double lo[3], const double hi[3], double elementSize, const std::string& region) {
  return generateBox(lo, hi, uniform(elementSize), region);
}

TetMesh generateBox(const double lo[3], const double hi[3], const GradedSize& sizes, const std::string& region) {
  const std::string what = "Gmsh-generated box for region " + region;
  double d[3];
  for (int k = 0; k < 3; ++k) {
    d[k] = hi[k] - lo[k];
    if (!(d[k] > 0) || !std::isfinite(d[k]))
      generationFailed(what, "upper corner must exceed lower corner in every direction (direction " +
                                 std::to_string(k) + ": " + num(lo[k]) + " .. " + num(hi[k]) + " m)");
  }
  if (!(sizes.maxSize > 0) || !std::isfinite(sizes.maxSize))
    generationFailed(what, "maximum element size " + num(sizes.maxSize) + " m must be positive and finite");
  for (const auto& r : sizes.refinements)
    if (!(r.growthRate > 1) || !(r.fineSize > 0) || !(r.fineSize <= sizes.maxSize) || !(r.fineDistance >= 0))
      generationFailed(what, "a size refinement needs 0 < fine size <= maximum size, growth rate > 1, fine distance >= 0");
  const double unit = std::max({d[0], d[1], d[2]});
  return generate(what, lo, unit, sizes, region,
                  [&] { gmsh::model::occ::addBox(0, 0, 0, d[0] / unit, d[1] / unit, d[2] / unit); });
}

TetMesh generateParticle(const std::vector<powder::Sphere>& spheres, const std::vector<ParticleCut>& cuts,
                         double elementSize, const std::string& region, const std::string& what, ParticleVolumes* volumes) {
  if (spheres.empty()) generationFailed(what, "a particle needs at least one sphere");
  double unit = 0;
  for (const auto& sp : spheres) {
    if (!(sp.radius > 0) || !(sp.innerRadius >= 0) || !(sp.innerRadius < sp.radius))
      generationFailed(what, "sphere radius " + num(sp.radius) + " m and void radius " + num(sp.innerRadius) +
                                 " m: need 0 <= void radius < radius");
    unit = std::max(unit, sp.radius);
  }
  const double* origin = spheres[0].center.data();
  auto scaled = [&](const std::array<double, 3>& x, int k) { return (x[k] - origin[k]) / unit; };
  double volume = 0, nominal = 0;
  TetMesh mesh = generate(what, origin, unit, uniform(elementSize), region, [&] {
    namespace occ = gmsh::model::occ;
    gmsh::vectorpair body, tools, out;
    std::vector<gmsh::vectorpair> outMap;
    for (const auto& sp : spheres)
      body.push_back({3, occ::addSphere(scaled(sp.center, 0), scaled(sp.center, 1), scaled(sp.center, 2), sp.radius / unit)});
    if (body.size() > 1) {
      const gmsh::vectorpair first{body[0]}, rest(body.begin() + 1, body.end());
      occ::fuse(first, rest, out, outMap);
      if (out.size() != 1)
        generationFailed(what, "the clump's " + std::to_string(spheres.size()) + " spheres do not form one body (their union has " +
                                   std::to_string(out.size()) + " parts): each sphere must overlap another");
      body = out;
    }
    auto volumeOf = [&](const gmsh::vectorpair& b) {
      occ::synchronize();
      double m = 0;
      occ::getMass(3, b[0].second, m);
      return m * unit * unit * unit;
    };
    for (const auto& sp : spheres)
      if (sp.innerRadius > 0)
        tools.push_back({3, occ::addSphere(scaled(sp.center, 0), scaled(sp.center, 1), scaled(sp.center, 2), sp.innerRadius / unit)});
    if (!tools.empty()) {
      occ::cut(body, tools, out, outMap, -1, true, true);
      if (out.size() != 1) generationFailed(what, "subtracting the voids left " + std::to_string(out.size()) + " parts");
      body = out;
    }
    nominal = volumeOf(body);
    tools.clear();
    for (const auto& c : cuts) {
      const double len = c.length / unit;
      tools.push_back({3, occ::addCylinder(scaled(c.point, 0), scaled(c.point, 1), scaled(c.point, 2), c.normal[0] * len,
                                           c.normal[1] * len, c.normal[2] * len, c.radius / unit)});
    }
    if (!tools.empty()) {
      occ::cut(body, tools, out, outMap, -1, true, true);
      if (out.size() != 1)
        generationFailed(what, "the contact cuts left " + std::to_string(out.size()) + " parts: a cut splits the particle");
      body = out;
    }
    volume = volumeOf(body);
  });
  if (volumes) *volumes = {nominal, volume};
  return mesh;
}

TetMesh generateSphere(const double center[3], double radius, double elementSize, const std::string& region) {
  const std::string what = "Gmsh-generated sphere for region " + region;
  if (!(radius > 0) || !std::isfinite(radius)) generationFailed(what, "radius " + num(radius) + " m must be positive");
  return generate(what, center, radius, uniform(elementSize), region, [] { gmsh::model::occ::addSphere(0, 0, 0, 1); });
}

TetMesh generateFilletedCube(const double center[3], double edge, double filletRadius, double elementSize,
                             const std::string& region) {
  const std::string what = "Gmsh-generated filleted cube for region " + region;
  if (!(edge > 0) || !std::isfinite(edge)) generationFailed(what, "edge length " + num(edge) + " m must be positive");
  if (!(filletRadius >= 0) || !(filletRadius < 0.5 * edge))
    generationFailed(what, "fillet radius " + num(filletRadius) + " m must be in [0, edge/2) = [0, " + num(0.5 * edge) + ")");
  const double r = filletRadius / edge;
  return generate(what, center, edge, uniform(elementSize), region, [r] {
    const int box = gmsh::model::occ::addBox(-0.5, -0.5, -0.5, 1, 1, 1);
    if (r == 0) return;
    gmsh::vectorpair curves, out;
    gmsh::model::occ::getEntities(curves, 1);
    std::vector<int> curveTags;
    for (const auto& c : curves) curveTags.push_back(c.second);
    gmsh::model::occ::fillet({box}, curveTags, {r}, out, true);
  });
}

std::array<double, 3> threeVector(const std::vector<double>& value, const InputContext& ctx,
                                  const std::string& parameter) {
  if (value.size() != 3)
    throw InputError(ctx, parameter, "has " + std::to_string(value.size()) + " entries",
                     "exactly 3 entries (x, y, z) in m, e.g. {0, 0, 1e-3}");
  return {value[0], value[1], value[2]};
}

void checkElementCount(double volume, double elementSize, const InputContext& ctx) {
  const double n = estimatedTetCount(volume, elementSize);
  if (n > kMaxGeneratedTets)
    throw InputError(ctx, "Element Size",
                     "element size " + num(elementSize) + " m would create about " + num(n) +
                         " tetrahedra for a body of volume " + num(volume) + " m^3 (limit " + num(kMaxGeneratedTets) + ")",
                     "an element size of at least " + num(std::cbrt(6.0 * volume / kMaxGeneratedTets)) +
                         " m for this body; for larger meshes generate a mesh file with gmsh and use Type 'Gmsh File'");
}

double filletedCubeVolume(double edge, double filletRadius) {
  const double r = filletRadius, b = edge - 2 * r;
  return b * b * b + 6 * b * b * r + 3 * M_PI * b * r * r + 4.0 / 3.0 * M_PI * r * r * r;
}

double filletRadiusForVolume(double edge, double volume) {
  // V(r) falls monotonically from a^3 (r = 0) to the inscribed ball (r = a/2): bisection is exact to rounding.
  double lo = 0, hi = 0.5 * edge;
  if (!(volume <= filletedCubeVolume(edge, lo)) || !(volume >= filletedCubeVolume(edge, hi)))
    throw Error(ExitCode::Input, "fillet radius for volume " + num(volume) + " m^3: outside the range of a cube of edge " +
                                     num(edge) + " m (" + num(filletedCubeVolume(edge, hi)) + " .. " +
                                     num(filletedCubeVolume(edge, lo)) + ")");
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (filletedCubeVolume(edge, mid) > volume ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace hotm
