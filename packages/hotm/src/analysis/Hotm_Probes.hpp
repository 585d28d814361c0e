#pragma once
// Field values at arbitrary points ("probes"): the LME interpolant u(x) = sum_a p_a(x) u_a evaluated at x with
// the spacing h of the material point nearest to x and every node within the cut-off radius. The nodal values
// are LME coefficients, not field values, so sampling the field means evaluating the interpolant, as here.
//
// Parallel: the rank owning the nearest material point (distance, then global id: the same choice on any number
// of ranks) evaluates the probe from its overlap nodes, taken in global-id order, so that the value does not
// depend on the partition. A probe outside the bodies (no converged LME weights) gets NaN.
#include <Teuchos_Comm.hpp>

#include <vector>

#include "discretization/Hotm_LmeShapeFunctions.hpp"

namespace hotm {

struct LocalDiscretization;

struct ProbeValues {
  std::vector<double> values;  // per probe and field, probe-major (rank 0 only; empty elsewhere)
  int failed = 0;              // probes that got NaN
};

// points: 3 per probe (m, current configuration); overlapX: 3 per overlap node; fields: per field, one value per
// overlap node. Collective.
ProbeValues evaluateProbes(const Teuchos::Comm<int>& comm, const LocalDiscretization& d, const LmeParameters& lme,
                           const std::vector<double>& points, const std::vector<double>& overlapX,
                           const std::vector<const double*>& fields);

}  // namespace hotm
