#pragma once
// What surface modules (tractions, heat fluxes) see: flat arrays over the surface nodes a rank holds.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace hotm {

struct SurfaceState {
  std::size_t count = 0;            // number of surface nodes
  const double* position = nullptr;  // 3 per node, current configuration (m)
  const double* normal = nullptr;    // 3 per node, unit outward normal (-)
  const double* area = nullptr;      // tributary area (m^2): a third of the adjacent boundary triangles' areas
  // Area vector (3 per node, m^2): a third of the sum of the adjacent triangles' area * outward normal. Its
  // projection on a direction d is the node's share of the surface's area seen from d, exact for flat faces and
  // at edges (where the unit normal is an average). May be null (then area * normal is used).
  const double* areaVector = nullptr;
  const double* temperature = nullptr;  // (K), may be null before the thermal solver exists
  double time = 0;                   // simulated time (s): the end of the step being solved
  // Start of that step (s). Loads that switch on or off or move within a step deposit their average over
  // [stepStart, time], so that a step's heat is the integral of the load over the step; = time: the
  // instantaneous value.
  double stepStart = std::numeric_limits<double>::quiet_NaN();  // NaN: instantaneous
  // Node sets (Gmsh physical surfaces; at the end, so that older plugins keep the layout above): node i is in
  // the sets nodeSetIds[e] (indices into *nodeSetNames), e in [nodeSetOffsets[i], nodeSetOffsets[i+1]), with
  // the fraction nodeSetFractions[e] of its area on that set's faces. Null: the mesh has none.
  const std::int64_t* nodeSetOffsets = nullptr;
  const int* nodeSetIds = nullptr;
  const double* nodeSetFractions = nullptr;
  const std::vector<std::string>* nodeSetNames = nullptr;

  // For tractions on the moving liquid surface (at the end, as above). All may be null (then a traction that
  // needs them throws). Per surface node: the liquid fraction of the node's material at its temperature (-) and
  // its lumped mass (kg).
  const double* liquidFraction = nullptr;
  const double* nodeMass = nullptr;
  // The surface cloud: every surface node this rank holds, owned or ghost (a ghost is another rank's surface
  // node), so that a node's surface neighbourhood is complete across ranks. Cloud entry j: position (3, m), unit
  // outward normal (3), temperature (K), body id; surface node i is cloud entry cloudIndex[i]. cloudRadius (m):
  // the distance around an owned surface node within which the cloud holds every surface node of the body.
  std::size_t cloudCount = 0;
  const double* cloudPosition = nullptr;
  const double* cloudNormal = nullptr;
  const double* cloudTemperature = nullptr;
  const int* cloudBody = nullptr;
  const std::int64_t* cloudIndex = nullptr;
  double cloudRadius = 0;
  // Optional output, one per surface node: a traction that computes the curvature writes the sum of the
  // principal curvatures kappa_1 + kappa_2 (1/m, positive where convex) there.
  double* curvatureOut = nullptr;
};

}  // namespace hotm
