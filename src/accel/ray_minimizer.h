// The Minimizer that Eigen::BVMinimize drives to find the closest hit along one ray.
#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "accel/accelerator.h"
#include "core/hit.h"
#include "core/ray.h"

namespace raycast {

struct KdBvhObject;

// Eigen's contract, which BVMinimize relies on to prune:
// - minimumOnVolume(box) is a lower bound on the t of any hit inside box: the ray's entry
//   distance into it, 0 when the origin is inside, +inf when the ray misses it. Eigen skips a
//   box whose value is not below the best minimumOnObject seen so far.
// - minimumOnObject(object) is the true t of the shape's hit (+inf when there is none); the
//   minimizer keeps the closest hit itself, so the answer is read from closest() afterwards.
// Both are floats (the tree's scalar) while hits are doubles, so volumes round down one step
// further and objects round up: a box that could hold a hit at exactly the best t (an exact
// tie, which the earlier shape in the scene must win) is still opened.
class RayMinimizer {
 public:
  using Scalar = float;

  RayMinimizer(const Ray& ray, const Interval& interval);

  Scalar minimumOnVolume(const Eigen::AlignedBox3f& box) const;
  Scalar minimumOnObject(const KdBvhObject& object);

  const std::optional<Hit>& closest() const { return closest_; }
  std::size_t closest_index() const { return closest_index_; }

 protected:
  const Ray& ray_;                 // the query ray, world space
  Vec3 inverse_direction_;         // 1 / direction per axis (+-inf for a zero component)
  Interval interval_;              // the accepted t range of the query
  std::optional<Hit> closest_;     // the closest hit so far
  std::size_t closest_index_ = 0;  // its shape's position in the scene

  double t_max() const { return closest_ ? closest_->t : interval_.max; }  // what a box must be entered within
};

// The same minimizer, counting what Eigen asks of it: every box and every shape it tests. A type
// of its own, so that BVMinimize's uncounted instantiation stays exactly as it was.
class CountingRayMinimizer : public RayMinimizer {
 public:
  CountingRayMinimizer(const Ray& ray, const Interval& interval, TraversalCounts& counts)
      : RayMinimizer(ray, interval), counts_(counts) {}

  Scalar minimumOnVolume(const Eigen::AlignedBox3f& box) {
    ++counts_.box_tests;
    return RayMinimizer::minimumOnVolume(box);
  }
  Scalar minimumOnObject(const KdBvhObject& object) {
    ++counts_.shape_tests;
    return RayMinimizer::minimumOnObject(object);
  }

 private:
  TraversalCounts& counts_;
};

// Entry distance of ray into box within [0, t_max], or nothing. pbrt's comparison form: a
// zero direction component gives 0 * inf = NaN for a ray lying in a face plane, and a NaN
// never wins a comparison, so that slab is simply not narrowed (cwiseMin/cwiseMax would
// propagate the NaN and drop the box).
std::optional<double> ray_box_entry(const Ray& ray, const Vec3& inverse_direction, const Eigen::AlignedBox3f& box,
                                    double t_max);

}  // namespace raycast
