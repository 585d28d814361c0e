#include "thermal/Hotm_LinearCoarseSpace.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "thermal/Hotm_CoarseSpace.hpp"

namespace hotm {

namespace {
constexpr int kMaxReach = 2;  // cells each way a point's support may span before the grid is coarsened
constexpr double kRegularization = 1e-9;
}  // namespace

void LinearAggregationCoarseSpace::build(const LocalDiscretization& d, const MeshfreeConnectivity& c, const double* xbar,
                                         const double* cinv, double cellFactor, int maxAggregates) {
  comm_ = d.comm;
  const auto& comm = *d.comm;
  const LO no = d.numOwnedNodes, nl = d.numOverlapNodes();
  const auto& off = c.offsets();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  const double* X = c.nodePositions().data();
  const std::size_t np = c.numPoints();
  // The grid, coarsened until every support spans at most kMaxReach cells each way from any of its aggregates.
  AggregateGrid grid;
  int reach = 0;
  for (int attempt = 0;; ++attempt, cellFactor *= 1.5, maxAggregates = std::max(1, static_cast<int>(maxAggregates / 3.375))) {
    grid = buildAggregateGrid(d, cellFactor, maxAggregates);
    int mine = 0;
    for (std::size_t p = 0; p < np; ++p) {
      int lo[3] = {1 << 30, 1 << 30, 1 << 30}, hi[3] = {-(1 << 30), -(1 << 30), -(1 << 30)};
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
        const int I = grid.overlapAggregate[nodes[e]];
        for (int k = 0; k < 3; ++k) {
          lo[k] = std::min(lo[k], grid.cell[3 * I + k]);
          hi[k] = std::max(hi[k], grid.cell[3 * I + k]);
        }
      }
      for (int k = 0; k < 3; ++k) mine = std::max(mine, hi[k] - lo[k]);
    }
    Teuchos::reduceAll<int, int>(comm, Teuchos::REDUCE_MAX, 1, &mine, &reach);
    if (reach <= kMaxReach) break;
    if (attempt == 5)
      throw std::runtime_error("coarse space: a support spans " + std::to_string(reach) +
                               " aggregate cells even at cell size " + std::to_string(grid.H) + " m");
  }
  const int na = grid.numAggregates();
  na_ = na;
  H_ = grid.H;
  const int width = 2 * reach + 1, stencil = width * width * width;
  // The centroids c_I of the aggregates' current node positions.
  std::vector<double> sums(4 * static_cast<std::size_t>(na), 0.0), centre(sums.size());
  for (LO a = 0; a < no; ++a) {
    const std::size_t I = static_cast<std::size_t>(grid.ownedAggregate[a]);
    for (int k = 0; k < 3; ++k) sums[4 * I + k] += X[3 * a + k];
    sums[4 * I + 3] += 1.0;
  }
  Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_SUM, static_cast<int>(sums.size()), sums.data(), centre.data());
  for (int I = 0; I < na; ++I)
    for (int k = 0; k < 3; ++k) centre[4 * I + k] /= centre[4 * I + 3];
  const double invH = 1.0 / H_;
  // phi_a = (1, (x_a - c_I) / H) for every overlap node.
  std::vector<double> phi(4 * static_cast<std::size_t>(nl));
  for (LO a = 0; a < nl; ++a) {
    const std::size_t I = static_cast<std::size_t>(grid.overlapAggregate[a]);
    phi[4 * a] = 1.0;
    for (int k = 0; k < 3; ++k) phi[4 * a + 1 + k] = (X[3 * a + k] - centre[4 * I + k]) * invH;
  }
  ownedAggregate_.assign(grid.ownedAggregate.begin(), grid.ownedAggregate.end());
  ownedPhi_.resize(3 * static_cast<std::size_t>(no));
  for (LO a = 0; a < no; ++a)
    for (int k = 0; k < 3; ++k) ownedPhi_[3 * a + k] = phi[4 * a + 1 + k];
  // The blocks of A_c, per aggregate and neighbour slot, 4 x 4 row-major (row: I's function, column: J's).
  std::vector<double> blocks(static_cast<std::size_t>(na) * stencil * 16, 0.0);
  // Per point and touched aggregate s: B_s = sum N phi phi^T; with w_s = B_s's first row and
  // Y_s = sum N (x - xbar) phi^T = H B_s[1..3][.] + (c_I - xbar) w_s^T, the rows W_s = (w_s; Y_s) give
  // block (s, t) = delta_st B_s - W_s^T diag(1, C^-1) W_t; computed for s <= t, its transpose stored for (t, s).
  std::vector<int> touched;
  std::vector<double> B, W, K;  // per touched aggregate: 16 each (4 x 4 row-major)
  for (std::size_t p = 0; p < np; ++p) {
    touched.clear();
    B.clear();
    const double* xb = xbar + 3 * p;
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const LO a = nodes[e];
      const int I = grid.overlapAggregate[a];
      std::size_t s = 0;
      while (s < touched.size() && touched[s] != I) ++s;
      if (s == touched.size()) {
        touched.push_back(I);
        B.resize(B.size() + 16, 0.0);
      }
      const double* f = &phi[4 * static_cast<std::size_t>(a)];
      const double n = N[e], n1 = n * f[1], n2 = n * f[2], n3 = n * f[3];
      double* Bs = &B[16 * s];
      Bs[0] += n;
      Bs[1] += n1;
      Bs[2] += n2;
      Bs[3] += n3;
      Bs[5] += n1 * f[1];
      Bs[6] += n1 * f[2];
      Bs[7] += n1 * f[3];
      Bs[10] += n2 * f[2];
      Bs[11] += n2 * f[3];
      Bs[15] += n3 * f[3];
    }
    const std::size_t nt = touched.size();
    W.resize(16 * nt);
    K.resize(16 * nt);
    const double* Ci = cinv + 9 * p;
    for (std::size_t t = 0; t < nt; ++t) {
      double* Bt = &B[16 * t];
      for (int i = 1; i < 4; ++i)
        for (int j = 0; j < i; ++j) Bt[4 * i + j] = Bt[4 * j + i];  // the lower half from the upper
      const double* c0 = &centre[4 * static_cast<std::size_t>(touched[t])];
      double* Wt = &W[16 * t];
      for (int j = 0; j < 4; ++j) {
        Wt[j] = Bt[j];
        for (int k = 0; k < 3; ++k) Wt[4 * (1 + k) + j] = H_ * Bt[4 * (1 + k) + j] + (c0[k] - xb[k]) * Bt[j];
      }
      double* Kt = &K[16 * t];  // diag(1, C^-1) W_t
      for (int j = 0; j < 4; ++j) {
        Kt[j] = Wt[j];
        for (int k = 0; k < 3; ++k)
          Kt[4 * (1 + k) + j] = Ci[3 * k] * Wt[4 + j] + Ci[3 * k + 1] * Wt[8 + j] + Ci[3 * k + 2] * Wt[12 + j];
      }
    }
    const double V = d.mpVolume[p];
    double blk[16];
    for (std::size_t s = 0; s < nt; ++s) {
      const int I = touched[s];
      const double* Ws = &W[16 * s];
      for (std::size_t t = s; t < nt; ++t) {
        const int J = touched[t];
        const double* Kt = &K[16 * t];
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j)
            blk[4 * i + j] = -(Ws[i] * Kt[j] + Ws[4 + i] * Kt[4 + j] + Ws[8 + i] * Kt[8 + j] + Ws[12 + i] * Kt[12 + j]);
        if (s == t)
          for (int q = 0; q < 16; ++q) blk[q] += B[16 * s + q];
        const int di = grid.cell[3 * J] - grid.cell[3 * I], dj = grid.cell[3 * J + 1] - grid.cell[3 * I + 1],
                  dk = grid.cell[3 * J + 2] - grid.cell[3 * I + 2];
        double* to = &blocks[(static_cast<std::size_t>(I) * stencil + (di + reach) + width * ((dj + reach) + width * (dk + reach))) * 16];
        for (int q = 0; q < 16; ++q) to[q] += V * blk[q];
        if (s == t) continue;
        double* back = &blocks[(static_cast<std::size_t>(J) * stencil + (reach - di) + width * ((reach - dj) + width * (reach - dk))) * 16];
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) back[4 * j + i] += V * blk[4 * i + j];
      }
    }
  }
  std::vector<double> total(blocks.size());
  Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_SUM, static_cast<int>(blocks.size()), blocks.data(), total.data());
  blocks.clear();
  blocks.shrink_to_fit();
  const int nc = 4 * na;
  std::vector<double> diagonal(nc, 0.0);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(na) * 27 * 16 / 2 + nc);
  const std::int64_t* n = grid.n;
  const int centreSlot = reach + width * (reach + width * reach);
  for (int I = 0; I < na; ++I)
    for (int i = 0; i < 4; ++i) diagonal[4 * I + i] = total[(static_cast<std::size_t>(I) * stencil + centreSlot) * 16 + 5 * i];
  const double dmax = *std::max_element(diagonal.begin(), diagonal.end());
  std::vector<int> parent(na);
  for (int I = 0; I < na; ++I) parent[I] = I;
  const auto root = [&](int I) {
    while (parent[I] != I) I = parent[I] = parent[parent[I]];
    return I;
  };
  const auto neighbour = [&](int I, int slot) {  // the aggregate in slot of I's stencil, -1 if the block is zero
    const double* blk = &total[(static_cast<std::size_t>(I) * stencil + slot) * 16];
    bool any = false;
    for (int q = 0; q < 16 && !any; ++q) any = blk[q] != 0.0;
    if (!any) return -1;
    const int di = slot % width - reach, dj = (slot / width) % width - reach, dk = slot / (width * width) - reach;
    return grid.indexOf((grid.cell[3 * I] + di) + n[0] * ((grid.cell[3 * I + 1] + dj) + n[1] * (grid.cell[3 * I + 2] + dk)));
  };
  for (int I = 0; I < na; ++I)
    for (int slot = 0; slot < stencil; ++slot) {
      const int J = neighbour(I, slot);
      if (J >= 0) parent[root(I)] = root(J);
    }
  // The null space of A_c: the linear fields on each connected component of the aggregates. In the basis
  // (1, (x - c_I) / H), the field (x_k - m_k) / H is ((c_I,k - m_k) / H, e_k) on aggregate I; orthonormalized per
  // component (modified Gram-Schmidt), they are projected out of the coarse right-hand side and solution.
  component_.assign(na, -1);
  int ncomp = 0;
  std::vector<int> rootIndex(na, -1), componentSize;
  for (int I = 0; I < na; ++I) {
    const int r = root(I);
    if (rootIndex[r] < 0) {
      rootIndex[r] = ncomp++;
      componentSize.push_back(0);
    }
    component_[I] = rootIndex[r];
    ++componentSize[component_[I]];
  }
  // One aggregate per component is pinned (its rows and columns become the identity at A_c's scale): a linear
  // field is fixed by its four coefficients on one aggregate, so pinning removes the component's null space
  // exactly and the rest is non-singular. (The regularization alone left the null space to a relative 1e-9 and
  // amplified, by 1e9, whatever of the right-hand side the projection did not remove exactly: CG stalled at
  // 1e-3 on a cube 1 mm from the origin, and on two bodies 1 mm apart, where it converged at the origin.) The
  // pinned aggregate is the one with the largest mass sum_p V_p N_a in its component: its four functions are
  // well seen. With the right-hand side projected first, the pinned solve is a solution of A_c x = b.
  std::vector<int> pin(ncomp, -1);
  for (int I = 0; I < na; ++I) {
    int& q = pin[component_[I]];
    if (q < 0 || diagonal[4 * I] > diagonal[4 * q]) q = I;
  }
  pinned_.assign(na, 0);
  for (int I = 0; I < na; ++I) pinned_[I] = pin[component_[I]] == I ? 1 : 0;
  for (int I = 0; I < na; ++I) {
    // An aggregate alone in its component (an isolated small body): all four functions are linear fields, its block
    // is round-off, and the projection removes whatever the solve gives; the identity (at A_c's scale) stands in.
    // So does a pinned aggregate.
    if (componentSize[component_[I]] == 1 || pinned_[I]) {
      for (int i = 0; i < 4; ++i) entries.emplace_back(4 * I + i, 4 * I + i, dmax);
      continue;
    }
    for (int slot = 0; slot < stencil; ++slot) {
      const int J = neighbour(I, slot);
      if (J < 0 || pinned_[J]) continue;
      const double* blk = &total[(static_cast<std::size_t>(I) * stencil + slot) * 16];
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const int r = 4 * I + i, col = 4 * J + j;
          if (r < col) continue;  // the lower triangle
          double v = blk[4 * i + j];
          // A function no point sees (an aggregate's node without support, or a zero linear part): the identity.
          if (r == col) v = diagonal[r] > 1e-14 * dmax ? v * (1.0 + kRegularization) : dmax;
          entries.emplace_back(r, col, v);
        }
    }
  }
  numComponents_ = ncomp;
  std::vector<double> mean(4 * static_cast<std::size_t>(ncomp), 0.0);
  for (int I = 0; I < na; ++I) {
    for (int k = 0; k < 3; ++k) mean[4 * component_[I] + k] += centre[4 * I + k];
    mean[4 * component_[I] + 3] += 1.0;
  }
  null_.assign(static_cast<std::size_t>(nc) * 4, 0.0);  // column j of the null basis: null_[4 nc ... ] row-major by function
  const auto Q = [&](int row, int j) -> double& { return null_[4 * static_cast<std::size_t>(row) + j]; };
  for (int I = 0; I < na; ++I) {
    const int K = component_[I];
    Q(4 * I, 0) = 1.0;
    for (int k = 0; k < 3; ++k) {
      Q(4 * I, 1 + k) = (centre[4 * I + k] - mean[4 * K + k] / mean[4 * K + 3]) * invH;
      Q(4 * I + 1 + k, 1 + k) = 1.0;
    }
  }
  std::vector<double> dots(4 * static_cast<std::size_t>(ncomp));
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < j; ++i) {
      std::fill(dots.begin(), dots.end(), 0.0);
      for (int r = 0; r < nc; ++r) dots[component_[r / 4]] += Q(r, i) * Q(r, j);
      for (int r = 0; r < nc; ++r) Q(r, j) -= dots[component_[r / 4]] * Q(r, i);
    }
    std::fill(dots.begin(), dots.end(), 0.0);
    for (int r = 0; r < nc; ++r) dots[component_[r / 4]] += Q(r, j) * Q(r, j);
    for (int r = 0; r < nc; ++r) {
      const double nrm = std::sqrt(dots[component_[r / 4]]);
      Q(r, j) = Q(r, j) / nrm;  // nrm >= 1: every column keeps a unit entry per aggregate
    }
  }
  matrix_.resize(nc, nc);
  matrix_.setFromTriplets(entries.begin(), entries.end());
  matrix_.makeCompressed();
  factor();
}

