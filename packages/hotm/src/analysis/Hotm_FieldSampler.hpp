#pragma once
// The LME interpolant u(x) = sum_a p_a(x) u_a of a nodal field at an arbitrary point x of a rank's region: the
// nodes within the cut-off radius of x (spacing h given by the caller), taken in global-id order so that the value
// does not depend on the partition, and the LME weights at x. A uniform grid of cells over the overlap nodes finds
// them. The melt-pool isotherm search and the probes evaluate through it.
#include <cstdint>
#include <vector>

#include "core/Hotm_Types.hpp"
#include "discretization/Hotm_LmeShapeFunctions.hpp"

namespace hotm {

class FieldSampler {
 public:
  // nodeX: 3 per node (m); gid: per node; cell: the grid's cell edge (m), about the largest cut-off radius.
  void build(const double* nodeX, const GO* gid, std::size_t numNodes, double cell, const LmeParameters& lme);
  bool empty() const { return n_ == 0; }

  // The interpolant of `field` (one coefficient per node) at x with spacing h. False if x has no LME weights
  // (outside the convex hull of its nodes, too few nodes, not converged): then *value is untouched.
  // Successive samples start the LME Newton iteration from the previous one's multiplier until this is called
  // (nearby samples: fewer iterations; the same sequence of samples gives the same values on any partition).
  bool sample(const double* x, double h, const double* field, double* value);
  void resetWarmStart() { lambda_[0] = lambda_[1] = lambda_[2] = 0; }

 private:
  const double* x_ = nullptr;
  const GO* gid_ = nullptr;
  std::size_t n_ = 0;
  LmeParameters lme_;
  double lo_[3] = {0, 0, 0}, cell_ = 1;
  long long dims_[3] = {1, 1, 1};
  std::vector<std::int64_t> start_;  // CSR over the cells
  std::vector<std::int32_t> order_;  // node indices, by cell
  std::vector<std::int32_t> support_;
  std::vector<double> coords_, shape_;
  LmeWorkspace ws_;
  double lambda_[3] = {0, 0, 0};
};

}  // namespace hotm
