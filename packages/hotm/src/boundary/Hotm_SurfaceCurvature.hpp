#pragma once
// Curvature of the discrete surface at each owned surface node, from its surface neighbourhood
// (boundary/Hotm_SurfaceNeighbourhood.hpp). The result is the sum of the principal curvatures
// K = kappa_1 + kappa_2 (1/m), positive where the body is convex (a ball of radius R: K = 2/R), so that the
// Laplace pressure is sigma K whatever the sign convention of the paper's kappa.
//
// Two methods (docs/free_surface.md compares them on spheres):
//  - NormalCurvatures: the paper's eq. 59 (after Dong & Wang 2005): each neighbour b gives the normal curvature
//    k_b = (x_b - x_a) . (n_b - n_a) / |x_b - x_a|^2 in the tangent direction t_b of x_b - x_a; Euler's formula
//    k(t) = A t_u^2 + 2 B t_u t_v + C t_v^2 is fitted by least squares, K = A + C.
//  - QuadricFit: the height of the neighbours over the node's tangent plane, w = a u^2 + b u v + c v^2 + d u + e v,
//    fitted by least squares; the normal is refitted from (d, e) and the fit repeated once in the new frame;
//    K = -2 (a + c) at zero slope (the graph's mean curvature formula is used). Uses positions only, so the
//    error of the averaged vertex normals does not enter the curvature.
//  - SphericalQuadric: the quadric fit with u^2 + w^2/2 and v^2 + w^2/2 in place of u^2 and v^2: the implicit
//    quadric a (u^2 + w^2/2) + b u v + c (v^2 + w^2/2) + d u + e v = w contains every sphere through the node, so
//    a sphere's curvature is fitted exactly (the plain quadric's error there is the sphere's quartic term,
//    ~(d/R)^2), while on other surfaces it differs from the plain fit by O(r^4) and converges alike.
#include <vector>

#include "boundary/Hotm_SurfaceNeighbourhood.hpp"
#include "boundary/Hotm_SurfaceState.hpp"

namespace hotm {

enum class CurvatureMethod { NormalCurvatures, QuadricFit, SphericalQuadric };

struct CurvatureResult {
  std::vector<double> K;       // per surface node (1/m); 0 where the neighbourhood is too small to fit
  std::vector<double> normal;  // 3 per surface node: the refitted unit normal (QuadricFit) or the cloud's
  long long tooFew = 0;        // nodes with fewer neighbours than the fit needs (3, or 5 for QuadricFit)
};

CurvatureResult surfaceCurvature(const SurfaceState& s, const SurfaceNeighbourhood& nb, CurvatureMethod method);

}  // namespace hotm