void LinearAggregationCoarseSpace::factor() {
  factor_.compute(matrix_);
  if (factor_.info() != Eigen::Success)
    throw std::runtime_error("coarse space: the factorization of the " + std::to_string(matrix_.rows()) +
                             "-function piecewise-linear coarse operator failed");
}

void LinearAggregationCoarseSpace::save(std::vector<double>& global, std::vector<double>& nodal) const {
  // Integers as doubles: exact below 2^53.
  const int nc = static_cast<int>(matrix_.rows());
  const std::int64_t nnz = matrix_.nonZeros();
  global.insert(global.end(), {double(na_), H_, double(numComponents_), double(nnz)});
  global.insert(global.end(), component_.begin(), component_.end());
  global.insert(global.end(), pinned_.begin(), pinned_.end());
  global.insert(global.end(), null_.begin(), null_.end());
  global.insert(global.end(), matrix_.outerIndexPtr(), matrix_.outerIndexPtr() + nc + 1);
  global.insert(global.end(), matrix_.innerIndexPtr(), matrix_.innerIndexPtr() + nnz);
  global.insert(global.end(), matrix_.valuePtr(), matrix_.valuePtr() + nnz);
  const std::size_t no = ownedAggregate_.size();
  nodal.resize(4 * no);
  for (std::size_t a = 0; a < no; ++a) {
    nodal[4 * a] = ownedAggregate_[a];
    for (int k = 0; k < 3; ++k) nodal[4 * a + 1 + k] = ownedPhi_[3 * a + k];
  }
}

