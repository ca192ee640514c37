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

  // The closest hits of count neighbouring rays (out[i] for rays[i]), each exactly what
  // closest_hit gives. A structure that can share work between rays overrides it: the linear
  // list reads each shape once for a whole packet.
  virtual void closest_hits(const Ray* rays, std::size_t count, const Interval& interval,
                            std::optional<SceneHit>* out) const {
    for (std::size_t i = 0; i < count; ++i) out[i] = closest_hit(rays[i], interval);
  }
};

}  // namespace raycast
