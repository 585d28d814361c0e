#pragma once
// The matrix-free conduction Jacobian on the LME gradients stored in factored form ("Matrix-Free Gradients" =
// "Factored"; the default is thermal/Hotm_CompressedGradients, faster here but 2.3 times the memory with the
// integration correction):
//
//   y_a += sum_p T_pa . v_p,   v_p = w_p G_p x (+ sigma_p sum_b N_b(x_p) x_b, the k'(T) term),
//
// T = G (symmetric) or the integration correction's test gradients T_pa = G_pa + N_pa (xi_a - xibar_p).
//
// Why it works. An LME gradient is its shape function times an affine function of the node's position,
//   grad N_a(x_p) = -N_a(x_p) J_p^-1 (x_a - x_p - r_p) / h^2   (discretization/Hotm_LmeKernel.inl),
// so G_pa = N_pa (A_p X_a + b_p) with one 3x4 matrix [A_p | b_p] per point (X_a the node's position relative to
// its block's centre). The copy keeps one number per support entry (N_pa, in double) instead of three
// (thermal/Hotm_CompressedGradients), and [A_p | b_p] per point (about 1 byte per entry):
//   G_p x = [A_p | b_p] s_p,          s_p = sum_a N_pa x_a (X_a, 1)           (4 numbers),
//   y_a  += (X_a, 1) . Y_a,           Y_a = sum_p N_pa [A_p | b_p]^T v_p      (4 numbers per block node),
// and the correction adds xi_a . Z_a, Z_a = sum_p N_pa v_p, and -N_pa xibar_p . v_p into Y's last number. The
// k'(T) term needs sum_b N_pb x_b, which is s_p's last number. So the copy does not depend on xi nor on sigma,
// and every variant reads 10 bytes per entry (the compressed copy reads 14, and 26 with the corrected test
// gradients). The price is arithmetic: a 4-wide (with the correction 8-wide) read-modify-write of the block
// buffer per entry, where the compressed product does a scalar one; on the benchmark machine the product is
// compute-bound and 1.2-1.4 times slower than the compressed one (docs/thermal.md, Benchmark).
//
// [A_p | b_p] is found by a weighted least-squares fit of G_pa on N_pa (X_a, 1) (in the point's own scaled
// coordinates), then checked: assign() returns false when some gradient differs from its fit by more than
// fitTolerance of the point's largest gradient (the caller then uses the compressed copy). For LME gradients the
// fit is exact to round-off (3e-15 in the unit test), so the operator matches the double one to round-off. It is
// used inside the Krylov solver only; the residual stays in double.
//
// Layout: groups of four entries, the four N then four 16-bit node offsets (40 bytes, one stream), and blocks of
// consecutive points with their node lists, as in the compressed copy (at most 16,384 nodes per block); the
// block buffers hold 4 doubles per node (8 with the correction). An AVX2/FMA kernel (AVX-512 for the corrected
// product where the CPU has it) is chosen at run time, a portable one otherwise (conductionKernelForcePortable).
#include <cstdint>
#include <vector>

#include "thermal/Hotm_ConductionKernels.hpp"
#include "thermal/Hotm_PointBlocks.hpp"

namespace hotm {

class FactoredGradients {
 public:
  // The copy of np points with entry offsets off, gradients G (3 per entry), shape functions N (1 per entry),
  // overlap-local nodes and the node positions X (3 per overlap node, those G was computed at). False if the
  // gradients are not of the LME form, or a support has more than kMaxBlockNodes nodes (the copy is then empty).
  bool assign(const std::int64_t* off, std::size_t np, const double* G, const double* N, const int* nodes,
              const double* X);

  // y += sum_p w_p G_p^T G_p x.
  void apply(const double* w, const double* x, double* y) const;
  // The non-symmetric Jacobian: the corrected test gradients when ex.xi and ex.xibar are set, the k'(T) term when
  // ex.sigma is. ex.N is not used (the copy has N).
  void applyGeneral(const double* w, const JacobianExtras& ex, const double* x, double* y) const;
  // diag[a] += sum_p T_pa . (w_p G_pa + sigma_p N_pa).
  void diagonal(const double* w, double* diag) const { diagonalGeneral(w, JacobianExtras(), diag); }
  void diagonalGeneral(const double* w, const JacobianExtras& ex, double* diag) const;

  bool empty() const { return np_ == 0 && group_.size() <= 1; }
  std::size_t numPoints() const { return np_; }
  std::size_t numBlocks() const { return blocks_.numBlocks(); }
  std::size_t bytes() const;  // the copy and the scratch it keeps
  // The largest relative fit residual of the last assign, and the point it was found at (-1: none).
  double fitError() const { return fitError_; }
  long long worstPoint() const { return worstPoint_; }
  // Entry i of point p as the copy holds it (tests): its shape function and gradient.
  double shape(std::size_t p, std::size_t i) const;
  void gradient(std::size_t p, std::size_t i, double* g) const;

  std::size_t blockPoints = 1024;    // at most this many points per block
  static inline bool allowAvx512 = true;  // the corrected product may use AVX-512 where the CPU has it (tests)
  double fitTolerance = 1e-9;        // relative to the point's largest gradient component
  static constexpr int kStride = 5;  // doubles per group: 4 shape functions, then 4 uint16 node offsets
  static constexpr std::size_t kMaxBlockNodes = 16384;  // the offsets 4 j fit in 16 bits

 private:
  void clear();
  std::size_t np_ = 0;
  std::vector<std::int64_t> group_;      // np + 1: the first group of each point
  std::vector<double> data_;             // kStride per group
  std::vector<double> rows_;             // 12 per point: [A_p | b_p], row-major
  PointBlocks blocks_;
  std::vector<double> blockX_;           // 4 per block node: its position relative to the block's centre, and 1
  double fitError_ = 0;
  long long worstPoint_ = -1;
};

}  // namespace hotm
