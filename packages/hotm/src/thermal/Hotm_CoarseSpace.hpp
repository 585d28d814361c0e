#pragma once
// The coarse level of the integration correction's two-level preconditioner (thermal/Hotm_IntegrationCorrection).
//
// The correction solves (M_L - M_C) xi = r, a mass-weighted graph Laplacian whose condition number grows like
// (L/h)^2: Jacobi-preconditioned CG needs O(L/h) iterations (62 at 211k nodes, L/h ~ 100). Adding a coarse
// correction on aggregates, M^-1 = D^-1 + P A_c^-1 P^T (additive two-level Schwarz; P the piecewise-constant
// prolongation from aggregates to nodes), removes the low modes, which Jacobi cannot reach:
//   - aggregates: the cells of a global grid of size H (a few node spacings) over the nodes' reference positions,
//     numbered the same on every rank;
//   - A_c = P^T (M_L - M_C) P, from the points: A_c[I][J] = -sum_p V_p n_I(p) n_J(p) for I != J, with
//     n_I(p) = sum of N_a(x_p) over the support nodes a in aggregate I; its diagonal from the zero row sums (A_c
//     keeps the constants in its null space, as the fine operator does). Couplings between cells more than two
//     cells apart (supports wider than 2 H) are left out, which keeps A_c a graph Laplacian;
//   - A_c is summed over the ranks and factored (sparse LDL^T) on every rank: each application is one allreduce
//     of 3 values per aggregate. Its null space (the constants of each connected component) is handled by pinning
//     one aggregate per component and projecting the constants out of the coarse right-hand side and solution, so
//     the coarse level adds no constant to xi (which the corrected gradients cancel anyway) and stays symmetric.
#include <iostream>  // Eigen/MetisSupport uses std::cerr without including it
#include <Eigen/MetisSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/Hotm_Types.hpp"

namespace hotm {

struct LocalDiscretization;
class MeshfreeConnectivity;

// The aggregates shared by the coarse levels: the cells of a global grid of size H over the nodes' reference
// positions that hold an owned node of some rank, numbered the same on every rank (by sorted cell key).
struct AggregateGrid {
  double H = 0;               // cell size (m)
  double lo[3] = {0, 0, 0};   // the grid's origin (m)
  std::int64_t n[3] = {1, 1, 1};
  std::vector<long long> cellKey;     // per aggregate, sorted: i + nx (j + ny k)
  std::vector<int> cell;              // per aggregate, its cell's i, j, k
  std::vector<int> ownedAggregate;    // per owned node
  std::vector<int> overlapAggregate;  // per overlap node
  int numAggregates() const { return static_cast<int>(cellKey.size()); }
  int indexOf(long long key) const {
    return static_cast<int>(std::lower_bound(cellKey.begin(), cellKey.end(), key) - cellKey.begin());
  }
};

// Collective. cellFactor: H in mean nodal spacings (d.mpSpacing), enlarged until the grid has at most
// maxAggregates cells.
AggregateGrid buildAggregateGrid(const LocalDiscretization& d, double cellFactor, int maxAggregates);

class AggregationCoarseSpace {
 public:
  // Collective. cellFactor: the cell size H in mean nodal spacings; the grid is coarsened so that at most
  // maxAggregates cells are in use.
  void build(const LocalDiscretization& d, const MeshfreeConnectivity& c, double cellFactor, int maxAggregates);
  // Collective. Z += P A_c^-1 P^T R, column by column (R, Z on the owned node map, the same number of columns).
  void apply(const mv_t& R, mv_t& Z) const;
  int numAggregates() const { return static_cast<int>(cellKey_.size()); }
  // The aggregate of each owned node (0 .. numAggregates() - 1).
  const std::vector<int>& ownedAggregate() const { return ownedAggregate_; }
  // Point-pair couplings left out (cells more than two apart), summed over the ranks.
  long long droppedCouplings() const { return dropped_; }

 private:
  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  std::vector<int> ownedAggregate_;  // per owned node
  std::vector<long long> cellKey_;  // per aggregate, sorted: i + nx (j + ny k)
  long long dropped_ = 0;
  std::vector<int> component_;        // per aggregate, its connected component
  std::vector<int> componentSize_;    // aggregates per component
  std::vector<bool> pinned_;          // one aggregate per component: row and column of the identity
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::MetisOrdering<int>> factor_;  // nested dissection
};

}  // namespace hotm
