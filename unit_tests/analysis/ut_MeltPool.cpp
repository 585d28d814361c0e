// Melt-pool measures on fields whose isotherm is known exactly: nodal values of a linear temperature, which the LME
// interpolant reproduces exactly (Arroyo & Ortiz 2006), on a jittered Kuhn cube of 6 x 6 x 6 cells of 10 um. The
// isotherm is then a plane, and the pool's extents and volume are those of the cube cut by it: the sub-cell
// measures must find them to the root-finding tolerance (the cell-count estimates they replace were off by up to a
// point spacing). Serial (each rank alone): the partition independence is checked by the 2-rank verification runs.
#include <gtest/gtest.h>

#include <Teuchos_Array.hpp>
#include <Teuchos_DefaultSerialComm.hpp>

#include <functional>

#include "analysis/Hotm_CellFraction.hpp"
#include "analysis/Hotm_MeltPool.hpp"
#include "parallel/Hotm_Distribution.hpp"
#include "../support/Hotm_TestDiscretizations.hpp"

namespace {

using hotm::MeltPoolAnalysis;

constexpr double L = 60e-6;  // cube edge (m)
const hotm::InputContext kCtx{"test.xml", {"HOTM", "Melt Pool"}};

struct Cube {
  hotm::test::KuhnCubeConnectivity k{6};
  Teuchos::SerialComm<int> comm;
  std::vector<double> nodeT, pointT;
  Cube() {
    k.d.regionNames = {"Substrate"};
    k.d.nodeRegion.assign(static_cast<std::size_t>(k.d.numOwnedNodes), 0);
  }
  // Nodal coefficients of T(x) (linear: the interpolant is T itself) and the points' values.
  hotm::MeltPoolField field(const std::function<double(const double*)>& T) {
    const std::size_t nn = static_cast<std::size_t>(k.d.numOverlapNodes()), np = static_cast<std::size_t>(k.d.numPoints());
    nodeT.resize(nn);
    for (std::size_t a = 0; a < nn; ++a) nodeT[a] = T(&k.d.nodeX0[3 * a]);
    pointT.assign(np, 0.0);
    for (std::size_t p = 0; p < np; ++p)
      for (std::int64_t j = k.c.offsets()[p]; j < k.c.offsets()[p + 1]; ++j) pointT[p] += k.c.shape()[j] * nodeT[k.c.nodes()[j]];
    hotm::MeltPoolField f;
    f.pointT = pointT.data();
    f.nodeT = nodeT.data();
    f.nodeX = k.d.nodeX0.data();
    f.offsets = k.c.offsets().data();
    f.nodes = k.c.nodes().data();
    f.gradient = k.c.gradient().data();
    f.lme = k.mp.lme;
    return f;
  }
  std::unique_ptr<MeltPoolAnalysis> analysis(Teuchos::ParameterList p) {
    MeltPoolAnalysis::schema()->validate(p, kCtx);
    auto m = std::make_unique<MeltPoolAnalysis>(p, kCtx);
    m->setup(k.d, k.d.nodeX0.data(), {}, comm);
    return m;
  }
};

Teuchos::ParameterList isothermList(double Tm) {
  Teuchos::ParameterList p;
  p.set("Isotherm Temperature", Tm);
  return p;
}

TEST(MeltPool, PlaneIsothermAcrossTheScan) {
  Cube c;
  auto m = c.analysis(isothermList(750.0));
  // T = 1000 K - 1e7 K/m x: T_m = 750 K at x = 25 um (between the nodes at 20 and 30 um).
  const auto s = m->update(c.k.d, c.field([](const double* x) { return 1000.0 - 1e7 * x[0]; }), c.comm);
  EXPECT_NEAR(s.length, 25e-6, 1e-9 * L);
  EXPECT_NEAR(s.width, L, 1e-6 * L);  // the pool reaches the faces y = 0 and y = L
  EXPECT_NEAR(s.depth, L, 1e-6 * L);
  EXPECT_NEAR(s.volume, 25e-6 * L * L, 1e-9 * L * L * L);  // T is linear in every tet: the clipped volumes are exact
}

TEST(MeltPool, PlaneIsothermBelowTheTop) {
  Cube c;
  auto m = c.analysis(isothermList(750.0));
  // Hot at the top z = L: T_m at z = L - 17 um; depth 17 um below the substrate top (the highest node, z = L).
  const auto s = m->update(c.k.d, c.field([](const double* x) { return 750.0 + 1e7 * (x[2] - (L - 17e-6)); }), c.comm);
  EXPECT_NEAR(m->substrateTop(), L, 1e-15);
  EXPECT_NEAR(s.depth, 17e-6, 1e-9 * L);
  EXPECT_NEAR(s.length, L, 1e-6 * L);
  EXPECT_NEAR(s.volume, 17e-6 * L * L, 1e-9 * L * L * L);
  const auto t = m->track(c.k.d, c.comm);
  // 5 um sections k L_s <= x < (k + 1) L_s; the nodes of the face x = L may open a thirteenth.
  ASSERT_GE(t.sections.size(), 12u);
  ASSERT_LE(t.sections.size(), 13u);
  for (const auto& sec : t.sections) {
    EXPECT_NEAR(sec.depth, 17e-6, 1e-9 * L) << "section at " << sec.s;
    EXPECT_NEAR(sec.width, L, 1e-6 * L) << "section at " << sec.s;
  }
}

TEST(MeltPool, SymmetryPlaneGivesTheWholePool) {
  Cube c;
  Teuchos::ParameterList p = isothermList(750.0);
  // The cube as the half y >= 0 of a pool mirrored in y = 0: the isotherm y = 22 um is the half width.
  p.set("Symmetry Planes", Teuchos::Array<std::string>({"y = 0"}));
  auto m = c.analysis(p);
  const auto s = m->update(c.k.d, c.field([](const double* x) { return 750.0 - 1e7 * (x[1] - 22e-6); }), c.comm);
  EXPECT_NEAR(s.width, 44e-6, 1e-9 * L);
  EXPECT_NEAR(s.volume, 2 * 22e-6 * L * L, 1e-9 * L * L * L);
  EXPECT_NEAR(s.length, L, 1e-6 * L);
  // A plane through the domain, or an oblique one, is an input error.
  Teuchos::ParameterList q = isothermList(750.0);
  q.set("Symmetry Planes", Teuchos::Array<std::string>({"x = 30e-6"}));
  EXPECT_THROW(c.analysis(q), hotm::InputError);
  Teuchos::ParameterList r = isothermList(750.0);
  r.set("Scan Direction", Teuchos::Array<double>({1, 1, 0}));
  r.set("Symmetry Planes", Teuchos::Array<std::string>({"y = 0"}));
  EXPECT_THROW(c.analysis(r), hotm::InputError);
  Teuchos::ParameterList bad = isothermList(750.0);
  bad.set("Symmetry Planes", Teuchos::Array<std::string>({"z = 0"}));
  EXPECT_THROW(c.analysis(bad), hotm::InputError);
}

TEST(MeltPool, TrackIsTheUnionOfThePools) {
  Cube c;
  auto m = c.analysis(isothermList(750.0));
  // Step 1: the isotherm x = 25 um; step 2: x = 45 um (the pool moved on); the track is the union, x <= 45 um.
  m->update(c.k.d, c.field([](const double* x) { return 1000.0 - 1e7 * x[0]; }), c.comm);
  const auto s2 = m->update(c.k.d, c.field([](const double* x) { return 750.0 - 1e7 * (x[0] - 45e-6); }), c.comm);
  EXPECT_NEAR(s2.length, 45e-6, 1e-9 * L);
  const auto t = m->track(c.k.d, c.comm);
  ASSERT_EQ(t.sections.size(), 9u);  // sections up to x = 45 um
  EXPECT_NEAR(t.maxWidth, L, 1e-6 * L);
  EXPECT_NEAR(t.meanWidth, L, 1e-6 * L);
}

TEST(MeltPool, BadInput) {
  Cube c;
  Teuchos::ParameterList p = isothermList(750.0);
  p.set("Substrate Regions", Teuchos::Array<std::string>({"Substrat"}));
  try {
    c.analysis(p);
    FAIL() << "an unknown region was accepted";
  } catch (const hotm::InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("Substrate Regions"), std::string::npos) << w;
    EXPECT_NE(w.find("did you mean 'Substrate'"), std::string::npos) << w;
  }
  Teuchos::ParameterList q;
  q.set("Scan Direction", Teuchos::Array<double>({0, 0, 1}));
  MeltPoolAnalysis::schema()->validate(q, kCtx);
  EXPECT_THROW(MeltPoolAnalysis(q, kCtx), hotm::InputError);
  Teuchos::ParameterList r;
  r.set("Symmetry Planes", Teuchos::Array<std::string>({"y = zero"}));
  MeltPoolAnalysis::schema()->validate(r, kCtx);
  EXPECT_THROW(MeltPoolAnalysis(r, kCtx), hotm::InputError);
}

