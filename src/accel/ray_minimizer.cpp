#include "accel/ray_minimizer.h"

#include <cmath>
#include <limits>
#include <utility>

#include "accel/kdbvh.h"
#include "core/next_float.h"

namespace raycast {
namespace {

constexpr float kFloatInfinity = std::numeric_limits<float>::infinity();

}  // namespace

std::optional<double> ray_box_entry(const Ray& ray, const Vec3& inverse_direction, const Eigen::AlignedBox3f& box,
                                    double t_max) {
  double t_enter = 0.0;
  double t_exit = t_max;
  for (int axis = 0; axis < 3; ++axis) {
    double t_near = (double(box.min()[axis]) - ray.origin[axis]) * inverse_direction[axis];
    double t_far = (double(box.max()[axis]) - ray.origin[axis]) * inverse_direction[axis];
    if (t_near > t_far) std::swap(t_near, t_far);
    t_enter = t_near > t_enter ? t_near : t_enter;
    t_exit = t_far < t_exit ? t_far : t_exit;
    if (t_enter > t_exit) return std::nullopt;
  }
  return t_enter;
}

RayMinimizer::RayMinimizer(const Ray& ray, const Interval& interval)
    : ray_(ray), inverse_direction_(ray.direction.cwiseInverse()), interval_(interval) {}

RayMinimizer::Scalar RayMinimizer::minimumOnVolume(const Eigen::AlignedBox3f& box) const {
  const std::optional<double> entry = ray_box_entry(ray_, inverse_direction_, box, t_max());
  if (!entry) return kFloatInfinity;
  // Round down to float, then one more step down, so that a box entered at exactly the best
  // t still counts as "below the minimum" and its tied shapes are examined.
  return next_float_down(float_at_most(*entry));
}

RayMinimizer::Scalar RayMinimizer::minimumOnObject(const KdBvhObject& object) {
  // Accept a hit at exactly the current best t (the next double up is the open bound), so
  // that an exact tie can be settled by scene order rather than by traversal order.
  Interval search = interval_;
  if (closest_) search.max = next_double_up(closest_->t);
  const std::optional<Hit> hit = object.shape->intersect(ray_, search);
  if (!hit) return kFloatInfinity;

  const std::size_t index = object.index;
  if (!closest_ || hit->t < closest_->t || index < closest_index_) {
    closest_ = hit;
    closest_index_ = index;
  }
  return float_at_least(hit->t);
}

}  // namespace raycast
