#include "accel/linear_list.h"

#include <algorithm>
#include <numeric>

namespace raycast {
namespace {

Vec3 inverse(const Vec3& direction) { return Vec3(1.0 / direction.x(), 1.0 / direction.y(), 1.0 / direction.z()); }

std::vector<std::uint32_t> scene_order(std::size_t count) {
  std::vector<std::uint32_t> order(count);
  std::iota(order.begin(), order.end(), 0u);
  return order;
}

}  // namespace

LinearList::LinearList(const std::vector<std::unique_ptr<Shape>>& shapes)
    : primitives_(shapes, scene_order(shapes.size())), shape_count_(shapes.size()) {}

std::optional<SceneHit> LinearList::closest_hit(const Ray& ray, const Interval& interval) const {
  ClosestSoFar best(interval);
  const Vec3 inverse_direction = inverse(ray.direction);
  primitives_.closest_in_range(&ray, &inverse_direction, 1, 0, std::uint32_t(primitives_.size()), &best);
  return primitives_.resolve(ray, best);
}

std::optional<SceneHit> LinearList::closest_hit_counted(const Ray& ray, const Interval& interval,
                                                        TraversalCounts& counts) const {
  counts.shape_tests += static_cast<long long>(shape_count_);  // a list has no boxes and skips nothing
  return closest_hit(ray, interval);
}

void LinearList::closest_hits(const Ray* rays, std::size_t count, const Interval& interval,
                              std::optional<SceneHit>* out) const {
  for (std::size_t start = 0; start < count; start += PackedPrimitives::kMaxPacket) {
    const int packet = int(std::min<std::size_t>(PackedPrimitives::kMaxPacket, count - start));
    ClosestSoFar best[PackedPrimitives::kMaxPacket];
    Vec3 inverse_directions[PackedPrimitives::kMaxPacket];
    for (int r = 0; r < packet; ++r) {
      best[r] = ClosestSoFar(interval);
      inverse_directions[r] = inverse(rays[start + r].direction);
    }
    primitives_.closest_in_range(rays + start, inverse_directions, packet, 0, std::uint32_t(primitives_.size()), best);
    for (int r = 0; r < packet; ++r) out[start + r] = primitives_.resolve(rays[start + r], best[r]);
  }
}

}  // namespace raycast