// The fraction of a tetrahedron below a level of a linear field: the B-spline of its vertex values.
TEST(CellFraction, TetFractions) {
  const double t[4] = {0, 1, 2, 3};
  EXPECT_DOUBLE_EQ(hotm::tetFractionBelow(t, 0.0), 0.0);
  EXPECT_NEAR(hotm::tetFractionBelow(t, 1.0), 1.0 / 6.0, 1e-15);      // (1)^3 / (1 * 2 * 3)
  EXPECT_NEAR(hotm::tetFractionBelow(t, 1.5), 0.5, 1e-15);            // symmetric values
  EXPECT_NEAR(hotm::tetFractionBelow(t, 2.0), 1.0 - 1.0 / 6.0, 1e-15);
  // Coincident values (a face parallel to the levels) are no special case.
  const double u[4] = {0, 0, 1, 1};
  EXPECT_NEAR(hotm::tetFractionBelow(u, 0.5), 0.5, 1e-12);
  const double v[4] = {0, 0, 0, 1};
  EXPECT_NEAR(hotm::tetFractionBelow(v, 0.5), 1.0 - 0.125, 1e-12);  // the cap above is (1/2)^3 of the tet
  // The mean of a smooth step against its sharp limit: a narrow step gives the clipped fraction.
  const auto narrow = [](double T) { return 0.5 * std::erfc(-(T - 1.5) / (1e-3 * std::sqrt(2.0))); };
  EXPECT_NEAR(hotm::tetMeanOf(t, narrow, 1.5 - 4e-3, 1.5 + 4e-3), 0.5, 1e-6);
}

}  // namespace
