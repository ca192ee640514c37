#include "accel/bvh.h"

#include <cmath>
#include <limits>

#include "accel/bvh_build.h"
#include "core/next_float.h"

namespace raycast {
namespace {

constexpr int kStackSize = 64;  // deeper than any tree the builder makes (kMaxDepth 60)
// pbrt's 1 + 2 gamma(3): the slab distances carry at most three roundings each, so growing the
// far distance by this much never lets a box the ray really crosses look missed.
constexpr double kSlabSafety = 1 + 2 * (3 * std::numeric_limits<double>::epsilon() / 2) /
                                       (1 - 3 * std::numeric_limits<double>::epsilon() / 2);

// What the traversal knows of its ray, computed once.
struct TraversalRay {
  const Ray& ray;
  Vec3 inverse_direction;  // 1 / d per axis: +-inf for a zero component
};

// Where the ray enters node's box, if it does within [0, t_max] (pbrt's slab test: a NaN
// from a ray lying in a face plane never wins a comparison, so that slab is not narrowed).
bool enters(const TraversalRay& r, const Bvh::Node& node, double t_max, double& t_enter) {
  double t0 = 0, t1 = t_max;
  for (int axis = 0; axis < 3; ++axis) {
    double t_near = (node.lo[axis] - r.ray.origin[axis]) * r.inverse_direction[axis];
    double t_far = (node.hi[axis] - r.ray.origin[axis]) * r.inverse_direction[axis];
    if (t_near > t_far) std::swap(t_near, t_far);
    t_far *= kSlabSafety;
    t0 = t_near > t0 ? t_near : t0;
    t1 = t_far < t1 ? t_far : t1;
    if (t0 > t1) return false;
  }
  t_enter = t0;
  return true;
}

// The farthest t at which a box can still hold the answer: the best t itself while ties are
// possible (the earlier shape in the scene must be found), the query's end before any hit.
double search_limit(const ClosestSoFar& best) {
  return best.found ? next_double_up(best.t) : best.t;
}

}  // namespace

Bvh::Bvh(const std::vector<std::unique_ptr<Shape>>& shapes) : Bvh(shapes, build_bvh(shapes, kMaxLeaf)) {}

Bvh::Bvh(const std::vector<std::unique_ptr<Shape>>& shapes, BvhBuild&& build)
    : nodes_(std::move(build.nodes)), primitives_(shapes, build.order) {}

std::optional<SceneHit> Bvh::closest_hit(const Ray& ray, const Interval& interval) const {
  if (nodes_.empty()) return std::nullopt;
  TraversalRay r{ray, Vec3(1.0 / ray.direction.x(), 1.0 / ray.direction.y(), 1.0 / ray.direction.z())};
  ClosestSoFar best(interval);
  double t_root = 0;
  if (!enters(r, nodes_[0], search_limit(best), t_root)) return std::nullopt;

  struct Pending {
    std::uint32_t node;
    double t_enter;  // where the ray enters its box: skipped once the best hit is nearer
  };
  Pending stack[kStackSize];
  int depth = 0;
  std::uint32_t current = 0;
  for (;;) {
    const Node& node = nodes_[current];
    if (node.count > 0) {
      primitives_.closest_in_range(&ray, &r.inverse_direction, 1, node.first, node.count, &best);
    } else {
      // Both children sit side by side; the nearer is visited first, the other waits.
      const double limit = search_limit(best);
      double t_left = 0, t_right = 0;
      const bool left = enters(r, nodes_[node.first], limit, t_left);
      const bool right = enters(r, nodes_[node.first + 1], limit, t_right);
      if (left && right) {
        const bool left_first = t_left <= t_right;
        stack[depth++] = left_first ? Pending{node.first + 1, t_right} : Pending{node.first, t_left};
        current = left_first ? node.first : node.first + 1;
        continue;
      }
      if (left || right) {
        current = left ? node.first : node.first + 1;
        continue;
      }
    }
    // Next: the nearest waiting box that can still hold the answer.
    bool found_next = false;
    while (depth > 0) {
      const Pending next = stack[--depth];
      if (next.t_enter <= search_limit(best)) {
        current = next.node;
        found_next = true;
        break;
      }
    }
    if (!found_next) break;
  }
  return primitives_.resolve(ray, best);
}

}  // namespace raycast
