#include "accel/linear_list.h"

#include <algorithm>
#include <numeric>

#include "accel/packed_primitives_loop.h"
#include "accel/ray_walk.h"

namespace raycast {
namespace {

std::vector<std::uint32_t> scene_order(std::size_t count) {
  std::vector<std::uint32_t> order(count);
  std::iota(order.begin(), order.end(), 0u);
  return order;
}

}  // namespace

LinearList::LinearList(const std::vector<std::unique_ptr<Shape>>& shapes)
    : primitives_(shapes, scene_order(shapes.size())), shape_count_(shapes.size()) {}

ClosestSoFar LinearList::find_closest(const Ray& ray, const Interval& interval) const {
  ClosestSoFar best(interval);
  const Vec3 inverse_direction = ray.inverse_direction();
  primitives_.closest_in_range(&ray, &inverse_direction, 1, 0, std::uint32_t(primitives_.size()), &best);
  return best;
}

std::optional<SceneHit> LinearList::closest_hit(const Ray& ray, const Interval& interval) const {
  return primitives_.resolve(ray, find_closest(ray, interval));
}

ClosestShape LinearList::closest_shape(const Ray& ray, const Interval& interval) const {
  const ClosestSoFar best = find_closest(ray, interval);
  return best.found ? ClosestShape{best.t, best.index, true} : ClosestShape{};
}

void LinearList::count_tests(TraversalCounts& counts) const {
  counts.shape_tests += static_cast<long long>(shape_count_);  // a list has no boxes and skips nothing
}

std::optional<SceneHit> LinearList::closest_hit_counted(const Ray& ray, const Interval& interval,
                                                        TraversalCounts& counts) const {
  count_tests(counts);
  return closest_hit(ray, interval);
}

namespace {

// Every shape the list tests, into a walk.
struct WalkingShapeObserver {
  static constexpr bool kWatches = true;
  WalkRecorder recorder;
  void tested(std::uint32_t scene_index, bool took, double t, double best_before) {
    recorder.add_shape(scene_index, took, t, best_before);
  }
};

}  // namespace

std::optional<SceneHit> LinearList::closest_hit_walked(const Ray& ray, const Interval& interval, RayWalk& walk) const {
  count_tests(walk.counts);
  ClosestSoFar best(interval);
  const Vec3 inverse_direction = ray.inverse_direction();
  Lanes origin[3], direction[3];
  for (int axis = 0; axis < 3; ++axis) {
    origin[axis] = Lanes{} + ray.origin[axis];
    direction[axis] = Lanes{} + ray.direction[axis];
  }
  WalkingShapeObserver observer{WalkRecorder(walk)};
  primitives_.closest_in_range_of_ray(ray, inverse_direction, origin, direction, 0, std::uint32_t(primitives_.size()),
                                      best, observer);
  return primitives_.resolve(ray, best);
}

void LinearList::closest_hits(const Ray* rays, std::size_t count, const Interval& interval,
                              std::optional<SceneHit>* out) const {
  for (std::size_t start = 0; start < count; start += PackedPrimitives::kMaxPacket) {
    const int packet = int(std::min<std::size_t>(PackedPrimitives::kMaxPacket, count - start));
    ClosestSoFar best[PackedPrimitives::kMaxPacket];
    Vec3 inverse_directions[PackedPrimitives::kMaxPacket];
    for (int r = 0; r < packet; ++r) {
      best[r] = ClosestSoFar(interval);
      inverse_directions[r] = rays[start + r].inverse_direction();
    }
    primitives_.closest_in_range(rays + start, inverse_directions, packet, 0, std::uint32_t(primitives_.size()), best);
    for (int r = 0; r < packet; ++r) out[start + r] = primitives_.resolve(rays[start + r], best[r]);
  }
}

}  // namespace raycast
