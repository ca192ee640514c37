#include "shapes/box.h"

#include "shapes/box_kernel.h"

namespace raycast {

Box::Box(const Vec3& corner, const Vec3& diagonal)
    : min_(corner.cwiseMin(corner + diagonal)), max_(corner.cwiseMax(corner + diagonal)) {}

// box_crossing's slab test (box_kernel.h), then box_hit_from_crossing's decision.
bool box_nearest_t(const Vec3& min, const Vec3& max, const Ray& ray, const Vec3& inverse_direction,
                   const Interval& interval, double& t, int& axis, double& outward) {
  const double lo[3] = {min.x(), min.y(), min.z()}, hi[3] = {max.x(), max.y(), max.z()};
  const double o[3] = {ray.origin.x(), ray.origin.y(), ray.origin.z()};
  const double inverse[3] = {inverse_direction.x(), inverse_direction.y(), inverse_direction.z()};
  BoxCrossing<double> k;
  box_crossing(lo, hi, o, inverse, k);
  return box_hit_from_crossing(k.t_enter, k.t_exit, int(k.enter_axis), int(k.exit_axis), ray.direction, interval, t,
                               axis, outward);
}

std::optional<Hit> Box::intersect(const Ray& ray, const Interval& interval) const {
  double t = 0;
  int axis = 0;
  double outward = 0;
  if (!box_nearest_t(min_, max_, ray, ray.inverse_direction(), interval, t, axis, outward)) return std::nullopt;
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
