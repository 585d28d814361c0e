#include "discretization/Hotm_SupportComponents.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <utility>
#include <numeric>

#include "discretization/Hotm_MeshfreeConnectivity.hpp"
#include "parallel/Hotm_Distribution.hpp"

namespace hotm {

namespace {

int findRoot(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

}  // namespace

SupportComponents supportComponents(const LocalDiscretization& d, const MeshfreeConnectivity& c) {
  const LO nl = d.numOverlapNodes(), no = d.numOwnedNodes;
  const auto& comm = *d.ownedNodeMap->getComm();
  // Local union-find over this rank's supports.
  std::vector<int> parent(static_cast<std::size_t>(nl));
  std::iota(parent.begin(), parent.end(), 0);
  const auto& off = c.offsets();
  const LO* nodes = c.nodes().data();
  for (std::size_t p = 0; p < c.numPoints(); ++p)
    for (std::int64_t e = off[p] + 1; e < off[p + 1]; ++e) {
      const int a = findRoot(parent, nodes[off[p]]), b = findRoot(parent, nodes[e]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<int> root(static_cast<std::size_t>(nl));
  for (LO a = 0; a < nl; ++a) root[a] = findRoot(parent, a);
  // Labels: the largest global id (+1, so that 0 means "none") in the component. Ranks agree by exchanging the
  // owners' labels (ABSMAX over the copies of a node) until no local component's label grows: a few rounds, as
  // many as the ranks a component crosses in a chain.
  std::vector<double> label(static_cast<std::size_t>(nl), 0.0);
  for (LO a = 0; a < nl; ++a) label[root[a]] = std::max(label[root[a]], static_cast<double>(d.nodeGid[a] + 1));
  if (comm.getSize() > 1) {
    mv_t own(d.ownedNodeMap, 1), ov(d.overlapNodeMap, 1);
    for (;;) {
      {
        auto v = ov.getLocalViewHost(Tpetra::Access::OverwriteAll);
        for (LO a = 0; a < nl; ++a) v(a, 0) = label[root[a]];
      }
      own.putScalar(0.0);
      own.doExport(ov, *d.nodeImporter, Tpetra::ABSMAX);
      ov.doImport(own, *d.nodeImporter, Tpetra::INSERT);
      int grew = 0, anyGrew = 0;
      {
        auto v = ov.getLocalViewHost(Tpetra::Access::ReadOnly);
        for (LO a = 0; a < nl; ++a)
          if (v(a, 0) > label[root[a]]) {
            label[root[a]] = v(a, 0);
            grew = 1;
          }
      }
      Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, grew, Teuchos::outArg(anyGrew));
      if (!anyGrew) break;
    }
  }
  // Number the components 0..count-1 in the order of their labels, the same on every rank: gather the owned
  // components' labels (each component has an owner of its largest-id node, so none is missed).
  std::vector<double> mine;
  for (LO a = 0; a < no; ++a)
    if (static_cast<double>(d.nodeGid[a] + 1) == label[root[a]]) mine.push_back(label[root[a]]);
  const int n = static_cast<int>(mine.size());
  std::vector<int> counts(comm.getSize());
  Teuchos::gatherAll(comm, 1, &n, comm.getSize(), counts.data());
  int nmax = *std::max_element(counts.begin(), counts.end());
  mine.resize(static_cast<std::size_t>(nmax), -1.0);
  std::vector<double> all(static_cast<std::size_t>(nmax) * comm.getSize());
  if (nmax > 0) Teuchos::gatherAll(comm, nmax, mine.data(), static_cast<int>(all.size()), all.data());
  all.erase(std::remove(all.begin(), all.end(), -1.0), all.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  SupportComponents s;
  s.count = static_cast<int>(all.size());
  s.ofNode.resize(static_cast<std::size_t>(nl));
  for (LO a = 0; a < nl; ++a)
    s.ofNode[a] = static_cast<int>(std::lower_bound(all.begin(), all.end(), label[root[a]]) - all.begin());
  return s;
}

void removeComponentPolynomials(const LocalDiscretization& d, const SupportComponents& s, const double* X, mv_t& b,
                                int degree) {
  removeComponentPolynomials(d, s, X, {&b}, degree);
}

void removeComponentPolynomials(const LocalDiscretization& d, const SupportComponents& s, const double* X,
                                std::initializer_list<mv_t*> vectors, int degree) {
  const LO no = d.numOwnedNodes;
  const auto& comm = *d.ownedNodeMap->getComm();
  int ncol = 0;
  for (const mv_t* b : vectors) ncol += static_cast<int>(b->getNumVectors());
  const int nc = s.count, m = degree == 0 ? 1 : 4;
  if (nc == 0 || ncol == 0) return;
  // The components' node centroids first: the basis (1, x - centroid) keeps each Gram matrix well conditioned.
  std::vector<double> loc(4 * static_cast<std::size_t>(nc), 0.0), centre(loc.size());
  for (LO a = 0; a < no; ++a) {
    double* t = &loc[4 * static_cast<std::size_t>(s.ofNode[a])];
    for (int k = 0; k < 3; ++k) t[k] += X[3 * a + k];
    t[3] += 1.0;
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(loc.size()), loc.data(), centre.data());
  for (int K = 0; K < nc; ++K)
    if (centre[4 * K + 3] > 0)
      for (int k = 0; k < 3; ++k) centre[4 * K + k] /= centre[4 * K + 3];
  // Per component: the m x m Gram matrix of the basis, then the basis' moments of each column.
  const std::size_t per = static_cast<std::size_t>(m * m + m * ncol);
  // Every column of every vector, one view each: column k of the whole list is col[k][a].
  using view_t = decltype(std::declval<mv_t&>().getLocalViewHost(Tpetra::Access::ReadWrite));
  std::vector<view_t> views;
  std::vector<std::pair<std::size_t, int>> col;  // (view, column in it)
  for (mv_t* b : vectors) {
    views.push_back(b->getLocalViewHost(Tpetra::Access::ReadWrite));
    for (int k = 0; k < static_cast<int>(b->getNumVectors()); ++k) col.emplace_back(views.size() - 1, k);
  }
  const auto v = [&](LO a, int k) -> double& { return views[col[k].first](a, col[k].second); };
  const auto basis = [&](LO a, double* phi) {
    const double* c = &centre[4 * static_cast<std::size_t>(s.ofNode[a])];
    phi[0] = 1.0;
    if (m == 4)
      for (int k = 0; k < 3; ++k) phi[1 + k] = X[3 * a + k] - c[k];
  };
  std::vector<double> sums(per * nc, 0.0), tot(per * nc);
  for (LO a = 0; a < no; ++a) {
    double phi[4];
    basis(a, phi);
    double* t = &sums[per * s.ofNode[a]];
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) t[m * i + j] += phi[i] * phi[j];
      for (int k = 0; k < ncol; ++k) t[m * m + m * k + i] += phi[i] * v(a, k);
    }
  }
  Teuchos::reduceAll(comm, Teuchos::REDUCE_SUM, static_cast<int>(tot.size()), sums.data(), tot.data());
  // Coefficients by the pseudo-inverse: a component of fewer than four nodes, or of coplanar ones, spans less.
  std::vector<double> coef(static_cast<std::size_t>(nc) * m * ncol, 0.0);
  for (int K = 0; K < nc; ++K) {
    const double* t = &tot[per * K];
    Eigen::MatrixXd G(m, m), r(m, ncol);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < m; ++j) G(i, j) = t[m * i + j];
      for (int k = 0; k < ncol; ++k) r(i, k) = t[m * m + m * k + i];
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(G);
    const Eigen::VectorXd lam = es.eigenvalues();
    const double lmax = lam.cwiseAbs().maxCoeff();
    Eigen::VectorXd inv = Eigen::VectorXd::Zero(m);
    for (int i = 0; i < m; ++i) inv(i) = lam(i) > 1e-12 * lmax ? 1.0 / lam(i) : 0.0;
    const Eigen::MatrixXd cK = es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose() * r;
    for (int k = 0; k < ncol; ++k)
      for (int i = 0; i < m; ++i) coef[(static_cast<std::size_t>(K) * ncol + k) * m + i] = cK(i, k);
  }
  for (LO a = 0; a < no; ++a) {
    double phi[4];
    basis(a, phi);
    for (int k = 0; k < ncol; ++k) {
      const double* cK = &coef[(static_cast<std::size_t>(s.ofNode[a]) * ncol + k) * m];
      double sub = 0;
      for (int i = 0; i < m; ++i) sub += cK[i] * phi[i];
      v(a, k) -= sub;
    }
  }
}

}  // namespace hotm
