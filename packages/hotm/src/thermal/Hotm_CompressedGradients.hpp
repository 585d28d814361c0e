#pragma once
// The matrix-free conduction Jacobian on a compressed copy of the LME gradients (the default "Matrix-Free
// Gradients" = "Compressed"; thermal/Hotm_ConductionKernels has the reference version on the double gradients):
//
//   y_a += sum_p T_pa . v_p,   v_p = w_p G_p x (+ sigma_p sum_b N_b(x_p) x_b, the k'(T) term),
//
// with the test gradients T = G (symmetric) or the corrected ones of the integration correction,
// grad~N_a(x_p) = grad N_a(x_p) + N_a(x_p) (xi_a - xibar_p) (non-symmetric).
//
// Numbers. Per point and component an int32 mantissa per entry and one double scale (max |G| / 2^30): each entry
// is exact to 2^-31 of the point's largest component (single precision would give 2^-24 of each entry, about 30
// times more on the large entries, which carry the sum). The largest mantissa of each point and component takes
// the closure, so the mantissas sum to zero exactly: the operator still maps a constant field to zero (and, with
// the corrected test gradients, its columns still sum to zero: energy is conserved). The corrected gradients are
// compressed the same way with their own scales. This operator is used inside the Krylov solver only; the
// residual, and so Newton's convergence test, stays in double.
//
// Layout, for memory bandwidth (the product reads every byte once and does little arithmetic on it):
// - Entries in groups of four, one group = the four x mantissas, the four y, the four z, [the corrected x, y, z,]
//   then four 16-bit node indices: 56 bytes (104 with the corrected gradients), one stream for the hardware
//   prefetcher (with four separate arrays this VM streams half as fast). A point's last group is padded with zero
//   entries.
// - Blocks of consecutive points (at most blockPoints, and at most 65,536 distinct nodes): the node index of an
//   entry is its place in its block's node list, so the product gathers x into a block buffer and accumulates y
//   in another, both in L1/L2, and adds the buffer into y once per block node.
// Each point's gradient of x is summed in the order of its support with four partial sums per component (lane u
// of a group), ((s0 + s1) + (s2 + s3)): it does not depend on the partition. An AVX2/FMA kernel is chosen at run
// time (__builtin_cpu_supports; the same sums in the same order, with fused multiply-adds), a portable one
// otherwise.
#include <cstdint>
#include <vector>

#include "thermal/Hotm_ConductionKernels.hpp"
#include "thermal/Hotm_PointBlocks.hpp"

namespace hotm {

// The kernel in use, "avx2" or "portable"; conductionKernelForcePortable(true) selects the portable one (tests).
const char* conductionKernelName();
void conductionKernelForcePortable(bool portable);

class CompressedGradients {
 public:
  // The inputs of the corrected test gradients: N (one per entry), xi (3 per node), xibar (3 per point).
  struct Correction {
    const double* N = nullptr;
    const double* xi = nullptr;
    const double* xibar = nullptr;
  };
  // The copy of np points with entry offsets off, gradients G (3 per entry) and overlap-local nodes; with corr,
  // also the corrected test gradients; with N, the shape functions in single precision (for the k'(T) term).
  void assign(const std::int64_t* off, std::size_t np, const double* G, const int* nodes,
              const Correction* corr = nullptr, const double* N = nullptr);
  // Adds the shape functions to an existing copy (same connectivity).
  void assignShape(const double* N);

  // y += sum_p w_p G_p^T G_p x (symmetric; also on a copy with corrected gradients).
  void apply(const double* w, const double* x, double* y) const;
  // The non-symmetric Jacobian above: the corrected test gradients when ex.xi and ex.xibar are set (the copy must
  // have them), the k'(T) term when ex.sigma is (the copy must have the shape functions). ex.N is not used.
  void applyGeneral(const double* w, const JacobianExtras& ex, const double* x, double* y) const;
  // diag[a] += sum_p w_p |G_pa|^2, and the general one: sum_p T_pa . (w_p G_pa + sigma_p N_pa).
  void diagonal(const double* w, double* diag) const;
  void diagonalGeneral(const double* w, const JacobianExtras& ex, double* diag) const;

  bool hasCorrected() const { return corrected_; }
  bool hasShape() const { return n_.size() == 4 * groups(); }
  std::size_t numPoints() const { return np_; }
  std::size_t numBlocks() const { return blocks_.numBlocks(); }
  std::size_t bytes() const;
  // Entry i of point p (tests): mantissa of component k (0-2, 3-5 the corrected ones) and its scale.
  std::int32_t mantissa(std::size_t p, std::size_t i, int k) const;
  double scale(std::size_t p, int k) const { return (k < 3 ? scale_[3 * p + k] : tscale_[3 * p + k - 3]); }

  std::size_t blockPoints = 1024;  // at most this many points per block (tests use fewer)

  // Words (int32) per group without and with the corrected gradients.
  static constexpr int kStride = 14, kStrideCorrected = 26;

 private:
  std::size_t groups() const { return group_.empty() ? 0 : static_cast<std::size_t>(group_.back()); }
  int stride() const { return corrected_ ? kStrideCorrected : kStride; }
  std::size_t np_ = 0;
  bool corrected_ = false;
  std::vector<std::int64_t> off_;    // np + 1: the entry offsets
  std::vector<std::int64_t> group_;  // np + 1: the first group of each point
  std::vector<std::int32_t> data_;   // stride() words per group
  std::vector<double> scale_, tscale_;  // 3 per point
  std::vector<float> n_;             // 4 per group (padding 0), with the shape functions
  PointBlocks blocks_;
  // Scratch of assign, kept.
  std::vector<double> corrected_g_;
};

}  // namespace hotm
