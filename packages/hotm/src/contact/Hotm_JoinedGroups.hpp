#pragma once
// Which contact groups have joined into one body by seizing (docs/contact.md, "one free surface"): the connected
// components of the graph whose edges are the seizures (point of group g holds group g'). Two drops that seized
// each other form one liquid body with one free surface: its curvature is fitted across both meshes.
#include <Teuchos_Comm.hpp>

#include <vector>

namespace hotm {

// numGroups: groups 0..numGroups-1; localPairs: flat (g, g') seizures this rank knows. Collective. Returns, per
// group, the smallest group of its component (the same on every rank, whatever the partition).
std::vector<int> joinedGroups(int numGroups, const std::vector<int>& localPairs, const Teuchos::Comm<int>& comm);

}  // namespace hotm
