#include "thermal/Hotm_CoarseSpace.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "parallel/Hotm_Distribution.hpp"

namespace hotm {

namespace {
constexpr int kReach = 2;                       // cells of A_c's stencil in each direction
constexpr int kWidth = 2 * kReach + 1;
constexpr int kStencil = kWidth * kWidth * kWidth;  // 125 neighbour slots per aggregate
}  // namespace

AggregateGrid buildAggregateGrid(const LocalDiscretization& d, double cellFactor, int maxAggregates) {
  const auto& comm = *d.comm;
  const LO no = d.numOwnedNodes, nl = d.numOverlapNodes();
  AggregateGrid g;
  // The grid: the global bounding box of the reference positions, cells of cellFactor mean spacings.
  double box[6];
  for (int k = 0; k < 3; ++k) {
    box[k] = std::numeric_limits<double>::max();
    box[3 + k] = std::numeric_limits<double>::max();
  }
  for (LO a = 0; a < no; ++a)
    for (int k = 0; k < 3; ++k) {
      box[k] = std::min(box[k], d.nodeX0[3 * a + k]);
      box[3 + k] = std::min(box[3 + k], -d.nodeX0[3 * a + k]);
    }
  double gbox[6], hi[3];
  Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_MIN, 6, box, gbox);
  for (int k = 0; k < 3; ++k) {
    g.lo[k] = gbox[k];
    hi[k] = -gbox[3 + k];
  }
  double sums[2] = {0, static_cast<double>(d.mpSpacing.size())}, gsums[2];
  for (double h : d.mpSpacing) sums[0] += h;
  Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_SUM, 2, sums, gsums);
  if (!(gsums[1] > 0) || !(hi[0] >= g.lo[0])) throw std::runtime_error("coarse space: no nodes or no points");
  double& H = g.H;
  H = cellFactor * gsums[0] / gsums[1];
  std::int64_t* n = g.n;
  const auto cells = [&]() {
    for (int k = 0; k < 3; ++k)
      n[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((hi[k] - g.lo[k]) / H)));
    return static_cast<double>(n[0]) * static_cast<double>(n[1]) * static_cast<double>(n[2]);
  };
  // A bound on the grid's cells bounds the aggregates in use (a powder bed leaves many cells empty).
  for (int pass = 0; pass < 60 && cells() > maxAggregates; ++pass) H *= 1.1;
  const auto cellOf = [&](const double* x, int k) {
    return std::min<std::int64_t>(n[k] - 1, std::max<std::int64_t>(0, static_cast<std::int64_t>((x[k] - g.lo[k]) / H)));
  };
  std::vector<std::int64_t> ownedKey(no);
  for (LO a = 0; a < no; ++a) {
    const double* x = &d.nodeX0[3 * a];
    ownedKey[a] = cellOf(x, 0) + n[0] * (cellOf(x, 1) + n[1] * cellOf(x, 2));
  }
  // The cells in use, the same sorted list on every rank.
  std::vector<std::int64_t> mine(ownedKey);
  std::sort(mine.begin(), mine.end());
  mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
  const int nranks = comm.getSize();
  std::vector<int> counts(nranks), displs(nranks, 0);
  const int myCount = static_cast<int>(mine.size());
  Teuchos::gatherAll<int, int>(comm, 1, &myCount, nranks, counts.data());
  for (int r = 1; r < nranks; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  // Teuchos has no gatherv: each rank's keys in its slot of a zeroed array, summed.
  const std::size_t keys = static_cast<std::size_t>(displs[nranks - 1]) + static_cast<std::size_t>(counts[nranks - 1]);
  std::vector<long long> slot(keys, 0);
  for (std::size_t i = 0; i < mine.size(); ++i) slot[static_cast<std::size_t>(displs[comm.getRank()]) + i] = mine[i];
  g.cellKey.assign(keys, 0);
  if (keys > 0)
    Teuchos::reduceAll<int, long long>(comm, Teuchos::REDUCE_SUM, static_cast<int>(keys), slot.data(),
                                       g.cellKey.data());
  std::sort(g.cellKey.begin(), g.cellKey.end());
  g.cellKey.erase(std::unique(g.cellKey.begin(), g.cellKey.end()), g.cellKey.end());
  const int na = g.numAggregates();
  g.ownedAggregate.resize(no);
  for (LO a = 0; a < no; ++a) g.ownedAggregate[a] = g.indexOf(ownedKey[a]);
  // The aggregate of each overlap node (owned ones' values imported; exact as doubles below 2^53).
  g.overlapAggregate.resize(nl);
  {
    mv_t own(d.ownedNodeMap, 1), ov(d.overlapNodeMap, 1);
    {
      auto v = own.getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (LO a = 0; a < no; ++a) v(a, 0) = g.ownedAggregate[a];
    }
    ov.doImport(own, *d.nodeImporter, Tpetra::INSERT);
    auto v = ov.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO a = 0; a < nl; ++a) g.overlapAggregate[a] = static_cast<int>(v(a, 0));
  }
  g.cell.resize(3 * static_cast<std::size_t>(na));
  for (int I = 0; I < na; ++I) {
    std::int64_t key = g.cellKey[I];
    g.cell[3 * I] = static_cast<int>(key % n[0]);
    key /= n[0];
    g.cell[3 * I + 1] = static_cast<int>(key % n[1]);
    g.cell[3 * I + 2] = static_cast<int>(key / n[1]);
  }
  return g;
}

