// The brute-force accelerator: test every shape, in scene order. The oracle every tree is
// checked against, and the course's "linear list": no culling, no early exit beyond the closest t.
#pragma once

#include <memory>
#include <vector>

#include "accel/accelerator.h"
#include "accel/packed_primitives.h"

namespace raycast {

class LinearList final : public Accelerator {
 public:
  explicit LinearList(const std::vector<std::unique_ptr<Shape>>& shapes);

  std::optional<SceneHit> closest_hit(const Ray& ray, const Interval& interval) const override;
  ClosestShape closest_shape(const Ray& ray, const Interval& interval) const override;
  void closest_hits(const Ray* rays, std::size_t count, const Interval& interval,
                    std::optional<SceneHit>* out) const override;
  bool counts_tests() const override { return true; }
  std::optional<SceneHit> closest_hit_counted(const Ray& ray, const Interval& interval,
                                              TraversalCounts& counts) const override;
  std::optional<SceneHit> closest_hit_walked(const Ray& ray, const Interval& interval, RayWalk& walk) const override;

 private:
  ClosestSoFar find_closest(const Ray& ray, const Interval& interval) const;  // every shape, one ray
  void count_tests(TraversalCounts& counts) const;  // what one query tests, for the counted and walked ones

  PackedPrimitives primitives_;  // every shape, slot i holding scene shape i
  std::size_t shape_count_;      // every query tests them all
};

}  // namespace raycast
