// The conservative transfer of nodal temperatures across a reconnection (thermal/Hotm_EnthalpyTransfer): on a
// perturbed cube whose nodes are moved non-affinely, the lumped enthalpy sum_a M_a e(T_a) is kept to round-off,
// a uniform temperature stays uniform, and without the transfer the enthalpy does change (the test can fail).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "materials/Hotm_Material.hpp"
#include "thermal/Hotm_EnthalpyTransfer.hpp"
#include "../support/Hotm_TestDiscretizations.hpp"

namespace {

// c = 500 J/(kg K) plus a latent heat of 3e5 J/kg spread linearly over [1900, 1950] K.
class LatentMaterial : public hotm::Material {
 public:
  double referenceDensity() const override { return 4000; }
  double specificHeat(double) const override { return 500; }
  double conductivity(double) const override { return 10; }
  double enthalpy(double T) const override {
    const double f = std::clamp((T - 1900.0) / 50.0, 0.0, 1.0);
    return 500 * T + 3e5 * f;
  }
  double apparentHeatCapacity(double T) const override {
    return 500 + ((T > 1900 && T < 1950) ? 3e5 / 50.0 : 0.0);
  }
};

struct Moved {
  hotm::LocalDiscretization d = hotm::test::kuhnCubeAlone(5);
  hotm::MeshfreeParameters mp;
  hotm::MeshfreeConnectivity before{mp}, after{mp};
  std::vector<double> xNew;
  Moved() {
    d.mpMass.resize(d.mpVolume.size());
    for (std::size_t p = 0; p < d.mpVolume.size(); ++p) d.mpMass[p] = 4000.0 * d.mpVolume[p];
    const std::size_t nn = static_cast<std::size_t>(d.numOverlapNodes());
    before.rebuild(d.mpX.data(), d.mpSpacing.data(), d.mpGid.data(), static_cast<std::size_t>(d.numPoints()),
                   d.nodeX0.data(), d.nodeGid.data(), nn);
    // A non-affine motion of the nodes (a shear wave of 1.5 um on the 50 um cube) and the points with them.
    xNew = d.nodeX0;
    for (std::size_t a = 0; a < nn; ++a) xNew[3 * a] += 1.5e-6 * std::sin(2e5 * d.nodeX0[3 * a + 2]);
    std::vector<double> xp(d.mpX.size(), 0.0);
    const auto& off = before.offsets();
    for (hotm::LO p = 0; p < d.numPoints(); ++p)
      for (std::int64_t e = off[p]; e < off[p + 1]; ++e)
        for (int c = 0; c < 3; ++c) xp[3 * p + c] += before.shape()[e] * xNew[3 * before.nodes()[e] + c];
    after.rebuild(xp.data(), d.mpSpacing.data(), d.mpGid.data(), static_cast<std::size_t>(d.numPoints()),
                  xNew.data(), d.nodeGid.data(), nn);
  }
  // sum_a (sum_p N_a(x_p) m_p) e(T_a)
  double enthalpy(const hotm::MeshfreeConnectivity& c, const hotm::Material& m, const std::vector<double>& T) const {
    double h = 0;
    for (hotm::LO p = 0; p < d.numPoints(); ++p)
      for (std::int64_t e = c.offsets()[p]; e < c.offsets()[p + 1]; ++e)
        h += c.shape()[e] * d.mpMass[p] * m.enthalpy(T[c.nodes()[e]]);
    return h;
  }
};

std::vector<double> transferred(Moved& m, const hotm::Material& mat, const std::vector<double>& T0) {
  std::vector<const hotm::Material*> pm(static_cast<std::size_t>(m.d.numPoints()), &mat);
  hotm::EnthalpyTransfer t(pm);
  t.before(m.d, m.before, T0.data());
  hotm::mv_t T(m.d.ownedNodeMap, 1);
  {
    auto v = T.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (hotm::LO a = 0; a < m.d.numOwnedNodes; ++a) v(a, 0) = T0[a];
  }
  EXPECT_EQ(t.after(m.d, m.after, T), 0);
  auto v = T.getLocalViewHost(Tpetra::Access::ReadOnly);
  return std::vector<double>(v.data(), v.data() + m.d.numOwnedNodes);
}

}  // namespace

TEST(EnthalpyTransfer, KeepsTheLumpedEnthalpyAcrossAReconnection) {
  Moved m;
  LatentMaterial mat;
  // A steep temperature field through the melting interval: 1800 K to 2050 K over the cube in x and z.
  std::vector<double> T0(static_cast<std::size_t>(m.d.numOwnedNodes));
  for (std::size_t a = 0; a < T0.size(); ++a)
    T0[a] = 1800.0 + 2.5e6 * (m.d.nodeX0[3 * a] + m.d.nodeX0[3 * a + 2]);
  const double h0 = m.enthalpy(m.before, mat, T0);
  const double lost = m.enthalpy(m.after, mat, T0) - h0;  // what keeping T_a does
  const std::vector<double> T1 = transferred(m, mat, T0);
  const double kept = m.enthalpy(m.after, mat, T1) - h0;
  std::printf("enthalpy change: keeping T %.3e, with the transfer %.3e (of %.3e J)\n", lost, kept, h0);
  EXPECT_GT(std::abs(lost), 1e-7 * std::abs(h0));  // the motion does move enthalpy between nodes
  EXPECT_LT(std::abs(kept), 1e-12 * std::abs(h0));  // the transfer keeps it: round-off and Newton tolerance
  // Local: a node's temperature moves by at most the field's variation across a support (250 K / 5 cells * 3).
  double change = 0;
  for (std::size_t a = 0; a < T0.size(); ++a) change = std::max(change, std::abs(T1[a] - T0[a]));
  EXPECT_LT(change, 150.0);
}

TEST(EnthalpyTransfer, LeavesAUniformTemperatureUnchanged) {
  Moved m;
  LatentMaterial mat;
  const std::vector<double> T0(static_cast<std::size_t>(m.d.numOwnedNodes), 1925.0);  // inside the interval
  const std::vector<double> T1 = transferred(m, mat, T0);
  for (std::size_t a = 0; a < T0.size(); ++a) EXPECT_NEAR(T1[a], 1925.0, 1e-9);
}
