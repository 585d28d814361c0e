#pragma once
// Step 1 of the paper's sec. 2: random sequential insertion of particles into a tall box, no two overlapping.
// Broad phase: a cell grid of bounding spheres, then, for clumps, oriented bounding boxes and the separating axis
// test; narrow phase: exact sphere-sphere tests.
#include <array>
#include <cstdint>
#include <vector>

#include "powder/Hotm_ParticleShape.hpp"
#include "powder/Hotm_PowderRandom.hpp"

namespace hotm::powder {

struct Pose {
  std::array<double, 3> position{};                      // m, centre of mass, world frame
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};  // unit quaternion (w, x, y, z): body to world
};

struct InsertionBox {
  std::array<double, 3> lower{}, upper{};  // m
  bool periodic = false;                   // periodic in x and y (z is always bounded)
};

// True if the oriented boxes (centre, rotation q, half extents) intersect: the separating axis test on the 15 axes
// (3 + 3 face normals and 9 edge cross products).
bool obbOverlap(const std::array<double, 3>& ca, const std::array<double, 4>& qa, const std::array<double, 3>& ha,
                const std::array<double, 3>& cb, const std::array<double, 4>& qb, const std::array<double, 3>& hb);

// True if any sphere of particle a (pose pa) overlaps any sphere of b (pose pb), the centres' offset being
// shift (a periodic image shift added to b's world positions).
bool particlesOverlap(const ParticleShape& a, const Pose& pa, const ParticleShape& b, const Pose& pb,
                      const std::array<double, 3>& shift);

struct InsertionResult {
  std::vector<Pose> poses;       // one per shape, in the order of the shapes given
  std::int64_t attempts = 0;     // positions tried in total
  std::int64_t obbTests = 0;     // separating axis tests done
  std::int64_t sphereTests = 0;  // exact sphere-sphere tests done
  int failed = -1;               // index of the first shape that found no place within maxAttempts, or -1
};

// Places the shapes, largest first, each at up to maxAttempts random positions and orientations. Same rng state,
// same result.
InsertionResult insertRandomly(const std::vector<ParticleShape>& shapes, const InsertionBox& box, PowderRandom& rng,
                               int maxAttempts);

// A random rotation, uniform over SO(3).
std::array<double, 4> randomOrientation(PowderRandom& rng);

}  // namespace hotm::powder
