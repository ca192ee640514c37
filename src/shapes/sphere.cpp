#include "shapes/sphere.h"

#include <cmath>
#include <utility>

#include "shapes/sphere_kernel.h"

namespace raycast {

Sphere::Sphere(const Vec3& center, double radius) : center_(center), radius_(radius) {}

// |o + t d - C|^2 = r^2 is a quadratic a t^2 + 2 h t + c = 0 with a = d.d, h = (o - C).d
// (the "half b") and c = |o - C|^2 - r^2, so t = (-h +- sqrt(h^2 - a c)) / a. h^2 - a c is
// sphere_discriminant's a r^2 - |(o - C) x d|^2, which avoids cancelling two large numbers for
// far rays, and which the packed loops compute for four spheres at once. The root that adds two
// same-signed terms, q = -(h + sign(h) sqrt), is exact, and the other is c / q (Vieta).
// The near root comes first; if it lies outside the interval the ray may start inside.
bool sphere_nearest_t(const Vec3& center, double radius, const Ray& ray, const Interval& interval, double& t) {
  const Vec3 to_origin = ray.origin - center;
  const double to[3] = {to_origin.x(), to_origin.y(), to_origin.z()};
  const double d[3] = {ray.direction.x(), ray.direction.y(), ray.direction.z()};
  double a = 0, discriminant = 0;
  squared_length(d, a);
  sphere_discriminant(to, d, a, radius * radius, discriminant);
  if (discriminant < 0) return false;
  const double half_b = to_origin.dot(ray.direction);
  const double c = to_origin.squaredNorm() - radius * radius;
  const double q = -(half_b + std::copysign(std::sqrt(discriminant), half_b));
  double t_near = q / a;
  double t_far = q != 0 ? c / q : t_near;  // q = 0 only when both roots are 0
  if (t_near > t_far) std::swap(t_near, t_far);
  t = t_near;
  if (interval.contains(t)) return true;
  t = t_far;
  return interval.contains(t);
}

std::optional<Hit> Sphere::intersect(const Ray& ray, const Interval& interval) const {
  double t = 0;
  if (!sphere_nearest_t(center_, radius_, ray, interval, t)) return std::nullopt;
  return hit_record(ray, t, center_, this);
}

Hit Sphere::hit_record(const Ray& ray, double t, const Vec3& center, const Shape* shape) {
  Hit hit;
  hit.t = t;
  hit.point = ray.at(t);
  hit.normal = (hit.point - center).normalized();
  hit.shape = shape;
  return hit;
}

Box3 Sphere::bounds() const {
  const Vec3 extent = Vec3::Constant(std::abs(radius_));
  return Box3(center_ - extent, center_ + extent);
}

}  // namespace raycast
