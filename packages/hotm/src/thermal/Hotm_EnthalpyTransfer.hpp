#pragma once
// The nodal temperatures carried across a reconnection without losing heat.
//
// The thermal step's enthalpy is lumped: H = sum_a sum_m M_am e_m(T_a), M_am = sum_{p of material m} N_a(x_p) m_p.
// A reconnection changes N, hence M_am, while T_a stays: where mass moves between nodes of different
// temperature, H changes although no heat flowed (6.7% of the heat input in the melting block example). The
// transfer books the mass that moves with the enthalpy of the points it comes from (an incremental, FLIP-like
// remap; a full re-lumping from the points would smooth T by a support width at every reconnection):
//
//   sum_m M'_am e_m(T'_a) = sum_m M_am e_m(T_a) + sum_p (N'_a(x_p) - N_a(x_p)) m_p e_p(T_p),
//
// T_p = sum_a N_a(x_p) T_a with the old shape functions. Summed over the nodes the last term vanishes (partition
// of unity, old and new), so H is conserved to the Newton tolerance; a uniform temperature is unchanged; the
// correction acts only where the connectivity changed. Each node's T'_a is the root of a monotone function
// (Newton from T_a, bisection safeguard). A node left without mass keeps its temperature.
#include <memory>
#include <vector>

#include "core/Hotm_Types.hpp"

namespace hotm {

class Material;
class MeshfreeConnectivity;
struct LocalDiscretization;

class EnthalpyTransfer {
 public:
  // pointMaterial: the material of each local material point.
  explicit EnthalpyTransfer(const std::vector<const Material*>& pointMaterial);

  // With the connectivity before the reconnection and the overlap temperatures of that connectivity (ghosts
  // current): the old lumped masses and point enthalpies, summed into the owned nodes.
  void before(const LocalDiscretization& d, const MeshfreeConnectivity& c, const double* overlapT);
  // With the new connectivity (and the ghost layer it was built on): T (owned) is changed in place so that the
  // lumped enthalpy is kept. Returns the number of owned nodes that were left without mass (kept as they were).
  long long after(const LocalDiscretization& d, const MeshfreeConnectivity& c, mv_t& ownedT);

 private:
  // Owned multivector: column 0 sum_p N_a m_p e_p(T_p) (the old point enthalpies), columns 1..nm the masses M_am.
  std::unique_ptr<mv_t> lump(const LocalDiscretization& d, const MeshfreeConnectivity& c) const;
  std::vector<const Material*> mats_;
  std::vector<int> matOf_;
  std::unique_ptr<mv_t> old_;
  std::vector<double> pointEnthalpy_;  // m_p e_p(T_p) of the old connectivity
};

}  // namespace hotm
