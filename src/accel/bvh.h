// Our own bounding volume hierarchy: a binned surface-area-heuristic build (pbrt-v4's and
// madmann91/bvh's builders are the models), nodes flattened into one array with the two
// children of a node side by side, and a nearest-child-first traversal with a fixed stack.
// Leaves hold up to kMaxLeaf shapes, packed in leaf order and tested like the linear list.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "accel/accelerator.h"
#include "accel/packed_primitives.h"

namespace raycast {

struct BvhBuild;

class Bvh final : public Accelerator {
 public:
  static constexpr int kMaxLeaf = 8;  // shapes in a leaf at most (unless they cannot be told apart)

  explicit Bvh(const std::vector<std::unique_ptr<Shape>>& shapes);

  std::optional<SceneHit> closest_hit(const Ray& ray, const Interval& interval) const override;

  // One node: a box that holds every shape below it, and either two children (stored next to
  // each other) or a range of leaf slots.
  struct Node {
    double lo[3], hi[3];   // world space, grown by a hair so that rounding never loses a hit
    std::uint32_t first;   // interior: the first child's index (the second follows); leaf: first slot
    std::uint32_t count;   // leaf: how many slots; 0 for an interior node
  };
  const std::vector<Node>& nodes() const { return nodes_; }

 private:
  Bvh(const std::vector<std::unique_ptr<Shape>>& shapes, BvhBuild&& build);

  std::vector<Node> nodes_;      // nodes_[0] is the root (none for an empty scene)
  PackedPrimitives primitives_;  // the shapes in leaf order
};

}  // namespace raycast
