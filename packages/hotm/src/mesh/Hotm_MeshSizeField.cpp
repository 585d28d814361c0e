#include "mesh/Hotm_MeshSizeField.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hotm {
namespace {

std::array<double, 3> unitVector(const std::array<double, 3>& v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

// Exact decimal text for MathEval expressions.
std::string exact(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return "(" + os.str() + ")";
}

double sizeOf(const SizeRefinement& r, double d) {
  return r.fineSize + (r.growthRate - 1.0) * std::max(0.0, d - r.fineDistance);
}

}  // namespace

double refinementDistance(const SizeRefinement& r, const double x[3]) {
  const auto u = unitVector(r.direction);
  const double p[3] = {x[0] - r.point[0], x[1] - r.point[1], x[2] - r.point[2]};
  if (r.kind == SizeRefinement::Kind::Plane) return std::abs(p[0] * u[0] + p[1] * u[1] + p[2] * u[2]);
  const double c[3] = {p[1] * u[2] - p[2] * u[1], p[2] * u[0] - p[0] * u[2], p[0] * u[1] - p[1] * u[0]};
  return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}

double gradedSizeAt(const GradedSize& s, const double x[3]) {
  double h = s.maxSize;
  for (const auto& r : s.refinements) h = std::min(h, sizeOf(r, refinementDistance(r, x)));
  return h;
}

double smallestSize(const GradedSize& s) {
  double h = s.maxSize;
  for (const auto& r : s.refinements) h = std::min(h, r.fineSize);
  return h;
}

double estimatedTetCount(const GradedSize& s, const double lo[3], const double hi[3]) {
  constexpr int n = 24;
  const double d[3] = {(hi[0] - lo[0]) / n, (hi[1] - lo[1]) / n, (hi[2] - lo[2]) / n};
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double x[3] = {lo[0] + (i + 0.5) * d[0], lo[1] + (j + 0.5) * d[1], lo[2] + (k + 0.5) * d[2]};
        const double h = gradedSizeAt(s, x);
        sum += 6.0 / (h * h * h);
      }
  return sum * d[0] * d[1] * d[2];
}

void installGmshSizeField(const GradedSize& s, const double origin[3], double unit) {
  namespace field = gmsh::model::mesh::field;
  gmsh::option::setNumber("Mesh.MeshSizeMin", smallestSize(s) / unit);
  gmsh::option::setNumber("Mesh.MeshSizeMax", s.maxSize / unit);
  if (s.refinements.empty()) return;
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  std::vector<double> thresholds;
  for (const auto& r : s.refinements) {
    // The distance in scaled coordinates: point and distances divided by unit, the direction unchanged.
    const auto u = unitVector(r.direction);
    const std::string px = "(x-" + exact((r.point[0] - origin[0]) / unit) + ")";
    const std::string py = "(y-" + exact((r.point[1] - origin[1]) / unit) + ")";
    const std::string pz = "(z-" + exact((r.point[2] - origin[2]) / unit) + ")";
    std::string expr;
    if (r.kind == SizeRefinement::Kind::Plane) {
      expr = "Fabs(" + px + "*" + exact(u[0]) + "+" + py + "*" + exact(u[1]) + "+" + pz + "*" + exact(u[2]) + ")";
    } else {
      auto term = [&](const std::string& a, double ub, const std::string& b, double ua) {
        return "(" + a + "*" + exact(ub) + "-" + b + "*" + exact(ua) + ")^2";
      };
      expr = "Sqrt(" + term(py, u[2], pz, u[1]) + "+" + term(pz, u[0], px, u[2]) + "+" + term(px, u[1], py, u[0]) + ")";
    }
    const int distance = field::add("MathEval");
    field::setString(distance, "F", expr);
    const int threshold = field::add("Threshold");
    field::setNumber(threshold, "InField", distance);
    field::setNumber(threshold, "SizeMin", r.fineSize / unit);
    field::setNumber(threshold, "SizeMax", s.maxSize / unit);
    field::setNumber(threshold, "DistMin", r.fineDistance / unit);
    field::setNumber(threshold, "DistMax", (r.fineDistance + (s.maxSize - r.fineSize) / (r.growthRate - 1.0)) / unit);
    field::setNumber(threshold, "Sigmoid", 0);
    field::setNumber(threshold, "StopAtDistMax", 0);
    thresholds.push_back(threshold);
  }
  const int minimum = field::add("Min");
  field::setNumbers(minimum, "FieldsList", thresholds);
  field::setAsBackgroundMesh(minimum);
}

}  // namespace hotm
