#pragma once
// Sub-cell volume fractions of a field that is linear over a tetrahedron, given by its four vertex values t_i.
// The distribution of a linear function over a uniformly sampled tetrahedron is the cubic B-spline with knots at
// the vertex values (Curry & Schoenberg 1966), so the fraction of the volume where T <= theta is the piecewise
// cubic below, exact for any theta (no sampling of the cell).
#include <functional>

namespace hotm {

// Fraction (0..1) of the tetrahedron's volume where T <= theta.
double tetFractionBelow(const double t[4], double theta);

// The volume mean of f(T) over the tetrahedron, for a non-decreasing f from 0 to 1 that changes only within
// [lo, hi] (lo <= hi; lo == hi: a step at lo, f = 1 at and above it). The integral of f against the distribution of
// T is taken piecewise between the knots and lo, hi, with sub-intervals no wider than (hi - lo) / 32 where f varies.
double tetMeanOf(const double t[4], const std::function<double(double)>& f, double lo, double hi);

}  // namespace hotm
