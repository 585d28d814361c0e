#include "boundary/Hotm_LaserGeometry.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hotm {

void LaserBeam::addSchema(ParameterSchema& s) {
  addSchema(s, "1/e^2 radius w of the beam: the flux falls to exp(-2) = 13.5% of its peak at r = w "
               "(w = D4sigma/2 = sqrt(2) times the 1/e radius; the r of the paper's eq. 60).", 3.0);
}

void LaserBeam::addSchema(ParameterSchema& s, const std::string& radiusDoc, double truncation) {
  s.addDouble("Power", "Laser power P emitted by the source.", "W").isRequired().nonNegative();
  s.addDouble("Absorptivity", "Fraction A of the laser power absorbed by the surface.", "-")
      .isRequired()
      .atLeast(0)
      .atMost(1);
  s.addDouble("Beam Radius", radiusDoc, "m").isRequired().positive();
  exactlyThreeEntries(s.addDoubleArray("Beam Direction", {0.0, 0.0, -1.0}, "Direction in which the light travels "
                                       "{x, y, z} (normalised here); only nodes whose outward normal has a positive "
                                       "component along its opposite are heated.", "-"));
  s.addDouble("Truncation Ratio", truncation, "Truncation radius R_t over the Beam Radius: no flux beyond r = R_t w. "
              "The Gaussian lasers do not renormalise: a plane absorbs the fraction of A P inside R_t (1 - 1.5e-8 at 3); "
              "a profile normalised by LaserBeam::peakFor carries A P inside R_t.", "-")
      .positive();
  s.addBool("Shadowing", true, "Light only what the beam reaches first: a node behind another surface along the "
            "beam (the substrate under a particle, the far side of a particle) gets no heat. false: every node "
            "facing the beam is lit (the paper's choice), so a powder bed absorbs more than A P.");
  s.addDouble("Shadow Cell Size", "Cell size of the depth buffer that finds the shadows. Default: half the mean "
              "radius of the facing nodes' projected-area discs.", "m")
      .positive();
  ScanPath::addSchema(s);
}

LaserBeam::LaserBeam(const Teuchos::ParameterList& p, const std::string& baseDirectory)
    : power_(p.get<double>("Power")),
      absorptivity_(p.get<double>("Absorptivity")),
      radius_(p.get<double>("Beam Radius")),
      truncation_(p.get<double>("Truncation Ratio")),
      shadowing_(p.get<bool>("Shadowing")),
      shadowCell_(p.isParameter("Shadow Cell Size") ? p.get<double>("Shadow Cell Size") : 0.0),
      direction_(vec3Parameter(p, "Beam Direction")),
      path_(p, baseDirectory) {
  const double len = std::sqrt(direction_[0] * direction_[0] + direction_[1] * direction_[1] +
                               direction_[2] * direction_[2]);
  if (!(len > 0)) throw std::invalid_argument("'Beam Direction' is the zero vector: give the direction of the beam");
  for (double& c : direction_) c /= len;
}

