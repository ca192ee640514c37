// Eigen's KdBVH (median-split bounding volume hierarchy) over the scene's shapes.
#pragma once

#include <unordered_map>

#include <unsupported/Eigen/BVH>

#include "accel/accelerator.h"

namespace raycast {

class KdBvh final : public Accelerator {
 public:
  using Tree = Eigen::KdBVH<float, 3, Shape*>;

  explicit KdBvh(const std::vector<std::unique_ptr<Shape>>& shapes);

  std::optional<SceneHit> closest_hit(const Ray& ray, const Interval& interval) const override;
  std::string name() const override { return "kdbvh"; }

  const Tree& tree() const { return tree_; }

 private:
  std::unordered_map<const Shape*, std::size_t> index_of_;  // shape -> position in the scene
  Tree tree_;                                               // built once, read by many threads
};

}  // namespace raycast
