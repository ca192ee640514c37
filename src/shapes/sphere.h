// A sphere given by its centre and radius.
#pragma once

#include "shapes/shape.h"

namespace raycast {

class Sphere final : public Shape {
 public:
  Sphere(const Vec3& center, double radius);  // radius > 0 (the scene reader skips others)

  std::optional<Hit> intersect(const Ray& ray, const Interval& interval) const override;
  Box3 bounds() const override;

 private:
  Vec3 center_;    // world space
  double radius_;  // world units
};

}  // namespace raycast
