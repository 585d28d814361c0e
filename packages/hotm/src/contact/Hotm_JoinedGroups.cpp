#include "contact/Hotm_JoinedGroups.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <numeric>

namespace hotm {

std::vector<int> joinedGroups(int numGroups, const std::vector<int>& pairs, const Teuchos::Comm<int>& comm) {
  const std::size_t n = static_cast<std::size_t>(std::max(numGroups, 0));
  std::vector<int> label(n), next(n);
  std::iota(label.begin(), label.end(), 0);
  if (n == 0) return label;
  // Union-find of the local pairs on top of the labels agreed so far, then the minimum over ranks: each round
  // joins across ranks what one rank's pairs connect; it stops when no rank changes a label (a chain of k ranks'
  // pairs needs at most k rounds).
  for (;;) {
    std::vector<int> parent = label;
    const auto find = [&](int g) {
      while (parent[g] != g) g = parent[g] = parent[parent[g]];
      return g;
    };
    for (std::size_t i = 0; i + 1 < pairs.size(); i += 2) {
      const int a = find(pairs[i]), b = find(pairs[i + 1]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
    for (std::size_t g = 0; g < n; ++g) parent[g] = find(static_cast<int>(g));
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MIN, static_cast<int>(n), parent.data(), next.data());
    // The minimum of labels that are each a group of the same component is one too; re-root through it.
    for (std::size_t g = 0; g < n; ++g) next[g] = next[static_cast<std::size_t>(next[g])];
    int changed = next != label ? 1 : 0, any = 0;
    Teuchos::reduceAll(comm, Teuchos::REDUCE_MAX, changed, Teuchos::outArg(any));
    label.swap(next);
    if (!any) return label;
  }
}

}  // namespace hotm
