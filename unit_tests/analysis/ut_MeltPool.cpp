// Melt-pool metrics on hand-made point sets whose answers are exact: unit cubes of edge a at their centres, so
// that a liquid block of cells is measured as the block itself. The points are dealt out round-robin over the
// ranks, so the 2-rank run checks the reductions.
#include <gtest/gtest.h>

#include <Teuchos_Array.hpp>
#include <Teuchos_DefaultComm.hpp>

#include <functional>

#include "analysis/Hotm_MeltPool.hpp"
#include "parallel/Hotm_Distribution.hpp"

namespace {

using hotm::LocalDiscretization;
using hotm::MeltPoolAnalysis;

constexpr double a = 1e-6;  // cell edge (m)

// Substrate: cells [-20, 20) x [-10, 10) x [-6, 0) (region 0, body 0). Particles: body 1 a 2x2x2 block at
// x in [0, 2), body 2 a 2x2x2 block at x in [4, 6), body 3 at x in [14, 16) but y in [30, 32) (outside the box);
// all at y in [-1, 1) except body 3, z in [1, 3), region 1.
struct Bed {
  LocalDiscretization d;
  std::vector<double> cellX;  // 3 per point, the cell's lower corner in units of a (for choosing the liquid)
  Bed(int rank, int size) {
    d.regionNames = {"Substrate", "Powder"};
    d.numBodies = 4;
    long long k = 0;
    const auto add = [&](int i, int j, int l, int region, int body) {
      if (k++ % size != rank) return;
      for (double c : {(i + 0.5) * a, (j + 0.5) * a, (l + 0.5) * a}) d.mpX.push_back(c);
      for (double c : {double(i), double(j), double(l)}) cellX.push_back(c);
      d.mpVolume.push_back(a * a * a);
      d.mpVolume0.push_back(a * a * a);
      d.mpRegion.push_back(region);
      d.mpBody.push_back(body);
      d.mpGid.push_back(k);
    };
    for (int i = -20; i < 20; ++i)
      for (int j = -10; j < 10; ++j)
        for (int l = -6; l < 0; ++l) add(i, j, l, 0, 0);
    const int x0[3] = {0, 4, 14}, y0[3] = {-1, -1, 30};
    for (int b = 0; b < 3; ++b)
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
          for (int l = 1; l < 3; ++l) add(x0[b] + i, y0[b] + j, l, 1, b + 1);
    // One owned substrate node at the top (z = 0) on rank 0: the default substrate top.
    if (rank == 0) {
      d.numOwnedNodes = 1;
      d.nodeX0 = {0, 0, 0};
      d.nodeRegion = {0};
    }
  }
  std::vector<double> phase(const std::function<bool(double, double, double, int)>& liquid) const {
    std::vector<double> p(d.mpVolume.size());
    for (std::size_t q = 0; q < p.size(); ++q)
      p[q] = liquid(cellX[3 * q], cellX[3 * q + 1], cellX[3 * q + 2], d.mpBody[q]) ? 1.0 : 0.0;
    return p;
  }
};

Teuchos::ParameterList meltPoolList() {
  Teuchos::ParameterList p;
  MeltPoolAnalysis::schema()->validate(p, {"test.xml", {"HOTM", "Melt Pool"}});
  return p;
}

TEST(MeltPool, PoolSizeOfABlock) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  Bed bed(comm->getRank(), comm->getSize());
  Teuchos::ParameterList p = meltPoolList();
  MeltPoolAnalysis m(p, {"test.xml", {"HOTM", "Melt Pool"}});
  m.setup(bed.d, *comm);
  EXPECT_DOUBLE_EQ(m.substrateTop(), 0.0);
  // Liquid: substrate cells x in [-5, 7), y in [-3, 2), z in [-4, 0): 12 x 5 x 4 cells.
  const auto ph = bed.phase([](double x, double y, double z, int b) {
    return b == 0 && x >= -5 && x < 7 && y >= -3 && y < 2 && z >= -4;
  });
  const auto s = m.update(bed.d, ph.data(), *comm);
  EXPECT_NEAR(s.length, 12 * a, 1e-12 * a);
  EXPECT_NEAR(s.width, 5 * a, 1e-12 * a);
  EXPECT_NEAR(s.depth, 4 * a, 1e-12 * a);
  EXPECT_NEAR(s.volume, 240 * a * a * a, 1e-9 * a * a * a);
  // Scanning along y: length and width swap.
  p.set("Scan Direction", Teuchos::Array<double>({0, 2, 0}));
  MeltPoolAnalysis my(p, {"test.xml", {"HOTM", "Melt Pool"}});
  my.setup(bed.d, *comm);
  const auto sy = my.update(bed.d, ph.data(), *comm);
  EXPECT_NEAR(sy.length, 5 * a, 1e-12 * a);
  EXPECT_NEAR(sy.width, 12 * a, 1e-12 * a);
  // Nothing liquid: all zero.
  const auto none = m.update(bed.d, bed.phase([](double, double, double, int) { return false; }).data(), *comm);
  EXPECT_EQ(none.length, 0.0);
  EXPECT_EQ(none.depth, 0.0);
  EXPECT_EQ(none.volume, 0.0);
}

