#include "accel/kdbvh.h"

#include "accel/ray_minimizer.h"

namespace raycast {

KdBvh::KdBvh(const std::vector<std::unique_ptr<Shape>>& shapes) : empty_(shapes.empty()) {
  std::vector<KdBvhObject> objects;
  objects.reserve(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) objects.push_back({shapes[i].get(), i});
  tree_.init(objects.begin(), objects.end());
}

std::optional<SceneHit> KdBvh::closest_hit(const Ray& ray, const Interval& interval) const {
  if (empty_) return std::nullopt;
  RayMinimizer minimizer(ray, interval);
  Eigen::BVMinimize(tree_, minimizer);
  if (!minimizer.closest()) return std::nullopt;
  return SceneHit{*minimizer.closest(), minimizer.closest_index()};
}

}  // namespace raycast
