// Eigen's KdBVH (median-split bounding volume hierarchy) over the scene's shapes.
#pragma once

#include <memory>
#include <vector>

#include <unsupported/Eigen/BVH>

#include "accel/accelerator.h"

namespace raycast {

// What the tree holds per shape: the shape and its position in the scene, so that a hit knows
// its scene index (for materials and exact ties) without a lookup.
struct KdBvhObject {
  const Shape* shape = nullptr;
  std::size_t index = 0;  // position in the scene's shape list
};

// The object's box, found by Eigen through argument-dependent lookup.
inline Eigen::AlignedBox3f bounding_box(const KdBvhObject& object) { return bounding_box(object.shape); }

class KdBvh final : public Accelerator {
 public:
  using Tree = Eigen::KdBVH<float, 3, KdBvhObject>;

  explicit KdBvh(const std::vector<std::unique_ptr<Shape>>& shapes);

  std::optional<SceneHit> closest_hit(const Ray& ray, const Interval& interval) const override;
  bool counts_tests() const override { return true; }
  std::optional<SceneHit> closest_hit_counted(const Ray& ray, const Interval& interval,
                                              TraversalCounts& counts) const override;
  std::optional<SceneHit> closest_hit_walked(const Ray& ray, const Interval& interval, RayWalk& walk) const override;

  int box_levels() const override;
  std::vector<Box3> boxes_at_level(int level) const override;
  std::vector<Box3> leaf_boxes() const override;

  const Tree& tree() const { return tree_; }

 private:
  bool empty_ = true;  // Eigen's tree of no objects cannot be searched
  Tree tree_;          // built once, read by many threads
};

}  // namespace raycast
