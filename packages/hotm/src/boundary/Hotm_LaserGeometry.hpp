#pragma once
// What the laser heat fluxes share: power, absorptivity, 1/e^2 radius, beam direction, truncation and scan path,
// and the loop that applies an axisymmetric flux profile q(r) to the surface nodes facing the beam.
//
// r is the distance of a node from the beam axis (the line through the current beam centre along the beam
// direction d). A node facing the beam (n . -d > 0) receives q(r) times its area projected onto the plane normal
// to the beam, A_i (n_i . -d): the power through that plane is what a surface intercepts, so a flat surface
// absorbs A P at any tilt.
//
// Shadows (on by default): a node behind another surface (a particle above the substrate) gets no light. The
// beam is a parallel bundle, so what is lit depends on its direction only, not on where its centre is; it is
// found whenever the surface moves, over all ranks, with a depth buffer in the plane normal to the beam: each
// facing node covers a disc of its projected area, every cell keeps the smallest depth along the beam of the
// discs over it, and a node's lit fraction is the share of its disc's cells where it is within its own depth
// spread of that first surface (docs/thermal.md, "Shadows").
#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>

#include <cmath>
#include <vector>

#include "boundary/Hotm_ScanPath.hpp"
#include "boundary/Hotm_SurfaceState.hpp"
#include "core/Hotm_ParameterSchema.hpp"

namespace hotm {

// A beam of any axisymmetric profile q(r) = peak * shape(r^2 / w^2) uses it as the Gaussian lasers do: hold a
// LaserBeam, take the peak from peakFor(shape) (the value that makes the profile carry A P), and call
// addHeat(s, peak, shape, heat) from addNodalHeat. Nothing here assumes a Gaussian; only the Gaussian wording of
// the schema's Beam Radius, which addSchema(s, radiusDoc, truncation) replaces.
class LaserBeam {
 public:
  // Adds Power, Absorptivity, Beam Radius, Beam Direction, Truncation Ratio and the scan path's parameters, with
  // the Gaussian meaning of the radius (the 1/e^2 radius) and truncation 3.
  static void addSchema(ParameterSchema& s);
  // The same for another profile: radiusDoc says what w is for it, truncation is the default Truncation Ratio.
  static void addSchema(ParameterSchema& s, const std::string& radiusDoc, double truncation);
  LaserBeam(const Teuchos::ParameterList& p, const std::string& baseDirectory);

  double absorbedPower() const { return absorptivity_ * power_; }  // A P (W)
  double radius() const { return radius_; }                         // w, the 1/e^2 radius (m)
  const Vec3& direction() const { return direction_; }              // unit propagation direction
  const ScanPath& path() const { return path_; }
  // Collective: the lit fraction of every surface node of `s` (positions at the step's end).
  void updateShadows(const SurfaceState& s, const Teuchos::Comm<int>& comm);
  // Per surface node of the last updateShadows; empty (all lit) with Shadowing false or before the first call.
  const std::vector<double>& litFraction() const { return lit_; }

  // The peak (W/m^2) for which q(r) = peak * shape(r^2 / w^2) carries the absorbed power A P through a plane
  // normal to the beam inside the truncation radius R_t w: A P / (pi w^2 int_0^{R_t^2} shape(u) du), the integral
  // by Simpson's rule on 4096 intervals of u = r^2 / w^2 (exact to ~1e-12 for smooth profiles; put a jump of the
  // profile at R_t, not inside). shape must be non-negative, not zero everywhere.
  template <class Shape>
  double peakFor(Shape shape) const {
    const int n = 4096;
    const double umax = truncation_ * truncation_, du = umax / n;
    double sum = shape(0.0) + shape(umax);
    for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * shape(k * du);
    const double integral = sum * du / 3.0;
    const double pi = std::acos(-1.0);
    return integral > 0 ? absorbedPower() / (pi * radius_ * radius_ * integral) : 0.0;
  }
  double truncationRatio() const { return truncation_; }

  // heat[i] += peak * shape(r_i^2 / w^2) * A_i (n_i . -d) for the nodes facing the beam within the truncation
  // radius, averaged over the step [s.stepStart, s.time]: the step is cut into pieces along which the beam moves
  // at most a fifth of w, and each piece's profile is taken at the mean time of its laser-on part, weighted by
  // that part's share of the step. So the energy a step deposits is the beam's, also when the laser switches
  // within the step (a right-end sample would drop or add a whole step of power). peak in W/m^2.
  template <class Shape>
  void addHeat(const SurfaceState& s, double peak, Shape shape, double* heat) const {
    if (peak == 0) return;
    const double t0 = s.stepStart, t1 = s.time;
    if (!(t1 > t0)) {
      const ScanPath::Beam b = path_.beamAt(t1);
      if (b.on) addProfile(s, peak, shape, b.centre, heat);
      return;
    }
    const ScanPath::Beam b0 = path_.beamAt(t0), b1 = path_.beamAt(t1);
    double travel = 0;
    for (int c = 0; c < 3; ++c) travel += (b1.centre[c] - b0.centre[c]) * (b1.centre[c] - b0.centre[c]);
    const int pieces = std::min(64, std::max(1, static_cast<int>(std::ceil(std::sqrt(travel) / (0.2 * radius_)))));
    for (int k = 0; k < pieces; ++k) {
      const double a = t0 + (t1 - t0) * k / pieces, b = t0 + (t1 - t0) * (k + 1) / pieces;
      const double on = path_.onTime(a, b);
      if (on <= 0) continue;
      addProfile(s, peak * on / (t1 - t0), shape, path_.beamAt(path_.onCentroid(a, b)).centre, heat);
    }
  }

 private:
  template <class Shape>
  void addProfile(const SurfaceState& s, double peak, Shape shape, const Vec3& centre, double* heat) const {
    const double d0 = direction_[0], d1 = direction_[1], d2 = direction_[2];
    const double c0 = centre[0], c1 = centre[1], c2 = centre[2];
    const double rt2 = truncation_ * truncation_ * radius_ * radius_, invW2 = 1.0 / (radius_ * radius_);
    const double* x = s.position;
    const double* n = s.normal;
    for (std::size_t i = 0; i < s.count; ++i) {
      // Projected area: from the area vector when there is one (exact at edges), else area * (n . -d).
      const double* av = s.areaVector ? s.areaVector + 3 * i : n + 3 * i;
      const double facing = -(av[0] * d0 + av[1] * d1 + av[2] * d2) * (s.areaVector ? 1.0 : s.area[i]);
      if (facing <= 0) continue;
      const double lit = lit_.size() == s.count ? lit_[i] : 1.0;
      if (lit == 0) continue;
      const double v0 = x[3 * i] - c0, v1 = x[3 * i + 1] - c1, v2 = x[3 * i + 2] - c2;
      // The part of v normal to the axis, formed explicitly: |v|^2 - (v.d)^2 cancels badly far along the axis.
      const double along = v0 * d0 + v1 * d1 + v2 * d2;
      const double p0 = v0 - along * d0, p1 = v1 - along * d1, p2 = v2 - along * d2;
      const double r2 = p0 * p0 + p1 * p1 + p2 * p2;
      if (r2 > rt2) continue;
      heat[i] += peak * shape(r2 * invW2) * facing * lit;
    }
  }

  double power_, absorptivity_, radius_, truncation_;
  bool shadowing_ = true;
  double shadowCell_ = 0;  // m; 0 = automatic
  std::vector<double> lit_;
  Vec3 direction_;
  ScanPath path_;
};

}  // namespace hotm
