#pragma once
// Graded element sizes for the generated meshes: fine near planes or lines, growing with the distance from them,
// capped at a maximum size. Refinement k prescribes
//   h_k(d) = fine_k                                for d <= D_k (its fine zone),
//   h_k(d) = fine_k + (g_k - 1) (d - D_k)          beyond,
// d the distance from its plane or line and g_k its growth rate: the continuous form of "each element g_k times
// the size of its neighbour nearer the target" (an element of size h at distance d is followed by one of size
// h + (g - 1) h at d + h). The size is h(x) = min(maxSize, min_k h_k(d_k(x))). Gmsh gets it as one Threshold field
// per refinement (linear between DistMin = D_k and DistMax = D_k + (maxSize - fine_k)/(g_k - 1)) on a MathEval
// distance, combined by a Min field, as the background mesh. All lengths in m.
#include <array>
#include <string>
#include <vector>

namespace hotm {

struct SizeRefinement {
  enum class Kind { Plane, Line };
  Kind kind = Kind::Plane;
  std::array<double, 3> point{};      // a point of the plane or line (m)
  std::array<double, 3> direction{};  // the plane's normal or the line's direction (normalised on use)
  double fineSize = 0;                // m, the element size on the target
  double fineDistance = 0;            // m, the size stays fineSize up to this distance
  double growthRate = 1.3;            // > 1: neighbouring elements' size ratio away from the target
};

struct GradedSize {
  double maxSize = 0;                       // m, the cap (and the size everywhere without refinements)
  std::vector<SizeRefinement> refinements;  // none: uniform maxSize
};

// Distance of x from the refinement's plane or line (m).
double refinementDistance(const SizeRefinement& r, const double x[3]);
// h(x) as above (m).
double gradedSizeAt(const GradedSize& s, const double x[3]);
// The smallest size anywhere: min(maxSize, fine_k).
double smallestSize(const GradedSize& s);
// Estimate of the tetrahedra in the box [lo, hi]: 6/h^3 integrated by the midpoint rule on a 24^3 grid.
double estimatedTetCount(const GradedSize& s, const double lo[3], const double hi[3]);

// Inside a Gmsh session whose model is built in scaled coordinates x_s = (x - origin) / unit: defines the fields
// and makes them the background mesh; sets Mesh.MeshSizeMin/Max to the size range and switches off the sizes
// extended from the boundary (which would otherwise spread the fine size inwards).
void installGmshSizeField(const GradedSize& s, const double origin[3], double unit);

}  // namespace hotm
