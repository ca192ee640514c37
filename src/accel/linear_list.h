// The brute-force accelerator: test every shape. The oracle every tree is checked against.
#pragma once

#include <memory>
#include <vector>

#include "accel/accelerator.h"

namespace raycast {

class LinearList final : public Accelerator {
 public:
  explicit LinearList(const std::vector<std::unique_ptr<Shape>>& shapes) : shapes_(shapes) {}

  std::optional<SceneHit> closest_hit(const Ray& ray, const Interval& interval) const override;

 private:
  const std::vector<std::unique_ptr<Shape>>& shapes_;  // the scene's shapes, in scene order
};

}  // namespace raycast
