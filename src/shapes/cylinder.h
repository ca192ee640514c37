// A capped cylinder: a base point, an axis vector and a radius, closed by two end discs.
#pragma once

#include "shapes/shape.h"

namespace raycast {

// The nearest t in interval where the ray meets the capped cylinder from base to base + axis
// of the given radius, with the outward normal there: Cylinder::intersect without the hit
// record, for the packed accelerators. inverse_direction is 1 / ray.direction per axis.
bool cylinder_nearest_t(const Vec3& base, const Vec3& axis, double radius, const Ray& ray,
                        const Vec3& inverse_direction, const Interval& interval, double& t, Vec3& normal);
// The box, a little larger than the cylinder's, that cylinder_nearest_t asks about first: the
// packed loops ask the same of four cylinders at once.
void cylinder_test_bounds(const Vec3& base, const Vec3& axis, double radius, Vec3& lo, Vec3& hi);

class Cylinder final : public Shape {
 public:
  // Runs from base to base + axis. axis != 0 and radius > 0 (the reader skips others).
  Cylinder(const Vec3& base, const Vec3& axis, double radius);

  std::optional<Hit> intersect(const Ray& ray, const Interval& interval) const override;
  Box3 bounds() const override;

  const Vec3& base() const { return base_; }
  const Vec3& axis() const { return axis_; }
  double radius() const { return radius_; }

 private:
  Vec3 base_;      // world space, centre of the first end disc
  Vec3 axis_;      // world space, base to the centre of the second end disc
  double radius_;  // world units
};

}  // namespace raycast
