#include "shapes/box.h"

#include <limits>
#include <utility>

namespace raycast {

Box::Box(const Vec3& corner, const Vec3& diagonal)
    : min_(corner.cwiseMin(corner + diagonal)), max_(corner.cwiseMax(corner + diagonal)) {}

// The box is the intersection of three slabs min_i <= x_i <= max_i; along the ray each slab
// is the t-range between its two planes, and the box is the overlap of the three ranges: it
// starts at the largest entry and ends at the smallest exit (pbrt's slab test). A zero
// direction component gives +-inf, or NaN (0 * inf) when the origin lies on that plane;
// entries and exits are ordered by the sign of 1/d, not by comparing them, and updated only
// by "is strictly better" comparisons, which are false for NaN, so such an axis never wins.
// The face of the winning axis is the one crossed, entering (or leaving, from inside).
bool box_nearest_t(const Vec3& min, const Vec3& max, const Ray& ray, const Vec3& inverse_direction,
                   const Interval& interval, double& t, int& axis, double& outward) {
  double t_enter = -std::numeric_limits<double>::infinity();
  double t_exit = std::numeric_limits<double>::infinity();
  int enter_axis = -1;
  int exit_axis = -1;
  for (int i = 0; i < 3; ++i) {
    const double inv_d = inverse_direction[i];
    double t_near = (min[i] - ray.origin[i]) * inv_d;
    double t_far = (max[i] - ray.origin[i]) * inv_d;
    if (inv_d < 0) std::swap(t_near, t_far);  // -0 gives -inf, so the sign of zero is honoured
    if (t_near > t_enter) {
      t_enter = t_near;
      enter_axis = i;
    }
    if (t_far < t_exit) {
      t_exit = t_far;
      exit_axis = i;
    }
  }
  if (t_enter > t_exit) return false;
  // Entering, the ray crosses the face it moves away from (min face if d > 0); leaving,
  // the face it moves towards.
  if (enter_axis >= 0 && interval.contains(t_enter)) {
    t = t_enter;
    axis = enter_axis;
    outward = ray.direction[axis] > 0 ? -1.0 : 1.0;
    return true;
  }
  if (exit_axis >= 0 && interval.contains(t_exit)) {
    t = t_exit;
    axis = exit_axis;
    outward = ray.direction[axis] > 0 ? 1.0 : -1.0;
    return true;
  }
  return false;
}

std::optional<Hit> Box::intersect(const Ray& ray, const Interval& interval) const {
  double t = 0;
  int axis = 0;
  double outward = 0;
  const Vec3 inverse_direction(1.0 / ray.direction.x(), 1.0 / ray.direction.y(), 1.0 / ray.direction.z());
  if (!box_nearest_t(min_, max_, ray, inverse_direction, interval, t, axis, outward)) return std::nullopt;
  return hit_record(ray, t, axis, outward, this);
}

Hit Box::hit_record(const Ray& ray, double t, int axis, double outward, const Shape* shape) {
  Hit hit;
  hit.t = t;
  hit.point = ray.at(t);
  hit.normal = Vec3::Zero();
  hit.normal[axis] = outward;
  hit.shape = shape;
  return hit;
}

Box3 Box::bounds() const { return Box3(min_, max_); }

}  // namespace raycast