void AggregationCoarseSpace::build(const LocalDiscretization& d, const MeshfreeConnectivity& c, double cellFactor,
                                   int maxAggregates) {
  comm_ = d.comm;
  const auto& comm = *d.comm;
  const AggregateGrid grid = buildAggregateGrid(d, cellFactor, maxAggregates);
  const std::int64_t* n = grid.n;
  cellKey_ = grid.cellKey;
  ownedAggregate_ = grid.ownedAggregate;
  const std::vector<int>& aggregate = grid.overlapAggregate;
  const std::vector<int>& cell = grid.cell;
  const int na = grid.numAggregates();
  const auto indexOf = [&](std::int64_t key) { return grid.indexOf(key); };
  // The off-diagonal couplings, per aggregate and neighbour slot.
  std::vector<double> coupling(static_cast<std::size_t>(na) * kStencil, 0.0);
  long long dropped = 0;
  const auto& off = c.offsets();
  const LO* nodes = c.nodes().data();
  const double* N = c.shape().data();
  std::vector<int> touched;
  std::vector<double> weight;
  for (std::size_t p = 0; p < c.numPoints(); ++p) {
    touched.clear();
    weight.clear();
    for (std::int64_t e = off[p]; e < off[p + 1]; ++e) {
      const int I = aggregate[nodes[e]];
      std::size_t s = 0;
      while (s < touched.size() && touched[s] != I) ++s;
      if (s == touched.size()) {
        touched.push_back(I);
        weight.push_back(0.0);
      }
      weight[s] += N[e];
    }
    const double V = d.mpVolume[p];
    for (std::size_t s = 0; s < touched.size(); ++s) {
      const int I = touched[s];
      for (std::size_t t = 0; t < touched.size(); ++t) {
        if (t == s) continue;
        const int J = touched[t];
        const int di = cell[3 * J] - cell[3 * I], dj = cell[3 * J + 1] - cell[3 * I + 1],
                  dk = cell[3 * J + 2] - cell[3 * I + 2];
        if (std::abs(di) > kReach || std::abs(dj) > kReach || std::abs(dk) > kReach) {
          ++dropped;
          continue;
        }
        const int slot = (di + kReach) + kWidth * ((dj + kReach) + kWidth * (dk + kReach));
        coupling[static_cast<std::size_t>(I) * kStencil + slot] -= V * weight[s] * weight[t];
      }
    }
  }
  std::vector<double> total(coupling.size());
  Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_SUM, static_cast<int>(coupling.size()), coupling.data(),
                                  total.data());
  Teuchos::reduceAll<int, long long>(comm, Teuchos::REDUCE_SUM, 1, &dropped, &dropped_);
  // A_c: the kept couplings, the diagonal from the zero row sums. Its null space is the constants of each
  // connected component (of the coarse graph, as of the fine one): one aggregate per component is pinned (its row
  // and column replaced by the identity), and apply() projects the constants out before and after the solve.
  std::vector<int> parent(na);
  for (int I = 0; I < na; ++I) parent[I] = I;
  const auto root = [&](int I) {
    while (parent[I] != I) I = parent[I] = parent[parent[I]];
    return I;
  };
  struct Entry {
    int I, J;
    double v;
  };
  std::vector<Entry> kept;
  kept.reserve(static_cast<std::size_t>(na) * 27);
  std::vector<double> diagonal(na, 0.0);
  for (int I = 0; I < na; ++I)
    for (int slot = 0; slot < kStencil; ++slot) {
      const double v = total[static_cast<std::size_t>(I) * kStencil + slot];
      if (v == 0.0) continue;
      const int di = slot % kWidth - kReach, dj = (slot / kWidth) % kWidth - kReach, dk = slot / (kWidth * kWidth) - kReach;
      const std::int64_t key = (cell[3 * I] + di) + n[0] * ((cell[3 * I + 1] + dj) + n[1] * (cell[3 * I + 2] + dk));
      const int J = indexOf(key);
      kept.push_back({I, J, v});
      diagonal[I] -= v;
      parent[root(I)] = root(J);
    }
  component_.resize(na);
  std::vector<int> rootIndex(na, -1);
  int ncomp = 0;
  pinned_.assign(na, false);
  for (int I = 0; I < na; ++I) {
    const int r = root(I);
    if (rootIndex[r] < 0) {
      rootIndex[r] = ncomp++;
      pinned_[I] = true;  // the first aggregate of each component
    }
    component_[I] = rootIndex[r];
  }
  componentSize_.assign(ncomp, 0);
  for (int I = 0; I < na; ++I) ++componentSize_[component_[I]];
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(kept.size() + na);
  for (const Entry& e : kept)
    if (!pinned_[e.I] && !pinned_[e.J]) entries.emplace_back(e.I, e.J, e.v);
  for (int I = 0; I < na; ++I) entries.emplace_back(I, I, pinned_[I] || !(diagonal[I] > 0) ? 1.0 : diagonal[I]);
  Eigen::SparseMatrix<double> A(na, na);
  A.setFromTriplets(entries.begin(), entries.end());
  factor_.compute(A);
  if (factor_.info() != Eigen::Success)
    throw std::runtime_error("coarse space: the factorization of the " + std::to_string(na) +
                             "-aggregate coarse operator failed");
}

