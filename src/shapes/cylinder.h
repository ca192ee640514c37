// A capped cylinder: a base point, an axis vector and a radius, closed by two end discs.
#pragma once

#include "shapes/shape.h"

namespace raycast {

class Cylinder final : public Shape {
 public:
  // Runs from base to base + axis. axis != 0 and radius > 0 (the reader skips others).
  Cylinder(const Vec3& base, const Vec3& axis, double radius);

  std::optional<Hit> intersect(const Ray& ray, const Interval& interval) const override;
  Box3 bounds() const override;

 private:
  Vec3 base_;       // world space, centre of the first end disc
  Vec3 axis_;       // world space, base to the centre of the second end disc
  double radius_;   // world units
  double height_;   // world units, |axis_|
  Vec3 axis_unit_;  // world space, axis_ / height_, the direction the axial coordinate grows
};

}  // namespace raycast
