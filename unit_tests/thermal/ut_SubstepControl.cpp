// The adaptive thermal sub-step (thermal/Hotm_SubstepControl): after a sub-step cut to end its interval the
// proposal grows from the proposal, not from the cut sub-step; the temperature-change cap still holds.
#include <gtest/gtest.h>

#include "thermal/Hotm_SubstepControl.hpp"

TEST(SubstepControl, GrowthAfterACutSubstepStartsFromTheProposal) {
  const double growth = 1.5, maxChange = 50, maxStep = 4e-6;
  // A 1 us proposal, the interval's last sub-step cut to a 20 ns sliver that changed T by 0.1 K: the next
  // proposal is 1.5 us (growth from the proposal). Growing from the sliver gave 30 ns: the collapse of the melt
  // track.
  EXPECT_DOUBLE_EQ(hotm::nextThermalProposal(1e-6, 2e-8, 0.1, maxChange, growth, maxStep), 1.5e-6);
  // 1 K in 20 ns extrapolates to 50 K in 1 us: the cap allows 0.9 us.
  EXPECT_DOUBLE_EQ(hotm::nextThermalProposal(1e-6, 2e-8, 1.0, maxChange, growth, maxStep), 2e-8 * 0.9 * 50);
  // The cap scales the sub-step taken: 20 ns changing T by 40 K allows 0.9 * 50 / 40 * 20 ns = 22.5 ns.
  EXPECT_DOUBLE_EQ(hotm::nextThermalProposal(1e-6, 2e-8, 40.0, maxChange, growth, maxStep), 2e-8 * 0.9 * 50 / 40);
  // An uncut sub-step: the old rule, min(growth, 0.9 maxChange / change) times the step, at least 0.2 of it.
  EXPECT_DOUBLE_EQ(hotm::nextThermalProposal(1e-6, 1e-6, 10.0, maxChange, growth, maxStep), 1.5e-6);
  EXPECT_DOUBLE_EQ(hotm::nextThermalProposal(1e-6, 1e-6, 60.0, maxChange, growth, maxStep), 0.75e-6);
  EXPECT_DOUBLE_EQ(hotm::nextThermalProposal(1e-6, 1e-6, 1000.0, maxChange, growth, maxStep), 0.2e-6);
  EXPECT_DOUBLE_EQ(hotm::nextThermalProposal(1e-6, 1e-6, 0.0, maxChange, growth, maxStep), 1.5e-6);
  EXPECT_DOUBLE_EQ(hotm::nextThermalProposal(3e-6, 3e-6, 0.0, maxChange, growth, maxStep), maxStep);
}

TEST(SubstepControl, NoSliverAtTheIntervalsEnd) {
  // Without mechanics the slack is 1e-3 h: the rest is taken whole when within 0.1% of the proposal.
  EXPECT_DOUBLE_EQ(hotm::thermalSubstep(1e-6, 1.0005e-6, 1e-9), 1.0005e-6);
  EXPECT_DOUBLE_EQ(hotm::thermalSubstep(1e-6, 1.01e-6, 1e-9), 1e-6);
  EXPECT_DOUBLE_EQ(hotm::thermalSubstep(1e-6, 0.4e-6, 1e-9), 0.4e-6);
  // With mechanics the interval is whole mechanical steps: it overshoots a 1 us proposal by up to one (31 ns),
  // which is one sub-step, not a 1 us sub-step and a 25 ns sliver.
  EXPECT_DOUBLE_EQ(hotm::thermalSubstep(1e-6, 1.025e-6, 3.1e-8), 1.025e-6);
  EXPECT_DOUBLE_EQ(hotm::thermalSubstep(1e-6, 2.0e-6, 3.1e-8), 1e-6);
}
