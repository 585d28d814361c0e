#pragma once
// Simple bodies meshed with tetrahedra through the Gmsh API (OpenCASCADE kernel).
//
// Gmsh keeps global state, so each call initialises Gmsh, builds one model, meshes it and finalises Gmsh again;
// calls are serialised by a mutex and must not overlap with other uses of the Gmsh API in the process. Meshing is
// reproducible: one thread, the Delaunay 3D algorithm, a fixed random seed, and the geometry built in units of
// its own size around the origin (so the mesh does not depend on where the body is placed). Sizes are uniform
// (Mesh.MeshSizeMin = Mesh.MeshSizeMax = elementSize) unless a GradedSize is given (Hotm_MeshSizeField.hpp).
// All lengths in m. Failures throw Error(ExitCode::Mesh).
#include <array>
#include <string>
#include <vector>

#include "core/Hotm_Error.hpp"
#include "mesh/Hotm_MeshSizeField.hpp"
#include "mesh/Hotm_TetMesh.hpp"
#include "powder/Hotm_ParticleBed.hpp"

namespace hotm {

// Generated bodies larger than this are refused by the geometry plugins (estimate: 6 V / h^3 tets).
constexpr double kMaxGeneratedTets = 5e6;
inline double estimatedTetCount(double volume, double elementSize) {
  return 6.0 * volume / (elementSize * elementSize * elementSize);
}

// Checks shared by the geometry plugins' build(); both throw InputError naming the parameter.
// A point or vector parameter (m) must have exactly 3 entries.
std::array<double, 3> threeVector(const std::vector<double>& value, const InputContext& ctx, const std::string& parameter);
// A body of `volume` (m^3) meshed with `elementSize` (m) must stay below kMaxGeneratedTets ("Element Size").
void checkElementCount(double volume, double elementSize, const InputContext& ctx);

// Axis-aligned box [lo, hi], uniform or graded sizes.
TetMesh generateBox(const double lo[3], const double hi[3], double elementSize, const std::string& region);
TetMesh generateBox(const double lo[3], const double hi[3], const GradedSize& sizes, const std::string& region);

// A cut removed from a particle: the cylinder of `radius` from the plane through `point` (normal `normal`, a unit
// vector pointing away from the particle's inside) over `length` along the normal.
struct ParticleCut {
  std::array<double, 3> point{}, normal{};
  double radius = 0, length = 0;  // m
};

// One powder particle as one body: the union of its spheres (a multisphere clump is fused by OpenCASCADE) minus
// their voids minus the cuts; uniform elementSize. `volumes` (if given) receives OpenCASCADE's volumes of the body
// before and after the cuts (the cut body's is the one the tets approximate). `what` names the particle in errors.
struct ParticleVolumes {
  double nominal = 0, cut = 0;  // m^3
};
TetMesh generateParticle(const std::vector<powder::Sphere>& spheres, const std::vector<ParticleCut>& cuts,
                         double elementSize, const std::string& region, const std::string& what, ParticleVolumes* volumes);

// Ball; its boundary nodes lie on the sphere.
TetMesh generateSphere(const double center[3], double radius, double elementSize, const std::string& region);

// Cube of edge `edge` centred at `center` with all 12 edges rounded with radius filletRadius (0 <= r < edge/2;
// 0 gives a sharp cube). The corners become sphere octants: the body is a cube of edge b = edge - 2r dilated by
// a ball of radius r, whose volume is filletedCubeVolume().
TetMesh generateFilletedCube(const double center[3], double edge, double filletRadius, double elementSize,
                             const std::string& region);

// Volume of the rounded cube: V = b^3 + 6 b^2 r + 3 pi b r^2 + 4/3 pi r^3 with b = a - 2r (m^3).
double filletedCubeVolume(double edge, double filletRadius);

// The fillet radius r in [0, edge/2] with filletedCubeVolume(edge, r) = volume (V decreases monotonically in r).
double filletRadiusForVolume(double edge, double volume);

// The paper's powder-particle test body (sec. 4.1): a 1 mm cube whose filleted volume is 0.984 mm^3. Solving
// filletedCubeVolume(a, r) = 0.984 a^3, i.e. the cubic (16 - 14 pi/3) x^3 - (12 - 3 pi) x^2 + 0.016 = 0 for x = r/a
// on [0, 1/2], gives x = 0.0805271269280760 (r = 0.0805271 mm for a = 1 mm; the paper's "about 0.08 mm" would give
// 0.984204 mm^3).
constexpr double kPaperFilletedCubeVolumeFraction = 0.984;
constexpr double kPaperFilletRadiusOverEdge = 0.0805271269280760;

}  // namespace hotm
