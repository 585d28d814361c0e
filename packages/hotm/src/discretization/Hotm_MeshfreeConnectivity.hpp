#pragma once
// The meshfree connectivity of a rank's material points: for each point p its support nodes (overlap-local
// indices, in increasing global id so that sums run in the same order whatever the partition), the LME shape
// functions N_a(x_p) and their gradients, and the Lagrange multiplier kept as the next step's warm start.
// Rebuilt every step in the current configuration (paper sec. 3.1-3.2): neighbour search within the cut-off
// radius r_c = h sqrt(-ln Tol0 / gamma), then LME.
//
// A point with too few support nodes (< 4), outside the convex hull of its support (which happens at a
// concave boundary or when a body separates), or whose Newton iteration did not converge, has no valid shape
// functions. The remedy is to enlarge its support
// radius by "Support Growth" and retry, up to "Support Retries" times; the enlargement is counted in the
// diagnostics (the spacing seen by the kernel grows with it: beta = gamma / (growth h)^2, or the added nodes would
// stay below the support tolerance). If it still fails, the run stops and names the point (never a silent NaN).
#include <cstdint>
#include <string>
#include <vector>

#include "core/Hotm_ParameterSchema.hpp"
#include "core/Hotm_Types.hpp"
#include "discretization/Hotm_LmeShapeFunctions.hpp"
#include "discretization/Hotm_NeighborSearch.hpp"
#include "contact/Hotm_ContactSupports.hpp"

namespace hotm {

struct MeshfreeParameters {
  LmeParameters lme;
  double supportGrowth = 1.5;  // radius factor per retry
  int supportRetries = 3;
  double ghostSkin = 1.0;      // in units of the largest h: ghosts are rebuilt when a node moved half of it
  bool contact = true;         // "Contact" = "Seizing": body-aware supports (contact/Hotm_ContactSupports)
  std::vector<long long> weldedPairs;  // "Welded Body Pairs": bodies that share supports from the start
  double contactDistance = 0.5;        // "Contact Distance" (in units of the point's h)
  static ParameterSchema schema();
  static MeshfreeParameters fromList(const Teuchos::ParameterList& validated);
};

struct ConnectivityDiagnostics {
  long long points = 0, neighbors = 0, newtonIterations = 0, enlarged = 0, notConverged = 0;
  ContactSupportStats contact;  // body-aware supports: foreign entries, seizures of this rebuild
  int maxIterations = 0;
  double searchSeconds = 0, lmeSeconds = 0;  // wall time of this rebuild's neighbour search and LME evaluation
  GO failedPoint = -1;  // global id of a point whose support could not be repaired
  std::string failure;  // what was wrong with it
};

class MeshfreeConnectivity {
 public:
  explicit MeshfreeConnectivity(const MeshfreeParameters& p) : params_(p) {}

  // points: 3 per point (current positions), spacing h per point; nodes: 3 per overlap node (current positions)
  // with their global ids. Local diagnostics (reduce them for a global view). contact (optional): body-aware
  // supports, its node arrays indexed as `nodes` (overlap order); seizures are tried only on the first pass, so
  // that support retries and a restart's replay (capture = false with the saved slots) give the same rows.
  ConnectivityDiagnostics rebuild(const double* points, const double* spacing, const GO* pointGid, std::size_t numPoints,
                                  const double* nodes, const GO* nodeGid, std::size_t numNodes,
                                  const ContactSupportInput* contact = nullptr);

  std::size_t numPoints() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  const std::vector<std::int64_t>& offsets() const { return offsets_; }
  const std::vector<LO>& nodes() const { return nodes_; }          // overlap-local node of each entry
  const std::vector<double>& shape() const { return shape_; }      // N_a(x_p)
  const std::vector<double>& gradient() const { return gradient_; }  // grad N_a(x_p), 3 per entry
  // The node positions of the last rebuild (3 per overlap node, m): those the shape functions were computed at.
  const std::vector<double>& nodePositions() const { return nodeX_; }
  // Lagrange multipliers (3 per point, 1/m), the warm start of the next rebuild; the kinematic update pushes
  // them forward with the motion.
  std::vector<double>& multipliers() { return lambda_; }
  // Largest support radius used (m), after enlargements, for the ghost layer.
  double maxRadius() const { return maxRadius_; }
  const MeshfreeParameters& parameters() const { return params_; }
  // A new value at every rebuild(), unique in the process (also across connectivity objects): what depends on the
  // shape functions knows when to recompute.
  std::uint64_t generation() const { return generation_; }

 private:
  MeshfreeParameters params_;
  std::vector<std::int64_t> offsets_;
  std::vector<LO> nodes_;
  std::vector<double> shape_, gradient_, lambda_, radiusFactor_, nodeX_;
  double maxRadius_ = 0;
  std::uint64_t generation_ = 0;
  // Scratch, kept to avoid reallocation every step.
  std::vector<std::size_t> order_;
  std::vector<double> sortedNodes_, radii_, effSpacing_, sortedVelocity_;
  std::vector<int> sortedGroup_;
  NeighborLists lists_;
};

}  // namespace hotm
