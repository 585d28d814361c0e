#pragma once
// How the powder-bed mesher keeps particles that touch (or overlap slightly) apart, so that each particle is a body
// of its own and no material is counted twice. For every pair of spheres of different particles whose surfaces are
// closer than the gap g (or overlap), both spheres lose a flat cap: the pair is split at the plane between them
// (the middle of the gap; for overlapping spheres the radical plane, where the two spheres' surfaces intersect),
// and each sphere is cut by a plane g/2 from it on its own side, so that the flat faces are g apart. A sphere
// closer than g to the substrate top (or sunk into it) is cut by the plane z = top + g. A cap is at least
// minCapFraction r high (a thinner cap would leave a sliver face far below the element size), which widens that
// gap a little. A cap of height h removes pi h^2 (3r - h) / 3: for the generator's beds (touching spheres,
// overlaps below 1% of the radius) and g << r this is O((h/r)^2) of the particle's volume per contact, against
// O(g/r) if the particles were shrunk instead. Pairs that overlap more than maxOverlap of the smaller radius, or
// sink deeper into the substrate, are input errors (they are not a bed but a mistake); so is a cap that would
// reach a hollow sphere's void.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/Hotm_GmshGenerator.hpp"
#include "powder/Hotm_ParticleBed.hpp"

namespace hotm {

struct ContactSettings {
  double gap = 0;                // m, g
  double maxOverlap = 0.05;      // -, largest allowed overlap as a fraction of the smaller radius
  double minCapFraction = 0.03;  // -, smallest cap height as a fraction of the sphere's radius
  bool substrate = false;        // a substrate block below the bed
  double substrateTop = 0;       // m, its top z
  std::array<double, 2> substrateLower{}, substrateUpper{};  // m, its lateral extent (x, y)
};

struct ContactCuts {
  std::vector<std::vector<ParticleCut>> cuts;  // per particle
  long pairCuts = 0;                           // sphere pairs split
  long substrateCuts = 0;                      // spheres cut at the substrate
  double capVolume = 0;                        // m^3, sum of the caps' volumes (spherical caps; clumps approximate)
};

// A bed the settings reject: problem and allowed text for the caller's InputError.
class ContactError : public std::runtime_error {
 public:
  ContactError(const std::string& problem, const std::string& allowed)
      : std::runtime_error(problem), problem(problem), allowed(allowed) {}
  std::string problem, allowed;
};

ContactCuts findContactCuts(const powder::ParticleBed& bed, const ContactSettings& settings);

}  // namespace hotm
