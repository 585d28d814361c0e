#pragma once
// A powder bed as the generator hands it to the mesher: every particle a rigid set of spheres in the world frame.
// The CSV form (one row per sphere, SI units; spheres of one clump share the id, the orientation is the clump's):
//   id,sphere,x_m,y_m,z_m,radius_m,inner_radius_m,qw,qx,qy,qz
// inner_radius_m > 0 marks a hollow sphere (its void); 0 otherwise.
#include <array>
#include <cstdint>
#include <vector>

namespace hotm::powder {

struct Sphere {
  std::array<double, 3> center{};  // m, world frame
  double radius = 0.0;             // m
  double innerRadius = 0.0;        // m, the void of a hollow sphere (0: solid)
};

// What the generator made a particle as (a particle file does not say: its particles are Sphere, Hollow or Clump
// by their spheres). Satellites and irregular particles are the "defective" clumps of docs/powder_bed.md.
enum class ParticleKind : int { Sphere = 0, Hollow = 1, Clump = 2, Satellite = 3, Irregular = 4 };
const char* particleKindName(ParticleKind k);

struct Particle {
  std::int64_t id = 0;
  ParticleKind kind = ParticleKind::Sphere;
  std::vector<Sphere> spheres;                          // one for a sphere, two or more for a multisphere clump
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};  // unit quaternion (w, x, y, z) of the clump's body frame
};

struct ParticleBed {
  std::vector<Particle> particles;
  std::array<double, 3> boxLower{}, boxUpper{};  // m, the lateral extent and height the bed was generated in
  double substrateTop = 0.0;                     // m, z of the floor the particles rest on
};

}  // namespace hotm::powder
