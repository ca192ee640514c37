// An axis-aligned box given by a corner and a diagonal vector.
#pragma once

#include "shapes/shape.h"

namespace raycast {

// The nearest t in interval where the ray meets the box [min, max], with the axis of the face
// crossed and the sign of its outward normal: Box::intersect without the hit record, for the
// packed accelerators. inverse_direction is 1 / ray.direction per axis, worked out once per ray.
bool box_nearest_t(const Vec3& min, const Vec3& max, const Ray& ray, const Vec3& inverse_direction,
                   const Interval& interval, double& t, int& axis, double& outward);

// box_nearest_t's decision, from where box_crossing says the ray enters and leaves the box and
// through which axes' faces: the packed loops take it from the crossing they worked out for four
// boxes at once. Entering, the ray crosses the face it moves away from (min face if d > 0);
// leaving, the face it moves towards.
inline bool box_hit_from_crossing(double t_enter, double t_exit, int enter_axis, int exit_axis, const Vec3& direction,
                                  const Interval& interval, double& t, int& axis, double& outward) {
  if (t_enter > t_exit) return false;
  if (enter_axis >= 0 && interval.contains(t_enter)) {
    t = t_enter;
    axis = enter_axis;
    outward = direction[axis] > 0 ? -1.0 : 1.0;
    return true;
  }
  if (exit_axis >= 0 && interval.contains(t_exit)) {
    t = t_exit;
    axis = exit_axis;
    outward = direction[axis] > 0 ? 1.0 : -1.0;
    return true;
  }
  return false;
}

class Box final : public Shape {
 public:
  // The box spans corner and corner + diagonal; a negative diagonal component is allowed
  // (the box then extends in the negative direction). Zero-volume boxes are skipped by the reader.
  Box(const Vec3& corner, const Vec3& diagonal);

  std::optional<Hit> intersect(const Ray& ray, const Interval& interval) const override;
  // The hit record intersect makes from box_nearest_t's t, axis and outward sign: the packed
  // structures make it from the values their own query found.
  static Hit hit_record(const Ray& ray, double t, int axis, double outward, const Shape* shape);
  Box3 bounds() const override;

  const Vec3& min() const { return min_; }
  const Vec3& max() const { return max_; }

 private:
  Vec3 min_;  // world space, component-wise minimum corner
  Vec3 max_;  // world space, component-wise maximum corner
};

}  // namespace raycast
