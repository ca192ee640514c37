// Building the BVH's binary tree: binned SAH over the shapes' boxes. The BVH then gathers
// it into nodes of four (bvh_wide.h).
#pragma once

#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "shapes/shape.h"

namespace raycast {

// One node of the binary tree: a box that holds every shape below it, and either two children
// (stored next to each other) or a range of leaf slots.
struct BinaryNode {
  double lo[3], hi[3];  // world space, grown by a hair so that rounding never loses a hit
  std::uint32_t first;  // interior: the first child's index (the second follows); leaf: first slot
  std::uint32_t count;  // leaf: how many slots; 0 for an interior node
};

// An allocator that leaves new elements uninitialised: the builder makes room for the 2n nodes a
// tree over n shapes may need and writes only those it uses, so memory it never reaches is never
// touched (and never resident); shrinking the vector to the nodes used then copies nothing.
template <typename T>
struct UninitialisedAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template <typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
  template <typename U>
  void construct(U* at) noexcept {
    ::new (static_cast<void*>(at)) U;  // default-initialised: nothing written
  }
  template <typename U, typename... Args>
  void construct(U* at, Args&&... args) {
    ::new (static_cast<void*>(at)) U(std::forward<Args>(args)...);
  }
};

using BinaryNodes = std::vector<BinaryNode, UninitialisedAllocator<BinaryNode>>;

struct BvhBuild {
  BinaryNodes nodes;                 // root first, children side by side
  std::vector<std::uint32_t> order;  // scene index of each leaf slot, in slot order
};

BvhBuild build_bvh(const std::vector<std::unique_ptr<Shape>>& shapes, int max_leaf);

}  // namespace raycast
