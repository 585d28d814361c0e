#pragma once
// Field values at arbitrary points ("probes"): the LME interpolant u(x) = sum_a p_a(x) u_a evaluated at x with
// the spacing h of the material point nearest to x and every node within the cut-off radius (FieldSampler). The
// nodal values are LME coefficients, not field values, so sampling the field means evaluating the interpolant.
//
// A probe on the surface of a body, or just outside it (a curved surface is meshed by flat facets inside it),
// where the LME has no weights, is clamped to the body: moved along the segment towards its nearest material
// point to the last point where the LME has weights (found by bisection to 1e-9 of the segment), i.e. onto the
// body's hull. `offset` says how far it was moved; a caller treats a large offset as a probe outside every body.
//
// Parallel: the rank owning the nearest material point (distance, then global id: the same choice on any number
// of ranks) evaluates the probe from its overlap nodes, taken in global-id order, so that the value does not
// depend on the partition.
#include <Teuchos_Comm.hpp>

#include <vector>

#include "discretization/Hotm_LmeShapeFunctions.hpp"

namespace hotm {

struct LocalDiscretization;

struct ProbeValues {
  std::vector<double> values;   // per probe and field, probe-major (rank 0 only; empty elsewhere)
  std::vector<double> offset;   // per probe: the distance it was clamped by (m; 0 inside a body); on every rank
  std::vector<double> spacing;  // per probe: the spacing h of its nearest material point (m); on every rank
  int failed = 0;               // probes without a value (NaN), not even clamped
};

// points: 3 per probe (m, current configuration); overlapX: 3 per overlap node; fields: per field, one value per
// overlap node (may be empty: then only offset and spacing are computed). Collective.
ProbeValues evaluateProbes(const Teuchos::Comm<int>& comm, const LocalDiscretization& d, const LmeParameters& lme,
                           const std::vector<double>& points, const std::vector<double>& overlapX,
                           const std::vector<const double*>& fields);

// Probes farther than this many spacings h from a body (clamped by more) are outside every body: an input error.
inline constexpr double kProbeOutsideTolerance = 0.25;

}  // namespace hotm
