#pragma once
// The adaptive thermal step's sub-step sizes (Time/Adaptive). A thermal step covers an interval (one global step,
// or with mechanics the whole mechanical steps since the last thermal step) in sub-steps of the controller's
// proposal h; the last one is cut to end the interval.
//
// The proposal after an accepted sub-step grows from the proposal, not from the sub-step taken: a sub-step cut
// to end the interval (often a sliver of one mechanical step) says nothing about the step the solution allows,
// and growing from it made h fall to about the mechanical step and stay there (316 thermal sub-steps in the
// first 5 us of the melt track, docs/main_job.md). The temperature-change cap still scales the sub-step taken:
// h_next <= taken * 0.9 * Maximum Temperature Change / change (the change is about proportional to the step).
namespace hotm {

// The size of the next sub-step: the proposal h, or all of what remains of the interval when that is at most
// h + slack (no sliver left after it; slack: with mechanics the mechanical step, which sets the interval's
// granularity, else 1e-3 h).
double thermalSubstep(double proposal, double remaining, double slack);

// The proposal after an accepted sub-step of size `taken` (<= proposal) whose largest nodal temperature change
// was `change` (K): min(maxStep, max(proposal, taken) * growth, taken * 0.9 * maxChange / change), and not below
// 0.2 taken.
double nextThermalProposal(double proposal, double taken, double change, double maxChange, double growth, double maxStep);

}  // namespace hotm
