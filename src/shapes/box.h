// An axis-aligned box given by a corner and a diagonal vector.
#pragma once

#include "shapes/shape.h"

namespace raycast {

// The nearest t in interval where the ray meets the box [min, max], with the axis of the face
// crossed and the sign of its outward normal: Box::intersect without the hit record, for the
// packed accelerators. inverse_direction is 1 / ray.direction per axis, worked out once per ray.
bool box_nearest_t(const Vec3& min, const Vec3& max, const Ray& ray, const Vec3& inverse_direction,
                   const Interval& interval, double& t, int& axis, double& outward);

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
