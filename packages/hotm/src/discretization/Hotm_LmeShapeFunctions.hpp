#pragma once
// Local maximum-entropy (LME) shape functions (Arroyo & Ortiz, IJNME 65:2167-2202, 2006), the approximation of the
// optimal-transportation meshfree (OTM/HOTM) method: nodal fields are interpolated to a material point x by
//   u(x) = sum_a p_a(x) u_a over the nodes a within the cut-off radius of x.
//
// Math. With d_a = x - x_a and locality beta = gamma / h^2 (h: nodal spacing at x),
//   p_a(x) = exp(-beta |d_a|^2 + lambda . d_a) / Z(x, lambda),   Z = sum_b exp(-beta |d_b|^2 + lambda . d_b),
// where lambda*(x) minimises the strictly convex log Z(x, .) (x inside the convex hull of its nodes). Then
//   r(lambda) = d log Z / d lambda = sum_a p_a d_a              (r = 0 <=> linear reproduction sum p_a x_a = x),
//   J(lambda) = d r / d lambda     = sum_a p_a d_a (x) d_a - r (x) r,
// and Newton's method lambda <- lambda - J^{-1} r converges quadratically. With beta held constant in space,
//   grad p_a = -p_a J^{-1} d_a,
// which satisfies sum_a grad p_a = 0 and sum_a x_a (x) grad p_a = I exactly when r = 0. The code evaluates it as
// -p_a J^{-1} (d_a - r), identical at the solution, for which both identities hold to round-off even at the
// finite Newton residual (otherwise their error is O(|r| |x|), large for points far from the origin).
// gamma -> infinity gives the Delaunay (linear FE) interpolant; p_a >= 0 always; on a face of the convex hull only
// the nodes of that face keep a nonzero weight (weak Kronecker-delta property).
//
// Support: nodes with exp(-beta |d_a|^2) < Tol0 are dropped, i.e. the cut-off radius is
//   r_c = sqrt(-ln Tol0 / beta) = h sqrt(-ln Tol0 / gamma)
// (not sqrt(-ln(Tol0/beta)), a dimensionally wrong variant found in a public code).
//
// Implementation. Newton works in units of h (d/h, lambda h), so tolerances and the Hessian are O(1). Each Newton
// pass costs one exp() per neighbour, which dominates; the passes run over padded structure-of-arrays buffers with
// a vectorised exp (2 doubles per SSE2 register, 4 with AVX; an AVX2 + FMA copy of the kernel is chosen at run
// time, see LmeKernelVariant), and once the step is small (|dlambda . d| <= 1/32 for
// every node) the weights are updated multiplicatively, p_a <- p_a exp(dlambda . d_a), with a short Taylor series
// that is exact to round-off. Far from the solution the step is damped by a backtracking (Armijo) line search on
// log Z; if J is numerically singular it is regularised to J + |r| I. A point outside the convex hull of its nodes
// has no minimiser (lambda diverges); this is detected from a separating direction (every d_a . r > 0) or from
// |lambda| growing without bound, and reported, never returned as NaN.
//
// Cost (drivers/hotm_bench_lme: tet-barycentre material points, ~86 nodes each at gamma = 1.8, one core of a noisy
// VM; docs/meshfree.md, Measured cost): baseline kernel 0.8 us per point for a warm start at unchanged positions
// (one pass), 1.2-1.3 us after a 1e-3 h motion (two Newton steps), 1.6-1.9 us cold; the AVX2 + FMA kernel about
// 1.6 times less.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hotm {

struct LmeParameters {
  double gamma = 1.8;               // locality: beta = gamma / h^2 (typical range 0.8 .. 4)
  double supportTolerance = 1e-6;   // Tol0: nodes with exp(-beta r^2) < Tol0 get p = 0; 0 keeps every node
  double newtonTolerance = 1e-12;   // converged when |r| <= newtonTolerance * h
  int maxNewtonIterations = 50;
};

// Throws std::invalid_argument for gamma <= 0, Tol0 outside [0, 1), tolerance <= 0 or negative iterations.
void validate(const LmeParameters& params);

enum class LmeStatus : std::uint8_t {
  Converged = 0,
  NotConverged,        // iteration or line-search limit reached; p_a usable but |r| > tolerance
  OutsideConvexHull,   // lambda diverges: x is not inside the convex hull of its active nodes
  TooFewNeighbors,     // fewer than 4 active nodes
  SingularHessian,     // converged but J is singular (e.g. coplanar nodes): gradients unavailable
  InvalidInput         // h <= 0 or a non-finite coordinate
};
const char* toString(LmeStatus status);

