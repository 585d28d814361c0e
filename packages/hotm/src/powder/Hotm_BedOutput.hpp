#pragma once
// Writers and statistics of a generated bed: the CSV of Hotm_ParticleBed.hpp, an HDF5 file of the spheres and
// particles, an XDMF view (every sphere a point with its radius: ParaView's Point Gaussian or Glyph, scale by
// 'radius'), and the packing density and size statistics.
#include <cstdint>
#include <string>

#include "powder/Hotm_ParticleBed.hpp"

namespace hotm::powder {

// The CSV form of Hotm_ParticleBed.hpp (17 significant digits). Error(Output) if the file cannot be written.
void writeParticleCsv(const std::string& path, const ParticleBed& bed);
// The reader (validating, with line and column in its errors) is powder/Hotm_ParticleCsv.hpp.
// HDF5: /spheres/{particle_id, center (n x 3), radius, inner_radius, orientation (n x 4), kind, vertex} and
// /particles/{id, center (n x 3, volume-weighted mean of its spheres), sphere_count, hollow, kind}, attributes
// box_lower, box_upper, substrate_top (m). kind: the ParticleKind (0 sphere, 1 hollow, 2 clump, 3 satellite,
// 4 irregular).
void writeParticleHdf5(const std::string& path, const ParticleBed& bed);
// An XDMF 3 file next to the HDF5 file (h5Name relative to it) showing the spheres as points.
void writeParticleXdmf(const std::string& path, const std::string& h5Name, const ParticleBed& bed);

struct BedStatistics {
  std::int64_t particles = 0, spheres = 0, clumps = 0, hollow = 0;
  std::int64_t satellites = 0, irregular = 0;  // of the clumps
  // Volume-equivalent diameters by number (m).
  double meanDiameter = 0, sdDiameter = 0, minDiameter = 0, maxDiameter = 0, d10 = 0, d50 = 0, d90 = 0;
  double volumeD50 = 0;           // m, the diameter below which half the particle volume lies
  double solidVolume = 0;         // m^3, envelope volume of all particles
  double packingLayer = 0;        // -, in [substrate top, + layer thickness] (0 if the thickness is 0)
  double layerThickness = 0;      // m
  double packingBedHeight = 0;    // -, in [substrate top, top of the highest particle]
  double bedHeight = 0;           // m
  double maxOverlapRatio = 0;     // -, largest overlap of spheres of two particles over the smaller radius
  std::int64_t overlapsAbove1Percent = 0;
};

BedStatistics computeStatistics(const ParticleBed& bed, double layerThickness, bool periodic);
std::string formatStatistics(const BedStatistics& s);

}  // namespace hotm::powder
