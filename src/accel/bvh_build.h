// Building the BVH's binary tree: binned SAH over the shapes' boxes. The BVH then gathers
// it into nodes of eight (bvh_wide.h).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "accel/uninitialised_allocator.h"
#include "shapes/shape.h"

namespace raycast {

// One node of the binary tree: a box that holds every shape below it, and either two children
// (stored next to each other) or a range of leaf slots.
struct BinaryNode {
  double lo[3], hi[3];  // world space, grown by a hair so that rounding never loses a hit
  std::uint32_t first;  // interior: the first child's index (the second follows); leaf: first slot
  std::uint32_t count;  // leaf: how many slots; 0 for an interior node
};

using BinaryNodes = std::vector<BinaryNode, UninitialisedAllocator<BinaryNode>>;

struct BvhBuild {
  BinaryNodes nodes;                 // root first, children side by side
  std::vector<std::uint32_t> order;  // scene index of each leaf slot, in slot order
};

BvhBuild build_bvh(const std::vector<std::unique_ptr<Shape>>& shapes, int max_leaf);

}  // namespace raycast
