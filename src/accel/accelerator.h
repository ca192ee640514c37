// The closest-hit query every acceleration structure answers (accel_kinds.h lists and builds them).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/hit.h"
#include "core/ray.h"
#include "shapes/shape.h"

namespace raycast {

struct RayWalk;  // ray_walk.h

// A hit together with the index of its shape in the scene's shape list.
struct SceneHit {
  Hit hit;
  std::size_t shape_index = 0;
};

// The closest hit's shape and t alone, without the hit record (point, normal) that shading needs:
// what a benchmark's query frame stores per pixel.
struct ClosestShape {
  double t = 0;
  std::uint32_t shape_index = 0;
  bool found = false;
};

// The work one query did: boxes tested (a tree's bounding volumes) and shapes tested.
struct TraversalCounts {
  long long box_tests = 0;
  long long shape_tests = 0;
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

  // closest_hit's shape and t, without its hit record. The structures that find the shape before
  // they make its hit record override it and skip the record.
  virtual ClosestShape closest_shape(const Ray& ray, const Interval& interval) const {
    const std::optional<SceneHit> hit = closest_hit(ray, interval);
    return hit ? ClosestShape{hit->hit.t, std::uint32_t(hit->shape_index), true} : ClosestShape{};
  }

  // closest_shape of count neighbouring rays (out[i] for rays[i]); a structure that traces packets
  // overrides it.
  virtual void closest_shapes(const Ray* rays, std::size_t count, const Interval& interval, ClosestShape* out) const {
    for (std::size_t i = 0; i < count; ++i) out[i] = closest_shape(rays[i], interval);
  }

  // True for the structures we wrote, which can count their work (Embree cannot tell).
  virtual bool counts_tests() const { return false; }

  // The boxes of a tree, for drawing it over the picture (the window's v). A tree has
  // box_levels() levels of boxes, level 0 its root's; leaf_boxes() are the boxes that hold
  // shapes directly, shown as a level of their own. 0 and none for what is not a tree.
  virtual int box_levels() const { return 0; }
  virtual std::vector<Box3> boxes_at_level(int /*level*/) const { return {}; }
  virtual std::vector<Box3> leaf_boxes() const { return {}; }

  // closest_hit, adding the tests it made to counts. A separate path, so that counting never
  // slows the uncounted query; for a structure that cannot count it adds nothing.
  virtual std::optional<SceneHit> closest_hit_counted(const Ray& ray, const Interval& interval,
                                                      TraversalCounts& /*counts*/) const {
    return closest_hit(ray, interval);
  }

  // closest_hit_counted, also recording in walk every test it made, in order, and what came of
  // it (ray_walk.h): the same traversal, so walk.counts are what the counted query adds. A
  // structure that cannot tell its steps sets walk.steps_known false and gives only the hit.
  virtual std::optional<SceneHit> closest_hit_walked(const Ray& ray, const Interval& interval, RayWalk& walk) const;
};

}  // namespace raycast
