#pragma once
// The shape of one particle in its body frame: a sphere, a hollow sphere, or a multisphere clump (overlapping
// spheres, from an aspect ratio or an explicit template), with its mass properties per unit density. The body
// frame has its origin at the centre of mass and its axes along the principal axes of inertia.
#include <array>
#include <vector>

#include "powder/Hotm_ParticleBed.hpp"

namespace hotm::powder {

struct ParticleShape {
  std::vector<Sphere> spheres;          // body frame (centre relative to the centre of mass)
  double envelopeVolume = 0;            // m^3, the volume inside the outer surface (voids of hollow spheres included)
  double solidVolume = 0;               // m^3, the material's volume (mass / density)
  std::array<double, 3> inertia{};      // m^5, principal moments per unit density (kg m^2 / (kg/m^3))
  double boundingRadius = 0;            // m, of the sphere around the origin holding every sphere
  std::array<double, 3> obbCenter{};    // m, body frame: the oriented bounding box (axes = body axes)
  std::array<double, 3> obbHalf{};      // m, its half extents
  ParticleKind kind = ParticleKind::Sphere;
  bool isClump() const { return spheres.size() > 1; }
  // Diameter of the sphere of the same envelope volume (m).
  double equivalentDiameter() const;
};

// A solid sphere of diameter d, or a hollow one with void radius innerRatio * d/2 (0 < innerRatio < 1).
ParticleShape sphereShape(double d, double innerRatio = 0.0);
// A chain of n equal spheres of diameter d along the body x axis, overall length aspect * d (1 < aspect < n).
ParticleShape chainClump(double d, double aspect, int n);
// The template spheres {x, y, z, r} in units of d/2, scaled by d/2 (the template's own origin and axes are
// replaced by its centre of mass and principal axes).
ParticleShape templateClump(double d, const std::vector<std::array<double, 4>>& unitSpheres);

// A satellite particle: a host sphere of diameter d with small spheres fused onto it, each of radius
// radiusRatio * d/2 and sunk into the host by embedding times its own diameter (0 < embedding < 1), its centre at
// distance d/2 + r (1 - 2 embedding) along its unit direction.
ParticleShape satelliteClump(double d, double radiusRatio, double embedding,
                             const std::vector<std::array<double, 3>>& directions);
// An irregular (elongated) particle: n spheres along the body x axis whose centres span (aspect - 1) d, each with
// its radius factor f_i (radius f_i d/2) and lateral offset (y, z) in units of d/2.
ParticleShape irregularClump(double d, double aspect, const std::vector<double>& radiusFactors,
                             const std::vector<std::array<double, 2>>& lateralOffsets);

// Rotates a body-frame vector by the unit quaternion q = (w, x, y, z).
std::array<double, 3> rotate(const std::array<double, 4>& q, const std::array<double, 3>& v);

}  // namespace hotm::powder