void LinearAggregationCoarseSpace::load(const LocalDiscretization& d, const std::vector<double>& global, std::size_t offset,
                                        const std::vector<double>& nodal) {
  comm_ = d.comm;
  const auto take = [&](std::size_t n) {
    if (offset + n > global.size()) throw std::runtime_error("coarse space: restart state too short");
    const double* at = global.data() + offset;
    offset += n;
    return at;
  };
  const double* g = take(4);
  na_ = static_cast<int>(g[0]);
  H_ = g[1];
  numComponents_ = static_cast<int>(g[2]);
  const std::int64_t nnz = static_cast<std::int64_t>(g[3]);
  const int nc = 4 * na_;
  g = take(na_);
  component_.assign(g, g + na_);
  g = take(na_);
  pinned_.assign(g, g + na_);
  g = take(4 * static_cast<std::size_t>(nc));
  null_.assign(g, g + 4 * static_cast<std::size_t>(nc));
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(nnz));
  const double* outer = take(static_cast<std::size_t>(nc) + 1);
  const double* inner = take(static_cast<std::size_t>(nnz));
  const double* value = take(static_cast<std::size_t>(nnz));
  for (int col = 0; col < nc; ++col)
    for (std::int64_t e = static_cast<std::int64_t>(outer[col]); e < static_cast<std::int64_t>(outer[col + 1]); ++e)
      entries.emplace_back(static_cast<int>(inner[e]), col, value[e]);
  matrix_.resize(nc, nc);
  matrix_.setFromTriplets(entries.begin(), entries.end());
  matrix_.makeCompressed();
  const std::size_t no = static_cast<std::size_t>(d.numOwnedNodes);
  if (nodal.size() != 4 * no) throw std::runtime_error("coarse space: restart state of another node count");
  ownedAggregate_.resize(no);
  ownedPhi_.resize(3 * no);
  for (std::size_t a = 0; a < no; ++a) {
    ownedAggregate_[a] = static_cast<int>(nodal[4 * a]);
    for (int k = 0; k < 3; ++k) ownedPhi_[3 * a + k] = nodal[4 * a + 1 + k];
  }
  factor();
}

