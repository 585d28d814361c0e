#include "thermal/Hotm_SubstepControl.hpp"

#include <algorithm>

namespace hotm {

double thermalSubstep(double proposal, double remaining, double slack) {
  return remaining <= proposal + slack ? remaining : proposal;
}

double nextThermalProposal(double proposal, double taken, double change, double maxChange, double growth, double maxStep) {
  double h = std::max(proposal, taken) * growth;
  if (change > 0) h = std::min(h, taken * 0.9 * maxChange / change);
  return std::min(maxStep, std::max(h, 0.2 * taken));
}

}  // namespace hotm
