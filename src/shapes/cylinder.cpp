#include "shapes/cylinder.h"

#include <cmath>

#include "shapes/cylinder_kernel.h"

namespace raycast {

Cylinder::Cylinder(const Vec3& base, const Vec3& axis, double radius) : base_(base), axis_(axis), radius_(radius) {}

// Split every vector into its part along the unit axis w and the part perpendicular to it.
// The infinite side is |perp(o - B) + t perp(d)| = r, a quadratic solved like the sphere's
// (cylinder_side in cylinder_kernel.h), and a side hit counts only if its axial coordinate
// (p - B).w lies in [0, |A|]. Each end disc is the plane (p - B).w = 0 or |A|, met at
// t = (plane - (o - B).w) / d.w, and counts within radius r of its centre. The solid's boundary
// is exactly these pieces, so the nearest accepted candidate in the interval is the hit, from
// outside or inside alike. A line that passes the infinite side by passes the discs by too (they
// lie inside it), so it misses at once: the packed loops rule such cylinders out four at a time.
bool cylinder_nearest_t(const Vec3& base, const Vec3& axis, double radius, const Ray& ray, const Interval& interval,
                        double& t, Vec3& normal) {
  const double axis_numbers[3] = {axis.x(), axis.y(), axis.z()};
  double height = 0, w[3];
  cylinder_frame(axis_numbers, height, w);
  const Vec3 axis_unit(w[0], w[1], w[2]);
  const double b[3] = {base.x(), base.y(), base.z()};
  const double o[3] = {ray.origin.x(), ray.origin.y(), ray.origin.z()};
  const double d[3] = {ray.direction.x(), ray.direction.y(), ray.direction.z()};
  const double radius_squared = radius * radius;
  CylinderSide<double> side;
  cylinder_side(b, w, radius_squared, o, d, side);
  double direction_squared = 0;
  squared_length(d, direction_squared);
  const bool crosses_axis = side.a > kCylinderParallelTolerance * direction_squared;
  if (crosses_axis && side.discriminant < 0) return false;

  double best_t = interval.max;
  bool found = false;
  Vec3 best_normal = Vec3::Zero();
  auto consider = [&](double candidate_t, const Vec3& candidate_normal) {
    if (interval.contains(candidate_t) && candidate_t < best_t) {
      best_t = candidate_t;
      best_normal = candidate_normal;
      found = true;
    }
  };

  // Side.
  if (crosses_axis) {
    const Vec3 origin_perp(side.origin_perp[0], side.origin_perp[1], side.origin_perp[2]);
    const Vec3 direction_perp(side.direction_perp[0], side.direction_perp[1], side.direction_perp[2]);
    const double half_b = origin_perp.dot(direction_perp);
    const double c = origin_perp.squaredNorm() - radius_squared;
    const double q = -(half_b + std::copysign(std::sqrt(side.discriminant), half_b));
    const double roots[2] = {q / side.a, q != 0 ? c / q : q / side.a};
    for (double root : roots) {
      const double axial = side.origin_axial + root * side.direction_axial;
      if (axial >= 0 && axial <= height) consider(root, (origin_perp + root * direction_perp).normalized());
    }
  }

  // End discs.
  if (side.direction_axial != 0) {
    const double t_base = -side.origin_axial / side.direction_axial;
    const double t_top = (height - side.origin_axial) / side.direction_axial;
    if ((ray.at(t_base) - base).squaredNorm() <= radius_squared) consider(t_base, -axis_unit);
    if ((ray.at(t_top) - base - axis).squaredNorm() <= radius_squared) consider(t_top, axis_unit);
  }

  t = best_t;
  normal = best_normal;
  return found;
}

std::optional<Hit> Cylinder::intersect(const Ray& ray, const Interval& interval) const {
  double best_t = 0;
  Vec3 best_normal;
  const bool found = cylinder_nearest_t(base_, axis_, radius_, ray, interval, best_t, best_normal);
  if (!found) return std::nullopt;
  Hit hit;
  hit.t = best_t;
  hit.point = ray.at(best_t);
  hit.normal = best_normal;
  hit.shape = this;
  return hit;
}

Box3 Cylinder::bounds() const {
  // The box of both end centres grown by r on every axis holds both discs, and so the
  // whole cylinder; it is loose for tilted axes but never cuts anything off.
  const Vec3 top = base_ + axis_;
  const Vec3 extent = Vec3::Constant(std::abs(radius_));
  return Box3(base_.cwiseMin(top) - extent, base_.cwiseMax(top) + extent);
}

}  // namespace raycast
