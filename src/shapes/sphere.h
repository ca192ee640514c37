// A sphere given by its centre and radius.
#pragma once

#include "shapes/shape.h"

namespace raycast {

// The nearest t in interval where the ray meets the sphere (center, radius): what
// Sphere::intersect finds, without the hit record, for the packed accelerators.
bool sphere_nearest_t(const Vec3& center, double radius, const Ray& ray, const Interval& interval, double& t);

class Sphere final : public Shape {
 public:
  Sphere(const Vec3& center, double radius);  // radius > 0 (the scene reader skips others)

  std::optional<Hit> intersect(const Ray& ray, const Interval& interval) const override;
  // The hit record intersect makes from sphere_nearest_t's t: the packed structures make it from
  // the t their own query found.
  static Hit hit_record(const Ray& ray, double t, const Vec3& center, const Shape* shape);
  Box3 bounds() const override;

  const Vec3& center() const { return center_; }
  double radius() const { return radius_; }

 private:
  Vec3 center_;    // world space
  double radius_;  // world units
};

}  // namespace raycast
