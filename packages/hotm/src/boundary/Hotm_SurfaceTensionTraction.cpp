// Traction Type "Surface Tension" (paper eqs. 56-57): on the liquid surface, t = -sigma(T) K n with K the sum of
// the principal curvatures at the node (boundary/Hotm_SurfaceCurvature), integrated at the nodes:
// f_a = -f_l,a sigma(T_a) K_a b_a, b_a the node's current area vector (eq. 58) and f_l,a the liquid fraction of
// its material at T_a (a solid node feels none; a mushy node a share). Its explicit step is bounded by the
// capillary wave limit (Brackbill, Kothe & Zemach 1992) dt <= sqrt(rho h^3 / (2 pi sigma)), with rho h^3 taken as
// the node's lumped mass m_a.
#include <Teuchos_CommHelpers.hpp>

#include <cstdio>
#include <string>

#include <algorithm>
#include <cmath>
#include <limits>

#include "boundary/Hotm_SurfaceCurvature.hpp"
#include "boundary/Hotm_SurfaceNeighbourhood.hpp"
#include "boundary/Hotm_SurfaceTensionLaw.hpp"
#include "boundary/Hotm_Traction.hpp"

namespace hotm {
namespace {

std::string g4(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

constexpr double kPi = 3.14159265358979323846;

class SurfaceTensionTraction : public Traction {
 public:
  static ParameterSchema schema() {
    ParameterSchema s("Surface tension on the liquid surface (eqs. 56-57): f_a = -f_l sigma(T) K A n, K = kappa_1 + "
                      "kappa_2 from a fit over the surface nodes within the Curvature Neighbourhood (a sphere: K = 2/R); "
                      "f_l the liquid fraction of the node's material. Needs Mechanics. docs/free_surface.md.");
    SurfaceTensionLaw::addSchema(s);
    s.addDouble("Curvature Neighbourhood", "Radius d of the surface neighbourhood the curvature is fitted over (at least "
                "the surface node spacing; about twice it is best, docs/free_surface.md).", "m").isRequired().positive();
    s.addString("Curvature Method", "Spherical Quadric",
                "'Spherical Quadric' (heights over the tangent plane fitted by a quadric that contains the spheres, "
                "normal refitted: exact on spheres, second order on other surfaces), 'Quadric Fit' (the plain "
                "quadric: second order, error ~(d/R)^2 on spheres) or 'Normal Curvatures' (the paper's eq. 59 with a "
                "least-squares Euler fit: does not converge on irregular meshes). Measured in docs/free_surface.md.")
        .oneOf({"Spherical Quadric", "Quadric Fit", "Normal Curvatures"});
    return s;
  }
  SurfaceTensionTraction(const Teuchos::ParameterList& p, const InputContext& ctx)
      : law_(p, ctx), d_(p.get<double>("Curvature Neighbourhood")),
        method_(p.get<std::string>("Curvature Method") == "Spherical Quadric" ? CurvatureMethod::SphericalQuadric
                : p.get<std::string>("Curvature Method") == "Quadric Fit"      ? CurvatureMethod::QuadricFit
                                                                               : CurvatureMethod::NormalCurvatures),
        ctx_(ctx) {}

  void checkGeometry(const SurfaceState& s, const Teuchos::Comm<int>& comm) override {
    // Mean distance from a surface node to its nearest surface neighbour, over all ranks.
    const SurfaceNeighbourhood wide = findSurfaceNeighbourhood(s, std::min(4.0 * d_, 0.999 * s.cloudRadius));
    double loc[2] = {0, 0}, glob[2];
    for (std::size_t i = 0; i < s.count; ++i) {
      double best = std::numeric_limits<double>::infinity();
      const double* xa = s.cloudPosition + 3 * s.cloudIndex[i];
      for (std::int64_t e = wide.offsets[i]; e < wide.offsets[i + 1]; ++e) {
        const double* xb = s.cloudPosition + 3 * wide.cloud[e];
        best = std::min(best, std::sqrt((xb[0] - xa[0]) * (xb[0] - xa[0]) + (xb[1] - xa[1]) * (xb[1] - xa[1]) +
                                        (xb[2] - xa[2]) * (xb[2] - xa[2])));
      }
      if (std::isfinite(best)) {
        loc[0] += best;
        loc[1] += 1;
      }
    }
    Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 2, loc, glob);
    const double spacing = glob[1] > 0 ? glob[0] / glob[1] : 0.0;
    if (d_ < spacing)
      throw InputError(ctx_, "Curvature Neighbourhood",
                       g4(d_) + " m is smaller than the surface node spacing (" + g4(spacing) +
                           " m, the mean distance to the nearest surface node)",
                       "at least the node spacing; about twice it (" + g4(2 * spacing) + " m) is best");
    if (d_ > s.cloudRadius)
      throw InputError(ctx_, "Curvature Neighbourhood",
                       g4(d_) + " m is larger than the ghost layer radius (" + g4(s.cloudRadius) +
                           " m) within which a rank sees the other ranks' surface nodes",
                       "at most " + g4(s.cloudRadius) + " m (about twice the node spacing is best)");
    const CurvatureResult r = surfaceCurvature(s, findSurfaceNeighbourhood(s, d_), method_);
    long long few = r.tooFew, gfew = 0;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, few, Teuchos::outArg(gfew));
    if (gfew > 0)
      throw InputError(ctx_, "Curvature Neighbourhood",
                       std::to_string(gfew) + " surface nodes have too few surface neighbours within " +
                           g4(d_) + " m to fit a curvature (surface node spacing " + g4(spacing) + " m)",
                       "a larger neighbourhood, about twice the node spacing (" + g4(2 * spacing) + " m)");
  }

  void addNodalForces(const SurfaceState& s, double* force) const override {
    if (s.count == 0) return;
    if (!s.temperature || !s.liquidFraction)
      throw Error(ExitCode::Internal, "the Surface Tension traction was called without temperatures or liquid fractions");
    const CurvatureResult r = surfaceCurvature(s, findSurfaceNeighbourhood(s, d_), method_);
    for (std::size_t i = 0; i < s.count; ++i) {
      if (s.curvatureOut) s.curvatureOut[i] = r.K[i];
      const double fl = s.liquidFraction[i];
      if (!(fl > 0)) continue;
      const double c = fl * law_.sigma(s.temperature[i]) * r.K[i];
      for (int q = 0; q < 3; ++q)
        force[3 * i + q] -= c * (s.areaVector ? s.areaVector[3 * i + q] : s.area[i] * s.normal[3 * i + q]);
    }
  }

  double stableStep(const SurfaceState& s) const override {
    double dt = std::numeric_limits<double>::infinity();
    if (!s.nodeMass || !s.liquidFraction || !s.temperature) return dt;
    for (std::size_t i = 0; i < s.count; ++i) {
      const double sig = s.liquidFraction[i] * law_.sigma(s.temperature[i]);
      if (sig > 0 && s.nodeMass[i] > 0) dt = std::min(dt, std::sqrt(s.nodeMass[i] / (2 * kPi * sig)));
    }
    return dt;
  }

 private:
  SurfaceTensionLaw law_;
  double d_;
  CurvatureMethod method_;
  InputContext ctx_;
};

}  // namespace

HOTM_REGISTER(Traction, SurfaceTensionTraction, "Surface Tension")

}  // namespace hotm
