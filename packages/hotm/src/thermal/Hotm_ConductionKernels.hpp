#pragma once
// The conduction part of the thermal Jacobian applied through the material points' supports (no matrix):
//
//   y += sum_p w_p G_p^T (G_p x),   G_p = [grad N_b(x_p)]_b (3 x n_p),   w_p = V_p k_p,
//
// over a rank's points, x and y indexed by overlap-local node, on the connectivity's double gradients (28 bytes per
// support entry: 3 doubles and an index): the reference version, "Matrix-Free Gradients" = "Double". The default
// compressed copy is thermal/Hotm_CompressedGradients. Each point's gradient of x is summed in the order of its
// support (increasing global id) with four partial sums per component, ((s0 + s1) + (s2 + s3)), so it does not
// depend on the partition; the scatter into y runs over the points in their local order.
#include <cstdint>
#include <vector>

namespace hotm {

// y += sum_p w_p G_p^T G_p x (y is not zeroed). nodes: the overlap-local node of each support entry.
void conductionApply(const std::int64_t* off, std::size_t np, const int* nodes, const double* G, const double* w,
                     const double* x, double* y);
// diag[a] += sum_p w_p |grad N_a(x_p)|^2.
void conductionDiagonal(const std::int64_t* off, std::size_t np, const int* nodes, const double* G, const double* w,
                        double* diag);
// The non-symmetric Jacobian on the double gradients: the integration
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
};
void conductionApplyGeneral(const std::int64_t* off, std::size_t np, const int* nodes, const double* G,
                            const double* w, const JacobianExtras& ex, const double* x, double* y);
// diag[a] += sum_p grad~N_a(x_p) . (w_p grad N_a(x_p) + sigma_p N_a(x_p)).
void conductionDiagonalGeneral(const std::int64_t* off, std::size_t np, const int* nodes, const double* G,
                               const double* w, const JacobianExtras& ex, double* diag);

}  // namespace hotm