void LaserBeam::updateShadows(const SurfaceState& s, const Teuchos::Comm<int>& comm) {
  if (!shadowing_) return;
  constexpr double kInf = std::numeric_limits<double>::infinity(), kPi = 3.14159265358979323846;
  const Vec3& d = direction_;
  // An orthonormal basis (u, v) of the plane normal to the beam.
  Vec3 u = std::abs(d[0]) < 0.9 ? Vec3{0, -d[2], d[1]} : Vec3{d[2], 0, -d[0]};  // u = e x d, e a far axis
  const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u) c /= un;
  const Vec3 v{d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0]};
  const std::size_t n = s.count;
  // Facing nodes: plane coordinates, depth along the beam, disc radius, tilt tan(theta) from the beam's normal plane.
  std::vector<double> pu(n), pv(n), depth(n), radius(n, 0.0), tilt(n);
  double box[4] = {kInf, kInf, kInf, kInf}, sums[2] = {0, 0};  // min u, min v, -max u, -max v; sum r, count
  for (std::size_t i = 0; i < n; ++i) {
    const double* x = s.position + 3 * i;
    const double* av = s.areaVector ? s.areaVector + 3 * i : s.normal + 3 * i;
    const double scale = s.areaVector ? 1.0 : s.area[i];
    const double proj = -(av[0] * d[0] + av[1] * d[1] + av[2] * d[2]) * scale;
    if (!(proj > 0)) continue;
    pu[i] = x[0] * u[0] + x[1] * u[1] + x[2] * u[2];
    pv[i] = x[0] * v[0] + x[1] * v[1] + x[2] * v[2];
    depth[i] = x[0] * d[0] + x[1] * d[1] + x[2] * d[2];
    radius[i] = std::sqrt(proj / kPi);
    const double cosT = std::min(1.0, proj / std::max(s.area[i], proj));
    tilt[i] = std::sqrt(std::max(0.0, 1.0 - cosT * cosT)) / std::max(cosT, 1e-3);
    box[0] = std::min(box[0], pu[i] - 1.5 * radius[i]);
    box[1] = std::min(box[1], pv[i] - 1.5 * radius[i]);
    box[2] = std::min(box[2], -(pu[i] + 1.5 * radius[i]));
    box[3] = std::min(box[3], -(pv[i] + 1.5 * radius[i]));
    sums[0] += radius[i];
    sums[1] += 1;
  }
  double gbox[4], gsums[2];
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, 4, box, gbox);
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, 2, sums, gsums);
  lit_.assign(n, 0.0);
  if (gsums[1] == 0) return;
  const double lu = -gbox[2] - gbox[0], lv = -gbox[3] - gbox[1];
  double cell = shadowCell_ > 0 ? shadowCell_ : 0.5 * gsums[0] / gsums[1];
  cell = std::max(cell, std::sqrt(lu * lv / 4e6));  // at most about 4 million cells
  const long long nu = std::max(1LL, static_cast<long long>(std::ceil(lu / cell)));
  const long long nv = std::max(1LL, static_cast<long long>(std::ceil(lv / cell)));
  std::vector<double> zbuf(static_cast<std::size_t>(nu * nv), kInf), gz(zbuf.size());
  // Visit the cells whose centre is within rad of (a, b), and always the cell holding (a, b).
  const auto cells = [&](double a, double b, double rad, auto&& f) {
    const long long i0 = std::max(0LL, static_cast<long long>(std::floor((a - rad - gbox[0]) / cell)));
    const long long i1 = std::min(nu - 1, static_cast<long long>(std::floor((a + rad - gbox[0]) / cell)));
    const long long j0 = std::max(0LL, static_cast<long long>(std::floor((b - rad - gbox[1]) / cell)));
    const long long j1 = std::min(nv - 1, static_cast<long long>(std::floor((b + rad - gbox[1]) / cell)));
    const long long ic = std::min(nu - 1, std::max(0LL, static_cast<long long>(std::floor((a - gbox[0]) / cell))));
    const long long jc = std::min(nv - 1, std::max(0LL, static_cast<long long>(std::floor((b - gbox[1]) / cell))));
    f(static_cast<std::size_t>(ic * nv + jc));
    for (long long i = i0; i <= i1; ++i)
      for (long long j = j0; j <= j1; ++j) {
        if (i == ic && j == jc) continue;
        const double cu = gbox[0] + (i + 0.5) * cell - a, cv = gbox[1] + (j + 0.5) * cell - b;
        if (cu * cu + cv * cv <= rad * rad) f(static_cast<std::size_t>(i * nv + j));
      }
  };
  // Write with a 1.5 times wider disc than tested, so that the discs of a surface leave no gaps in the buffer.
  for (std::size_t i = 0; i < n; ++i)
    if (radius[i] > 0) cells(pu[i], pv[i], 1.5 * radius[i], [&](std::size_t c) { zbuf[c] = std::min(zbuf[c], depth[i]); });
  Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, static_cast<int>(zbuf.size()), zbuf.data(), gz.data());
  // A node is behind the first surface when deeper than it by more than the surface's own depth change between
  // the node and the farthest disc written over its disc (tan(theta) times that distance), plus a margin.
  const double meanRadius = gsums[0] / gsums[1];
  for (std::size_t i = 0; i < n; ++i) {
    if (!(radius[i] > 0)) continue;
    const double spread = tilt[i] * (radius[i] + 1.5 * meanRadius + cell) + 0.5 * radius[i];
    int total = 0, lit = 0;
    cells(pu[i], pv[i], radius[i], [&](std::size_t c) {
      ++total;
      if (depth[i] <= gz[c] + spread) ++lit;
    });
    lit_[i] = double(lit) / double(total);
  }
}

}  // namespace hotm
