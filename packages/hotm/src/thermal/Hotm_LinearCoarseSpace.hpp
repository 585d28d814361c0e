#pragma once
// The coarse level of the symmetric correction's two-level preconditioner (thermal/Hotm_SymmetricCorrection).
//
// The symmetric correction solves L xi = r, where per point L_p = V_p (D - D Phi_p (Phi_p^T D Phi_p)^-1 Phi_p^T D)
// (D = diag N(x_p), Phi_p the point's constants and linear functions): u^T L u is the N-weighted misfit of u to
// its local linear fit, about h^4 |grad grad u|^2, so L behaves like a fourth-order operator, its condition
// number grows like (L/h)^4 and Jacobi-CG needs O((L/h)^2) iterations (1,089 at 211k nodes). Its null space is
// the linear fields. A coarse level that holds them and the smooth modes next to them is the piecewise-linear
// one:
//   - aggregates: the cells of thermal/Hotm_CoarseSpace's AggregateGrid;
//   - four functions per aggregate I on its nodes a: 1 and (x_a - c_I) / H (c_I the centroid of its nodes'
//     current positions), so every global linear field is in the coarse space;
//   - A_c = P^T L P exactly (Galerkin), from the points: with B_I = sum_{a in I} N_a phi_a phi_a^T,
//     w_I = sum_{a in I} N_a phi_a and Y_I = sum_{a in I} N_a (x_a - xbar_p) phi_a^T,
//       block (I, J) += V_p [delta_IJ B_I - w_I w_J^T - Y_I^T C_p^-1 Y_J];
//   - A_c is symmetric positive semi-definite and singular: its null space holds the linear fields on each
//     connected component of the aggregates. They are projected out of the coarse right-hand side and solution
//     (so the coarse level adds no linear field to xi, which the corrected gradients cancel anyway); one
//     aggregate per component is pinned (its four functions held at zero), which removes the null space
//     exactly, and the rest is factored (sparse LDL^T, on every rank) with a relative 1e-9 added to its
//     diagonal against aggregates whose nodes barely span 3D.
// The preconditioner is additive: M^-1 = D^-1 + P A_c^-1 P^T (symmetric, so CG applies).
#include <iostream>  // Eigen/MetisSupport uses std::cerr without including it
#include <Eigen/MetisSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <vector>

#include "core/Hotm_Types.hpp"

namespace hotm {

struct LocalDiscretization;
class MeshfreeConnectivity;

class LinearAggregationCoarseSpace {
 public:
  // Collective. xbar (3 per point) and cinv (9 per point, C_p^-1 row-major) are the points' frames on the
  // connectivity c's current positions. cellFactor: the cell size in mean nodal spacings; the grid is coarsened
  // until at most maxAggregates cells are in use and no support spans more than two cells each way.
  void build(const LocalDiscretization& d, const MeshfreeConnectivity& c, const double* xbar, const double* cinv,
             double cellFactor, int maxAggregates);
  // Collective. Z += P A_c^-1 P^T R, column by column (R, Z on the owned node map, the same number of columns).
  void apply(const mv_t& R, mv_t& Z) const;
  int numAggregates() const { return na_; }
  // Restart state: appends to `global` (rank-independent: sizes, components, pins, null basis and the factored
  // matrix) and sets `nodal` to 4 values per owned node (aggregate, phi); load reads `global` from `offset` and
  // factors the same matrix again, which gives the same factor bit for bit.
  void save(std::vector<double>& global, std::vector<double>& nodal) const;
  void load(const LocalDiscretization& d, const std::vector<double>& global, std::size_t offset, const std::vector<double>& nodal);
  double cellSize() const { return H_; }

 private:
  void factor();  // factor_ of matrix_
  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  int na_ = 0;
  double H_ = 0;
  std::vector<int> ownedAggregate_;  // per owned node
  std::vector<double> ownedPhi_;     // 3 per owned node: (x_a - c_I) / H
  std::vector<int> component_;       // per aggregate, its connected component
  int numComponents_ = 0;
  std::vector<double> null_;         // 4 per coarse function: the orthonormal null basis of each component
  std::vector<char> pinned_;         // per aggregate: the one per component whose functions are held at zero
  Eigen::SparseMatrix<double> matrix_;  // the lower triangle factored (kept for the restart state)
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::MetisOrdering<int>> factor_;
};

}  // namespace hotm
