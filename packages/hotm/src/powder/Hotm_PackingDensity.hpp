#pragma once
// The packing density of a bed: the particles' envelope volume inside the layer over the layer's volume. The layer
// is [floor, floor + thickness] over the box's lateral area, or, with thickness 0, [floor, top of the highest
// particle]. Spheres count exactly (spherical caps at the layer's faces); a clump's spheres overlap, so each of
// its spheres counts with the weight (clump volume) / (sum of its spheres' volumes).
#include <cstddef>
#include <vector>

#include "powder/Hotm_ParticleBed.hpp"

namespace hotm::powder {

// Volume of the ball of centre height c and radius r between the heights z1 < z2 (m^3).
double sphereSlabVolume(double c, double r, double z1, double z2);

struct LayerSpec {
  double floor = 0;      // m
  double thickness = 0;  // m; 0: up to the highest sphere's top
  double area = 0;       // m^2, lateral
};

// z, r, w: per sphere centre height (m), radius (m), volume weight (-). Returns the density; *height the layer's
// thickness used (m).
double packingDensity(const double* z, const double* r, const double* w, std::size_t n, const LayerSpec& layer,
                      double* height = nullptr);

// The volume of a union of spheres (m^3), by midpoint sampling on a lattice of n^3 cells over its bounding box.
double unionVolume(const std::vector<Sphere>& spheres, int n = 48);

// Of a generated bed, with the bed's box and substrate top.
double packingDensity(const ParticleBed& bed, double layerThickness, double* height = nullptr);

}  // namespace hotm::powder
