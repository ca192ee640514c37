// The closest-hit query every acceleration structure answers (accel_kinds.h lists and builds them).
#pragma once

#include <optional>

#include "core/hit.h"
#include "core/ray.h"
#include "shapes/shape.h"

namespace raycast {

// A hit together with the index of its shape in the scene's shape list.
struct SceneHit {
  Hit hit;
  std::size_t shape_index = 0;
};

class Accelerator {
 public:
  virtual ~Accelerator() = default;

  // The hit with the smallest t inside interval; on an exact tie of t, the shape that comes
  // first in the scene. Every accelerator returns the same answer for the same ray.
  virtual std::optional<SceneHit> closest_hit(const Ray& ray, const Interval& interval) const = 0;
};

}  // namespace raycast
