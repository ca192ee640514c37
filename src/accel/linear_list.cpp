#include "accel/linear_list.h"

namespace raycast {

std::optional<SceneHit> LinearList::closest_hit(const Ray& ray, const Interval& interval) const {
  // Shrinking the interval to each hit means a later shape must be strictly nearer to win,
  // which is exactly the "first in the scene wins an exact tie" rule.
  Interval search = interval;
  std::optional<SceneHit> closest;
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    if (std::optional<Hit> hit = shapes_[i]->intersect(ray, search)) {
      search.max = hit->t;
      closest = SceneHit{*hit, i};
    }
  }
  return closest;
}

}  // namespace raycast
