#include "shapes/cylinder.h"

#include <cmath>

#include "shapes/box_kernel.h"

namespace raycast {

namespace {

// Below this value of |d_perp|^2 / |d|^2 (an angle of 1e-10 rad) the ray is treated as
// parallel to the axis: its side hits, if any, lie ~1e10 radii away, beyond any scene.
constexpr double kParallelTolerance = 1e-20;

// How much the box cylinder_nearest_t first asks about is grown, relative to its size and
// position: far more than the roundings of the box's and the cylinder's tests, far less than
// anything a picture shows.
constexpr double kBoundsPadding = 1e-7;

}  // namespace

Cylinder::Cylinder(const Vec3& base, const Vec3& axis, double radius) : base_(base), axis_(axis), radius_(radius) {}

void cylinder_test_bounds(const Vec3& base, const Vec3& axis, double radius, Vec3& lo, Vec3& hi) {
  const Vec3 top = base + axis;
  const Vec3 extent = Vec3::Constant(std::abs(radius));
  lo = base.cwiseMin(top) - extent;
  hi = base.cwiseMax(top) + extent;
  const double padding = kBoundsPadding * ((hi - lo).maxCoeff() + lo.cwiseAbs().cwiseMax(hi.cwiseAbs()).maxCoeff());
  lo -= Vec3::Constant(padding);
  hi += Vec3::Constant(padding);
}

// First the box of cylinder_test_bounds, which holds the whole cylinder: a ray that misses it,
// or meets it only outside the interval, misses (the packed loops ask this of four at once, with
// box_kernel.h's same slab test). Then every vector is split into its part along the unit axis w
// and the part perpendicular to it. The infinite side is |perp(o - B) + t perp(d)| = r, a
// quadratic solved like the sphere's, and a side hit counts only if its axial coordinate
// (p - B).w lies in [0, |A|]. Each end disc is the plane (p - B).w = 0 or |A|, met at
// t = (plane - (o - B).w) / d.w, and counts within radius r of its centre. The solid's boundary
// is exactly these pieces, so the nearest accepted candidate in the interval is the hit, from
// outside or inside alike.
bool cylinder_nearest_t(const Vec3& base, const Vec3& axis, double radius, const Ray& ray,
                        const Vec3& inverse_direction, const Interval& interval, double& t, Vec3& normal) {
  Vec3 bounds_lo, bounds_hi;
  cylinder_test_bounds(base, axis, radius, bounds_lo, bounds_hi);
  const double lo[3] = {bounds_lo.x(), bounds_lo.y(), bounds_lo.z()};
  const double hi[3] = {bounds_hi.x(), bounds_hi.y(), bounds_hi.z()};
  const double o[3] = {ray.origin.x(), ray.origin.y(), ray.origin.z()};
  const double inverse[3] = {inverse_direction.x(), inverse_direction.y(), inverse_direction.z()};
  BoxCrossing<double> box;
  box_crossing(lo, hi, o, inverse, box);
  if (box.t_enter > box.t_exit || !(box.t_exit > interval.min) || !(box.t_enter < interval.max)) return false;

  const double height = axis.norm();
  const Vec3 axis_unit = axis / height;
  const Vec3 to_origin = ray.origin - base;
  const double origin_axial = to_origin.dot(axis_unit);
  const double direction_axial = ray.direction.dot(axis_unit);
  const double radius_squared = radius * radius;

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
  const Vec3 origin_perp = to_origin - origin_axial * axis_unit;
  const Vec3 direction_perp = ray.direction - direction_axial * axis_unit;
  const double a = direction_perp.squaredNorm();
  if (a > kParallelTolerance * ray.direction.squaredNorm()) {
    const double half_b = origin_perp.dot(direction_perp);
    const double c = origin_perp.squaredNorm() - radius_squared;
    const double closest = (origin_perp - (half_b / a) * direction_perp).norm();
    const double discriminant = a * (radius - closest) * (radius + closest);
    if (discriminant >= 0) {
      const double q = -(half_b + std::copysign(std::sqrt(discriminant), half_b));
      const double roots[2] = {q / a, q != 0 ? c / q : q / a};
      for (double root : roots) {
        const double axial = origin_axial + root * direction_axial;
        if (axial >= 0 && axial <= height) consider(root, (origin_perp + root * direction_perp).normalized());
      }
    }
  }

  // End discs.
  if (direction_axial != 0) {
    const double t_base = -origin_axial / direction_axial;
    const double t_top = (height - origin_axial) / direction_axial;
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
  const bool found =
      cylinder_nearest_t(base_, axis_, radius_, ray, ray.inverse_direction(), interval, best_t, best_normal);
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
