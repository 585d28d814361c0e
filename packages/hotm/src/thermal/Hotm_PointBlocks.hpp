#pragma once
// Blocks of consecutive material points with their node lists, the layout of the matrix-free copy
// (thermal/Hotm_CompressedGradients): an entry's node is named by its place in its
// block's list (16 bits), so a product gathers x into a block buffer and accumulates y in another, both in L1/L2,
// and adds the buffer into y once per block node. The mesh's point order is already local: a block of 1,024
// points touches about 1,100 distinct nodes.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hotm {

struct PointBlocks {
  std::vector<int> nodes;               // per block, its nodes (overlap-local) in order of first appearance
  std::vector<std::int64_t> nodeStart;  // blocks + 1: each block's first entry in nodes
  std::vector<std::size_t> pointStart;  // blocks + 1: each block's first point
  std::size_t maxNodes = 0;             // the most nodes of one block
  std::vector<std::uint16_t> local;     // per support entry: its node's place in its block's list

  // Cuts np points (entry offsets off, overlap-local nodes) into blocks of at most maxPoints points and
  // maxBlockNodes (<= 65,536) distinct nodes. False, and no blocks, if one support alone has more nodes.
  bool build(const std::int64_t* off, std::size_t np, const int* entryNodes, std::size_t maxPoints,
             std::size_t maxBlockNodes);
  void clear();
  std::size_t numBlocks() const { return pointStart.empty() ? 0 : pointStart.size() - 1; }
  std::size_t bytes() const;  // with the scratch kept for the next build

 private:
  std::vector<std::uint32_t> stamp_;  // per node: the last block that listed it
  std::vector<std::uint16_t> place_;  // per node: its place in that block's list
};

}  // namespace hotm
