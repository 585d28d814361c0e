#include "thermal/Hotm_PointBlocks.hpp"

#include <algorithm>

namespace hotm {

bool PointBlocks::build(const std::int64_t* off, std::size_t np, const int* entryNodes, std::size_t maxPoints,
                        std::size_t maxBlockNodes) {
  const std::size_t entries = np ? static_cast<std::size_t>(off[np]) : 0;
  local.resize(entries);
  nodes.clear();
  nodeStart.assign(1, 0);
  pointStart.assign(1, 0);
  maxNodes = 0;
  std::fill(stamp_.begin(), stamp_.end(), 0u);
  std::uint32_t block = 1;  // the stamps of this build start at 1
  std::size_t count = 0, p0 = 0;
  maxPoints = std::max<std::size_t>(maxPoints, 1);
  for (std::size_t p = 0; p < np; ++p) {
    const std::int64_t b = off[p], e1 = off[p + 1];
    if (static_cast<std::size_t>(e1 - b) > maxBlockNodes) {
      clear();
      return false;
    }
    if (p > p0 && (p - p0 == maxPoints || count + static_cast<std::size_t>(e1 - b) > maxBlockNodes)) {  // close the block
      pointStart.push_back(p);
      nodeStart.push_back(static_cast<std::int64_t>(nodes.size()));
      maxNodes = std::max(maxNodes, count);
      ++block;
      count = 0;
      p0 = p;
    }
    for (std::int64_t e = b; e < e1; ++e) {
      const auto a = static_cast<std::size_t>(entryNodes[e]);
      if (a >= stamp_.size()) {
        stamp_.resize(2 * a + 1, 0u);
        place_.resize(2 * a + 1);
      }
      if (stamp_[a] != block) {
        stamp_[a] = block;
        place_[a] = static_cast<std::uint16_t>(count++);
        nodes.push_back(entryNodes[e]);
      }
      local[e] = place_[a];
    }
  }
  if (np) {
    pointStart.push_back(np);
    nodeStart.push_back(static_cast<std::int64_t>(nodes.size()));
    maxNodes = std::max(maxNodes, count);
  }
  return true;
}

void PointBlocks::clear() {
  std::vector<int>().swap(nodes);
  nodeStart.assign(1, 0);
  pointStart.assign(1, 0);
  maxNodes = 0;
}

std::size_t PointBlocks::bytes() const {
  return nodes.capacity() * sizeof(int) + (nodeStart.capacity() + pointStart.capacity()) * 8 +
         (local.capacity() + place_.capacity()) * sizeof(std::uint16_t) + stamp_.capacity() * sizeof(std::uint32_t);
}

}  // namespace hotm