TEST(MeltPool, TrackSectionsAndParticles) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  Bed bed(comm->getRank(), comm->getSize());
  Teuchos::ParameterList p = meltPoolList();
  p.set("Section Length", 2 * a);
  p.set("Track Start", 0.0);
  p.set("Track End", 8 * a);
  p.set("Particle Box Upper", Teuchos::Array<double>({1, 10 * a, 1}));
  MeltPoolAnalysis m(p, {"test.xml", {"HOTM", "Melt Pool"}});
  m.setup(bed.d, *comm);
  // Step 1: x in [-4, 4), y in [-2, 2) (4 cells wide), 2 cells deep, and all of particle 1.
  m.update(bed.d, bed.phase([](double x, double y, double z, int b) {
    return (b == 0 && x >= -4 && x < 4 && y >= -2 && y < 2 && z >= -2) || b == 1;
  }).data(), *comm);
  // Step 2: x in [4, 10), y in [-3, 3) (6 wide), 3 deep, and half of particle 2; the first block has solidified.
  m.update(bed.d, bed.phase([](double x, double y, double z, int b) {
    return (b == 0 && x >= 4 && x < 10 && y >= -3 && y < 3 && z >= -3) || (b == 2 && z < 2);
  }).data(), *comm);
  const auto t = m.track(bed.d, *comm);
  // The track spans cell centres -3.5 a .. 9.5 a: sections of 2 a from -3.5 a, 7 in all.
  ASSERT_EQ(t.sections.size(), 7u);
  for (const auto& s : t.sections) {
    const double x = s.s / a;  // section centre
    const bool second = x > 4;
    // Particle 1 (x in [0, 2)) and particle 2 (x in [4, 6)) add no width (y in [-1, 1)) and no depth.
    EXPECT_NEAR(s.width, (second ? 6 : 4) * a, 1e-12 * a) << "section at " << x;
    EXPECT_NEAR(s.depth, (second ? 3 : 2) * a, 1e-12 * a) << "section at " << x;
  }
  // Centres -2.5, -0.5, 1.5, 3.5, 5.5, 7.5, 9.5 (a): those in [0, 8] are 1.5, 3.5 (first block), 5.5, 7.5.
  EXPECT_EQ(t.sectionsCounted, 4);
  EXPECT_NEAR(t.meanWidth, 5 * a, 1e-12 * a);
  EXPECT_NEAR(t.maxWidth, 6 * a, 1e-12 * a);
  EXPECT_NEAR(t.meanDepth, 2.5 * a, 1e-12 * a);
  EXPECT_NEAR(t.maxDepth, 3 * a, 1e-12 * a);
  // Particles 1 and 2 are in the box (3 is not): 1 melted entirely, 2 in part.
  EXPECT_EQ(t.particles, 2);
  EXPECT_EQ(t.meltedParticles, 1);
  EXPECT_EQ(t.touchedParticles, 2);
  EXPECT_NEAR(t.meltedParticleRatio, 0.5, 1e-14);
}

TEST(MeltPool, BadInput) {
  const auto comm = Teuchos::DefaultComm<int>::getComm();
  Bed bed(comm->getRank(), comm->getSize());
  Teuchos::ParameterList p = meltPoolList();
  p.set("Substrate Regions", Teuchos::Array<std::string>({"Substrat"}));
  MeltPoolAnalysis m(p, {"test.xml", {"HOTM", "Melt Pool"}});
  try {
    m.setup(bed.d, *comm);
    FAIL() << "an unknown region was accepted";
  } catch (const hotm::InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("Substrate Regions"), std::string::npos) << w;
    EXPECT_NE(w.find("did you mean 'Substrate'"), std::string::npos) << w;
  }
  Teuchos::ParameterList q = meltPoolList();
  q.set("Scan Direction", Teuchos::Array<double>({0, 0, 1}));
  EXPECT_THROW(MeltPoolAnalysis(q, {"test.xml", {"HOTM", "Melt Pool"}}), hotm::InputError);
}

}  // namespace