// The point kernel is compiled twice: for the project's target (baseline: SSE2 at the default x86-64, AVX if the
// project is built for it) and, with GCC on x86-64, for AVX2 + FMA (Hotm_LmeKernelAvx2.cpp). The AVX2 one is used
// if the CPU supports it, unless the environment variable HOTM_LME_KERNEL=baseline says otherwise (read once, at
// the first evaluation). Both give the same shape functions to round-off (the FMA one rounds differently).
enum class LmeKernelVariant : std::uint8_t { Auto = 0, Baseline, Avx2 };
const char* toString(LmeKernelVariant variant);
// Auto and Baseline are always available; Avx2 if compiled and supported by this CPU.
bool lmeKernelAvailable(LmeKernelVariant variant);
// Selects the kernel for all later evaluations (tests, benchmarks; not while another thread evaluates). Auto
// restores the default choice. Returns false, changing nothing, if the variant is not available.
bool selectLmeKernel(LmeKernelVariant variant);
LmeKernelVariant selectedLmeKernel();   // Baseline or Avx2

// Doubles per SIMD register in the selected kernel: 2 (SSE2, default x86-64), 4 (AVX2 kernel or AVX builds), 1
// (fallback).
int lmeVectorLanes();

// beta = gamma / h^2.
double lmeBeta(double h, const LmeParameters& params);
// Cut-off radius h sqrt(-ln Tol0 / gamma); +infinity for Tol0 = 0.
double cutoffRadius(double h, const LmeParameters& params);

struct LmeResult {
  LmeStatus status = LmeStatus::InvalidInput;
  int iterations = 0;      // accepted Newton steps
  double residual = 0.0;   // |r| / h at return
};

// Scratch buffers of the kernel; grows to the largest neighbour count seen, so evaluations allocate nothing once
// it is large enough. One workspace per thread.
class LmeWorkspace {
 public:
  void reserve(std::size_t maxNeighbors);
  std::size_t capacity() const { return capacity_; }
  double* data() { return buffer_.data(); }

 private:
  std::vector<double> buffer_;
  std::size_t capacity_ = 0;
};

// Evaluates the shape functions at x (3 doubles) with the given spacing h for numNodes nodes whose coordinates
// are nodeCoords[3a .. 3a+2].
//   lambda (3 doubles, units 1/length): in = warm start (non-finite input is replaced by 0), out = solution.
//   shape (numNodes): p_a.  gradient (3 numNodes, may be nullptr): grad p_a, x y z per node.
// On any status other than Converged/NotConverged the gradient is set to 0; on TooFewNeighbors/InvalidInput
// also p_a = 0 and lambda is left unchanged; on OutsideConvexHull p_a is the last iterate and lambda is reset to 0.
LmeResult evaluateLme(const double* x, double h, const double* nodeCoords, int numNodes,
                      const LmeParameters& params, double* lambda, double* shape, double* gradient,
                      LmeWorkspace& workspace);

// Convenience overload that allocates its own workspace (tests, one-off evaluations).
LmeResult evaluateLme(const double* x, double h, const double* nodeCoords, int numNodes,
                      const LmeParameters& params, double* lambda, double* shape, double* gradient = nullptr);

struct LmeBatchStatistics {
  std::int64_t numPoints = 0;
  std::int64_t converged = 0, notConverged = 0, outsideConvexHull = 0, tooFewNeighbors = 0, singularHessian = 0,
               invalidInput = 0;
  std::int64_t totalIterations = 0;
  int maxIterations = 0;
  bool allConverged() const { return converged == numPoints; }
  double meanIterations() const { return numPoints > 0 ? double(totalIterations) / double(numPoints) : 0.0; }
};

// Batch evaluation over material points p = 0 .. numPoints-1 with CSR neighbour lists (Hotm_NeighborSearch):
// the nodes of p are indices[offsets[p] .. offsets[p+1]), coordinates in nodeCoords (3 per node).
//   pointCoords: 3 per point; spacing: h per point; lambda: 3 per point, in/out (warm start).
//   shape: offsets[numPoints] entries, aligned with indices; gradient: 3 per entry (nullptr: not computed).
//   iterations, status: one per point, each may be nullptr.
LmeBatchStatistics evaluateLmeBatch(const LmeParameters& params, std::size_t numPoints, const double* pointCoords,
                                    const double* spacing, const double* nodeCoords, const std::int64_t* offsets,
                                    const std::int32_t* indices, double* lambda, double* shape, double* gradient,
                                    int* iterations = nullptr, LmeStatus* status = nullptr);

// Nodal spacing h for beta = gamma / h^2, one value per material point:
//   h_a = mean distance from node a to its kNode nearest other nodes (exactly the lattice spacing for a cubic
//         lattice and kNode = 6; close to the typical edge length of a tet mesh),
//   h_p = mean of h_a over the kPoint nodes nearest to x_p (for a material point at a tet barycentre and
//         kPoint = 4, these are normally the vertices of its tetrahedron).
// A per-node measure is used because the distance from x_p itself to its nodes depends on where x_p sits in the
// element, while beta should only reflect the local node density.
void computeLmeSpacing(const double* pointCoords, std::size_t numPoints, const double* nodeCoords,
                       std::size_t numNodes, double* spacing, int kNode = 6, int kPoint = 4);

}  // namespace hotm
