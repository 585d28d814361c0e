// Body-aware supports (contact/Hotm_ContactSupports, docs/contact.md): a point keeps its own body's nodes, takes
// another body's only once it has seized that body (eq. 28: approaching, and the meshes within the contact
// distance), keeps them from then on; and, through a whole set-up on the test's rank count (1 or 2), bodies
// closer than a support radius no longer share nodes at rest.
#include <gtest/gtest.h>
#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "contact/Hotm_ContactSupports.hpp"
#include "core/Hotm_Error.hpp"
#include "core/Hotm_Simulation.hpp"
#include "io/Hotm_InputReader.hpp"

namespace {

using hotm::ContactSupportInput;
using hotm::kContactSlots;
using hotm::NeighborLists;

// One point at x = -0.3 (group 0) with spacing 1; own nodes at x = 0 and -0.6; nodes of group `g` at x = gapX
// (the closest, gapX from the own node at 0) and gapX + 0.5, all in one row.
struct Row {
  std::vector<double> nodes;
  std::vector<int> group;
  std::vector<double> velocity;
  std::vector<double> slots = std::vector<double>(kContactSlots, -1.0);
  NeighborLists lists;
  double point[3] = {-0.3, 0, 0}, h = 1.0;
  explicit Row(double gapX, double vOther, int g = 1) {
    const double xs[4] = {0.0, -0.6, gapX, gapX + 0.5};
    for (int i = 0; i < 4; ++i) {
      nodes.insert(nodes.end(), {xs[i], 0.0, 0.0});
      group.push_back(i < 2 ? 0 : g);
      velocity.insert(velocity.end(), {i < 2 ? 0.0 : vOther, 0.0, 0.0});
    }
    reset();
  }
  void reset() {
    lists.offsets = {0, 4};
    lists.indices = {0, 1, 2, 3};
  }
  hotm::ContactSupportStats filter(bool capture = true, double distance = 0.5) {
    const int pg = 0;
    ContactSupportInput in;
    in.pointGroup = &pg;
    in.nodeGroup = group.data();
    in.nodeVelocity = velocity.data();
    in.slots = slots.data();
    in.capture = capture;
    in.contactDistance = distance;
    return hotm::filterContactSupports(in, point, &h, 1.8, nodes.data(), lists);
  }
};

TEST(ContactSupports, OtherBodyAtRestBeyondTheContactDistanceIsLeftOut) {
  Row r(0.6, 0.0);  // 0.6 h from the nearest own node (contact distance 0.5 h), nothing moves
  const auto st = r.filter();
  EXPECT_EQ(st.captures, 0);
  EXPECT_EQ(r.lists.offsets[1], 2);
  EXPECT_EQ(r.lists.indices[0], 0);
  EXPECT_EQ(r.lists.indices[1], 1);
  EXPECT_EQ(r.slots[0], -1.0);
}

// Touching at rest (a bed resting on its substrate, a run without mechanics): eq. 28's equality seizes.
TEST(ContactSupports, OtherBodyTouchingAtRestIsSeized) {
  Row r(0.3, 0.0);
  const auto st = r.filter();
  EXPECT_EQ(st.captures, 1);
  EXPECT_EQ(r.lists.offsets[1], 4);
  EXPECT_EQ(r.slots[0], 1.0);
}

TEST(ContactSupports, ApproachingAndTouchingBodyIsSeizedWithAllItsNodes) {
  Row r(0.3, -1.0);  // 0.3 from the own node at 0 (< 0.5 h), moving towards the point
  const auto st = r.filter();
  EXPECT_EQ(st.captures, 1);
  EXPECT_EQ(st.foreignEntries, 2);  // both nodes of body 1, also the one that alone would not be touching
  EXPECT_EQ(r.lists.offsets[1], 4);
  EXPECT_EQ(r.slots[0], 1.0);
}

TEST(ContactSupports, RecedingBodyIsNotSeized) {
  Row r(0.3, +1.0);
  EXPECT_EQ(r.filter().captures, 0);
  EXPECT_EQ(r.lists.offsets[1], 2);
}

TEST(ContactSupports, ApproachingBodyBeyondTheContactDistanceIsNotSeized) {
  Row r(0.7, -1.0);  // 0.7 from the nearest own node
  EXPECT_EQ(r.filter().captures, 0);
  EXPECT_EQ(r.lists.offsets[1], 2);
  // Without the distance condition, eq. 28 within the radius alone seizes it.
  r.reset();
  EXPECT_EQ(r.filter(true, std::numeric_limits<double>::infinity()).captures, 1);
  EXPECT_EQ(r.lists.offsets[1], 4);
}

TEST(ContactSupports, SeizedBodyIsKeptWhenItRecedes) {
  Row r(0.3, -1.0);
  r.filter();
  r.velocity[6] = r.velocity[9] = +5.0;  // now moving away
  r.reset();
  const auto st = r.filter();
  EXPECT_EQ(st.captures, 0);
  EXPECT_EQ(r.lists.offsets[1], 4);
}

TEST(ContactSupports, ReplayCapturesNothing) {
  Row r(0.3, -1.0);
  const auto st = r.filter(false);
  EXPECT_EQ(st.captures, 0);
  EXPECT_EQ(r.lists.offsets[1], 2);
  EXPECT_EQ(r.slots[0], -1.0);
}

TEST(ContactSupports, FullSlotsRefuseAFurtherBody) {
  Row r(0.3, -1.0, 7);
  for (int k = 0; k < kContactSlots; ++k) r.slots[k] = 10.0 + k;
  const auto st = r.filter();
  EXPECT_EQ(st.captures, 0);
  EXPECT_EQ(st.overflow, 1);  // the touching node of body 7 was refused (the other is 0.8 away)
  EXPECT_EQ(r.lists.offsets[1], 2);
}

TEST(ContactSupports, RowsOfSeveralPointsStayConsistent) {
  // Two points: the first's foreign node is not touching its own node (1.2 apart) and is dropped, the second
  // seizes (0.3 apart): the rows compact in place.
  std::vector<double> nodes = {-0.1, 0, 0, -1, 0, 0, 0.2, 0, 0};
  std::vector<int> group = {0, 0, 1};
  std::vector<double> vel = {0, 0, 0, 0, 0, 0, -1, 0, 0};
  std::vector<double> slots(2 * kContactSlots, -1.0);
  const int pg[2] = {0, 0};
  const double pts[6] = {-3, 0, 0, 0, 0, 0}, h[2] = {1, 1};
  NeighborLists l;
  l.offsets = {0, 2, 5};
  l.indices = {1, 2, 0, 1, 2};
  ContactSupportInput in;
  in.pointGroup = pg;
  in.nodeGroup = group.data();
  in.nodeVelocity = vel.data();
  in.slots = slots.data();
  hotm::filterContactSupports(in, pts, h, 1.8, nodes.data(), l);
  EXPECT_EQ(l.offsets, (std::vector<std::int64_t>{0, 1, 4}));
  EXPECT_EQ(l.indices, (std::vector<std::int32_t>{1, 0, 1, 2}));
  EXPECT_EQ(slots[kContactSlots], 1.0);
  EXPECT_EQ(slots[0], -1.0);
}

TEST(ContactGroups, WeldedPairsJoinBodies) {
  EXPECT_EQ(hotm::contactGroups(4, {}, false), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(hotm::contactGroups(4, {3, 1, 1, 2}, false), (std::vector<int>{0, 1, 1, 1}));
  EXPECT_EQ(hotm::contactGroups(3, {}, true), (std::vector<int>{0, 0, 0}));
  EXPECT_THROW(hotm::contactGroups(3, {0, 3}, false), std::invalid_argument);
  EXPECT_THROW(hotm::contactGroups(3, {0}, false), std::invalid_argument);
  EXPECT_THROW(hotm::contactGroups(3, {2, 2}, false), std::invalid_argument);
  try {
    hotm::contactGroups(3, {0, 1, 0, 5}, false);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pair 2 names body 5, but the mesh has 3 bodies (0..2)"), std::string::npos) << e.what();
  }
}

// Two 100 um cubes 10 um apart (element size 40 um: the support radius, about 2.8 h, reaches across the gap).
// Two blocks of 100 um, h = 40 um, the second starting at x = lowerB (m).
std::string twoBlocks(const std::string& contact, double lowerB) {
  return R"X(<ParameterList name="HOTM">
  <ParameterList name="Geometry">
    <ParameterList name="A"><Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{1e-4, 1e-4, 1e-4}"/>
      <Parameter name="Element Size" type="double" value="4e-5"/></ParameterList>
    <ParameterList name="B"><Parameter name="Type" type="string" value="Box"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{)X" + std::to_string(lowerB) + R"X(, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{)X" + std::to_string(lowerB + 1e-4) + R"X(, 1e-4, 1e-4}"/>
      <Parameter name="Element Size" type="double" value="4e-5"/></ParameterList>
  </ParameterList>
  <ParameterList name="Materials"><ParameterList name="Steel"><Parameter name="Type" type="string" value="Constant Properties"/>
      <Parameter name="Density" type="double" value="8000"/><Parameter name="Specific Heat" type="double" value="500"/>
      <Parameter name="Thermal Conductivity" type="double" value="20"/></ParameterList></ParameterList>
  <ParameterList name="Regions">
    <ParameterList name="A"><Parameter name="Material" type="string" value="Steel"/></ParameterList>
    <ParameterList name="B"><Parameter name="Material" type="string" value="Steel"/></ParameterList>
  </ParameterList>
  <ParameterList name="Meshfree">)X" + contact + R"X(</ParameterList>
  <ParameterList name="Time"><Parameter name="Final Time" type="double" value="1e-6"/>
    <Parameter name="Time Step" type="double" value="1e-6"/></ParameterList>
  <ParameterList name="Output"><Parameter name="Run Directory" type="string" value="/tmp/hotm_ut_contact_never_written"/>
    <ParameterList name="fields"><Parameter name="Type" type="string" value="XDMF"/></ParameterList></ParameterList>
</ParameterList>
)X";
}

// Global sum of the support sizes of the points of body b.
double supportEntries(const hotm::Simulation& sim, int body) {
  const auto& d = sim.discretization();
  const double* n = sim.pointFields().data("support_nodes");
  double s = 0, g = 0;
  for (std::size_t p = 0; p < d.mpBody.size(); ++p)
    if (d.mpBody[p] == body) s += n[p];
  Teuchos::reduceAll(*Tpetra::getDefaultComm(), Teuchos::REDUCE_SUM, s, Teuchos::outArg(g));
  return g;
}

std::unique_ptr<hotm::Simulation> setUp(const std::string& contact, double lowerB = 1.3e-4) {
  const std::string text = twoBlocks(contact, lowerB);
  auto sim = std::make_unique<hotm::Simulation>(hotm::parseInputText(text, "ut_ContactSupports.xml"),
                                                "ut_ContactSupports.xml", text, Tpetra::getDefaultComm());
  sim->setQuiet(true);
  sim->setup();
  return sim;
}

TEST(ContactSupports, BodiesAtRestShareNoNodesWhateverTheRanks) {
  const auto seizing = setUp("");
  const auto welded = setUp(R"X(<Parameter name="Contact" type="string" value="Welded"/>)X");
  // A support of a seizing run holds only its own body's nodes: fewer entries than welded near the gap.
  const double sa = supportEntries(*seizing, 0), sb = supportEntries(*seizing, 1);
  const double wa = supportEntries(*welded, 0);
  EXPECT_GT(sa, 0);
  EXPECT_LT(sa, wa);
  EXPECT_LT(sb, supportEntries(*welded, 1));
  ASSERT_TRUE(seizing->pointFields().has("contact_bodies"));
  EXPECT_FALSE(welded->pointFields().has("contact_bodies"));
  const double* slots = seizing->pointFields().data("contact_bodies");
  for (std::size_t i = 0; i < kContactSlots * seizing->discretization().mpBody.size(); ++i) EXPECT_EQ(slots[i], -1.0);
  // 10 um apart (below the contact distance, 20 um) at rest, they touch: points near the gap seize.
  const auto touching = setUp("", 1.1e-4);
  const double* ts = touching->pointFields().data("contact_bodies");
  int seized = 0, all = 0;
  for (std::size_t i = 0; i < kContactSlots * touching->discretization().mpBody.size(); ++i) seized += ts[i] >= 0;
  Teuchos::reduceAll(*Tpetra::getDefaultComm(), Teuchos::REDUCE_SUM, seized, Teuchos::outArg(all));
  EXPECT_GT(all, 0);
  // Welded by pair: the same supports as Welded.
  const auto pair = setUp(R"X(<Parameter name="Welded Body Pairs" type="Array(double)" value="{1, 0}"/>)X");
  EXPECT_EQ(supportEntries(*pair, 0), wa);
  EXPECT_FALSE(pair->pointFields().has("contact_bodies"));
}

TEST(ContactSupports, WeldingABodyThatDoesNotExistIsAnInputError) {
  try {
    setUp(R"X(<Parameter name="Welded Body Pairs" type="Array(double)" value="{0, 2}"/>)X");
    FAIL() << "no error";
  } catch (const hotm::Error& e) {
    EXPECT_EQ(e.code(), hotm::ExitCode::Input);
    EXPECT_NE(std::string(e.what()).find("names body 2, but the mesh has 2 bodies (0..1)"), std::string::npos) << e.what();
  }
}

}  // namespace
