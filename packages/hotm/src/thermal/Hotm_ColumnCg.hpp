#pragma once
// Preconditioned CG on each column of a multivector at once (the integration corrections' three components):
// every column runs its own CG (its own alpha and beta) and they share each application of the operator and the
// preconditioner.
#include <Teuchos_Array.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/Hotm_Types.hpp"

namespace hotm {

// The last solution of a correction and its owned nodes' global ids: the next solve starts from it when the owned
// nodes are the same (three columns).
struct WarmStart {
  std::vector<GO> gid;
  std::vector<double> x;
  // X = the saved solution if the owned nodes (ownedGid[0 .. no)) are those saved, else 0.
  void restore(const std::vector<GO>& ownedGid, LO no, mv_t& X) const {
    X.putScalar(0.0);
    if (gid.size() != static_cast<std::size_t>(no) || !std::equal(gid.begin(), gid.end(), ownedGid.begin())) return;
    auto v = X.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO a = 0; a < no; ++a)
      for (int k = 0; k < 3; ++k) v(a, k) = x[3 * static_cast<std::size_t>(a) + k];
  }
  void save(const std::vector<GO>& ownedGid, LO no, const mv_t& X) {
    auto v = X.getLocalViewHost(Tpetra::Access::ReadOnly);
    gid.assign(ownedGid.begin(), ownedGid.begin() + no);
    x.resize(3 * static_cast<std::size_t>(no));
    for (LO a = 0; a < no; ++a)
      for (int k = 0; k < 3; ++k) x[3 * static_cast<std::size_t>(a) + k] = v(a, k);
  }
};

// Y (owned) = the owners' sums of the overlap values ys (three per node, at the given stride): the scatter-add
// that ends each application of the corrections' operators. Yov is the overlap scratch.
inline void sumIntoOwners(const std::vector<double>& ys, std::size_t stride, mv_t& Yov, mv_t& Y, const import_t& importer) {
  {
    auto y = Yov.getLocalViewHost(Tpetra::Access::OverwriteAll);
    const std::size_t nl = y.extent(0);
    for (std::size_t a = 0; a < nl; ++a)
      for (int k = 0; k < 3; ++k) y(a, k) = ys[stride * a + k];
  }
  Y.putScalar(0.0);
  Y.doExport(Yov, importer, Tpetra::ADD);
}

// The largest |R_k| / |b_k| over the columns (a column with b_k = 0 counts 0).
inline double worstRelative(const mv_t& R, const Teuchos::Array<double>& bn) {
  Teuchos::Array<double> rn(R.getNumVectors());
  R.norm2(rn());
  double worst = 0;
  for (Teuchos::Array<double>::size_type k = 0; k < rn.size(); ++k) worst = std::max(worst, bn[k] > 0 ? rn[k] / bn[k] : 0.0);
  return worst;
}

// X: the start, updated in place; R: rhs - A X on entry, the residual on exit; bn: the column norms of rhs.
// apply(P, AP) sets AP = A P; precondition(R, Z) sets Z = M^-1 R. Iterates while worstRelative(R, bn) exceeds
// tolerance, at most maxIterations times. Returns the iteration count; `relative` gets the final worstRelative.
template <class Apply, class Precondition>
int columnCg(Apply apply, Precondition precondition, mv_t& X, mv_t& R, const Teuchos::Array<double>& bn, double tolerance,
             int maxIterations, double& relative) {
  const std::size_t nc = R.getNumVectors();
  mv_t Z(R.getMap(), nc), P(R.getMap(), nc), AP(R.getMap(), nc);
  Teuchos::Array<double> rz(nc), rzNew(nc), pAp(nc);
  relative = worstRelative(R, bn);
  precondition(R, Z);
  P.assign(Z);
  R.dot(Z, rz());
  int it = 0;
  for (; it < maxIterations && relative > tolerance; ++it) {
    apply(P, AP);
    P.dot(AP, pAp());
    for (std::size_t k = 0; k < nc; ++k) {
      // A column already solved (rz = 0) or on the null space (pAp = 0) takes no step.
      const double alpha = pAp[k] > 0 && rz[k] > 0 ? rz[k] / pAp[k] : 0.0;
      X.getVectorNonConst(k)->update(alpha, *P.getVector(k), 1.0);
      R.getVectorNonConst(k)->update(-alpha, *AP.getVector(k), 1.0);
    }
    relative = worstRelative(R, bn);
    precondition(R, Z);
    R.dot(Z, rzNew());
    for (std::size_t k = 0; k < nc; ++k) {
      const double beta = rz[k] > 0 ? rzNew[k] / rz[k] : 0.0;
      P.getVectorNonConst(k)->update(1.0, *Z.getVector(k), beta);
      rz[k] = rzNew[k];
    }
  }
  return it;
}

}  // namespace hotm