void LinearAggregationCoarseSpace::apply(const mv_t& R, mv_t& Z) const {
  const int nf = 4 * na_;
  const int nc = static_cast<int>(R.getNumVectors());
  const LO no = static_cast<LO>(ownedAggregate_.size());
  std::vector<double> rc(static_cast<std::size_t>(nf) * nc, 0.0), sum(rc.size());
  {
    auto r = R.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO a = 0; a < no; ++a) {
      const std::size_t I = 4 * static_cast<std::size_t>(ownedAggregate_[a]);
      const double* f = &ownedPhi_[3 * a];
      for (int k = 0; k < nc; ++k) {
        double* col = &rc[static_cast<std::size_t>(k) * nf + I];
        const double v = r(a, k);
        col[0] += v;
        col[1] += f[0] * v;
        col[2] += f[1] * v;
        col[3] += f[2] * v;
      }
    }
  }
  Teuchos::reduceAll<int, double>(*comm_, Teuchos::REDUCE_SUM, static_cast<int>(rc.size()), rc.data(), sum.data());
  Eigen::Map<Eigen::MatrixXd> Bm(sum.data(), nf, nc);
  std::vector<double> coef(4 * static_cast<std::size_t>(numComponents_));
  const auto project = [&](auto& M) {  // M -= its part in the null space of A_c, column by column
    for (int k = 0; k < nc; ++k) {
      std::fill(coef.begin(), coef.end(), 0.0);
      for (int r = 0; r < nf; ++r)
        for (int j = 0; j < 4; ++j) coef[4 * component_[r / 4] + j] += null_[4 * static_cast<std::size_t>(r) + j] * M(r, k);
      for (int r = 0; r < nf; ++r)
        for (int j = 0; j < 4; ++j) M(r, k) -= coef[4 * component_[r / 4] + j] * null_[4 * static_cast<std::size_t>(r) + j];
    }
  };
  project(Bm);
  for (int I = 0; I < na_; ++I)
    if (pinned_[I])
      for (int k = 0; k < nc; ++k)
        for (int i = 0; i < 4; ++i) Bm(4 * I + i, k) = 0.0;
  Eigen::MatrixXd Xc = factor_.solve(Bm);
  project(Xc);
  auto z = Z.getLocalViewHost(Tpetra::Access::ReadWrite);
  for (LO a = 0; a < no; ++a) {
    const int I = 4 * ownedAggregate_[a];
    const double* f = &ownedPhi_[3 * a];
    for (int k = 0; k < nc; ++k)
      z(a, k) += Xc(I, k) + f[0] * Xc(I + 1, k) + f[1] * Xc(I + 2, k) + f[2] * Xc(I + 3, k);
  }
}

}  // namespace hotm
