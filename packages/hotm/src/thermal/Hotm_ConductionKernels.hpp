#pragma once
// The conduction part of the thermal Jacobian applied through the material points' supports (no matrix):
//
//   y += sum_p w_p G_p^T (G_p x),   G_p = [grad N_b(x_p)]_b (3 x n_p),   w_p = V_p k_p,
//
// over a rank's points, x and y indexed by overlap-local node. Two versions:
// - double: the connectivity's gradients as they are (28 bytes per support entry: 3 doubles and an index);
// - compressed: a copy of the gradients in 32-bit fixed point, per point and component an int32 mantissa per
//   entry and one double scale (max |G| / 2^30), summed in double: 16 bytes per support entry with the index.
//   The absolute error of an entry is at most 2^-31 of the point's largest gradient component (single precision
//   would give 2^-24 of each entry, about 30 times more on the large entries, which carry the sum). The largest
//   mantissa of each point and component is adjusted so that the mantissas sum to zero exactly: the operator still
//   maps a constant field to zero, as the LME gradients do (sum_b grad N_b = 0). It is symmetric positive
//   semi-definite like the exact one (it is sum_p w_p Gc_p^T Gc_p).
//   This is the operator used inside the Krylov solver only; the residual, and so Newton's convergence test,
//   stays in double.
// In both, each point's gradient of x is summed in the order of its support (increasing global id) with four
// partial sums per component, ((s0 + s1) + (s2 + s3)), so it does not depend on the partition; the scatter into y
// runs over the points in their local order. The compressed version has an AVX2/FMA kernel chosen at run time
// (__builtin_cpu_supports; the same sums in the same order, with fused multiply-adds) and a portable one.
#include <cstdint>
#include <vector>

namespace hotm {

struct CompressedGradients {
  std::vector<std::int32_t> q[3];  // per support entry, the mantissas of the x, y, z components of grad N_b(x_p)
  std::vector<double> scale;       // 3 per point: component k of entry e is q[k][e] * scale[3 p + k]
  // From the connectivity's gradients (3 doubles per entry), np points with entry offsets off; with diag, also
  // adds the diagonal as conductionDiagonal(off, np, nodes, *this, w, diag) does (the same sums).
  void assign(const std::int64_t* off, std::size_t np, const double* G, const int* nodes = nullptr,
              const double* w = nullptr, double* diag = nullptr);
  // The shape functions in single precision (for the non-symmetric kernel; empty otherwise).
  std::vector<float> n;
  void assignShape(const double* N, std::size_t entries);
  std::size_t bytes() const {
    return (q[0].capacity() + q[1].capacity() + q[2].capacity()) * sizeof(std::int32_t) + scale.capacity() * sizeof(double) +
           n.capacity() * sizeof(float);
  }
};

// y += sum_p w_p G_p^T G_p x (y is not zeroed). nodes: the overlap-local node of each support entry.
void conductionApply(const std::int64_t* off, std::size_t np, const int* nodes, const double* G, const double* w,
                     const double* x, double* y);
void conductionApply(const std::int64_t* off, std::size_t np, const int* nodes, const CompressedGradients& g,
                     const double* w, const double* x, double* y);
// diag[a] += sum_p w_p |grad N_a(x_p)|^2 (of the compressed gradients for the second).
void conductionDiagonal(const std::int64_t* off, std::size_t np, const int* nodes, const double* G, const double* w,
                        double* diag);
void conductionDiagonal(const std::int64_t* off, std::size_t np, const int* nodes, const CompressedGradients& g,
                        const double* w, double* diag);
// The non-symmetric Jacobian on the double gradients (portable; the compressed version below): the integration
// correction's test gradients (thermal/Hotm_IntegrationCorrection) and/or the k'(T) term,
//   y_a += sum_p grad~N_a(x_p) . v_p,   v_p = w_p G_p x + sigma_p sum_b N_b(x_p) x_b,
//   grad~N_a(x_p) = grad N_a(x_p) + N_a(x_p) (xi_a - xibar_p),
// sigma_p = V_p k'(T_p) grad T_p (3 per point). xi (3 per overlap node) and xibar (3 per point) both null: no
// correction; sigma null: no k'(T) term.
struct JacobianExtras {
  const double* N = nullptr;      // shape functions, one per support entry
  const double* xi = nullptr;
  const double* xibar = nullptr;
  const double* sigma = nullptr;
  std::size_t numNodes = 0;       // overlap nodes (the length of x and y): the compressed kernel's scratch
};
void conductionApplyGeneral(const std::int64_t* off, std::size_t np, const int* nodes, const double* G,
                            const double* w, const JacobianExtras& ex, const double* x, double* y);
// The same with the compressed gradients and their single-precision shape functions (g.n, from assignShape);
// ex.N is not used. AVX2 kernel where available, like conductionApply.
void conductionApplyGeneral(const std::int64_t* off, std::size_t np, const int* nodes, const CompressedGradients& g,
                            const double* w, const JacobianExtras& ex, const double* x, double* y);
// diag[a] += sum_p grad~N_a(x_p) . (w_p grad N_a(x_p) + sigma_p N_a(x_p)).
void conductionDiagonalGeneral(const std::int64_t* off, std::size_t np, const int* nodes, const double* G,
                               const double* w, const JacobianExtras& ex, double* diag);

// The compressed kernel in use, "avx2" or "portable"; conductionKernelForcePortable(true) selects the portable one
// (tests).
const char* conductionKernelName();
void conductionKernelForcePortable(bool portable);

}  // namespace hotm
