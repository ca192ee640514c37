// The BVH's nodes as the traversal reads them: eight children per node, their boxes side by side
// so that one SIMD pass tests all eight (Embree's BVH8 layout). Made from the binary tree by
// pulling up, into each node, the descendants of its largest children.
#pragma once

#include <cstdint>
#include <vector>

#include "accel/bvh_build.h"
#include "accel/lanes.h"

namespace raycast {

struct alignas(64) WideNode {
  // Eight: a ray visits fewer nodes than in a four-wide tree (half as many levels), and the eight
  // boxes are one AVX-512 pass (two AVX2 ones).
  static constexpr int kWidth = 8;
  static constexpr std::uint32_t kEmpty = ~0u;  // count of a lane that holds no child

  // Child boxes by axis, then child: lo[axis][child], in floats rounded outwards from the binary
  // tree's doubles, so each still holds its child's box (Embree's nodes are floats too): a node is
  // half the bytes, and the traversal tests them in doubles all the same. An empty
  // lane's box is +inf on every side: a ray enters it at t = +inf, if at all, which the traversal
  // counts as a miss. A node is four cache lines.
  float lo[3][kWidth], hi[3][kWidth];
  std::uint32_t child[kWidth];  // interior child: its node index; leaf child: its first slot
  std::uint32_t count[kWidth];  // leaf child: its slots; 0: an interior child; kEmpty: none
};

// Allocated, not filled: widen() writes every node, its subtrees side by side, and so also takes
// the page faults of first touching the memory on every core.
using WideNodes = std::vector<WideNode, UninitialisedAllocator<WideNode>>;

// The wide tree of a binary one: root first. Empty for an empty tree.
WideNodes widen(const BinaryNodes& binary);

}  // namespace raycast