void AggregationCoarseSpace::apply(const mv_t& R, mv_t& Z) const {
  const int na = numAggregates();
  const int nc = static_cast<int>(R.getNumVectors());
  const LO no = static_cast<LO>(ownedAggregate_.size());
  std::vector<double> rc(static_cast<std::size_t>(na) * nc, 0.0), sum(rc.size());
  {
    auto r = R.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (LO a = 0; a < no; ++a)
      for (int k = 0; k < nc; ++k) rc[static_cast<std::size_t>(k) * na + ownedAggregate_[a]] += r(a, k);
  }
  Teuchos::reduceAll<int, double>(*comm_, Teuchos::REDUCE_SUM, static_cast<int>(rc.size()), rc.data(), sum.data());
  Eigen::Map<Eigen::MatrixXd> B(sum.data(), na, nc);
  const std::size_t ncomp = componentSize_.size();
  std::vector<double> mean(ncomp);
  const auto project = [&](auto& M) {  // M -= its mean over each component, column by column
    for (int k = 0; k < nc; ++k) {
      std::fill(mean.begin(), mean.end(), 0.0);
      for (int I = 0; I < na; ++I) mean[component_[I]] += M(I, k);
      for (std::size_t q = 0; q < ncomp; ++q) mean[q] /= componentSize_[q];
      for (int I = 0; I < na; ++I) M(I, k) -= mean[component_[I]];
    }
  };
  project(B);
  for (int I = 0; I < na; ++I)
    if (pinned_[I])
      for (int k = 0; k < nc; ++k) B(I, k) = 0.0;
  Eigen::MatrixXd X = factor_.solve(B);
  project(X);
  auto z = Z.getLocalViewHost(Tpetra::Access::ReadWrite);
  for (LO a = 0; a < no; ++a)
    for (int k = 0; k < nc; ++k) z(a, k) += X(ownedAggregate_[a], k);
}

}  // namespace hotm
