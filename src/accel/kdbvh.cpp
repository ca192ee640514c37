#include "accel/kdbvh.h"

#include "accel/ray_minimizer.h"

namespace raycast {

KdBvh::KdBvh(const std::vector<std::unique_ptr<Shape>>& shapes) : empty_(shapes.empty()) {
  std::vector<KdBvhObject> objects;
  objects.reserve(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) objects.push_back({shapes[i].get(), i});
  tree_.init(objects.begin(), objects.end());
}

namespace {

template <typename Minimizer>
std::optional<SceneHit> minimize(const KdBvh::Tree& tree, Minimizer& minimizer) {
  Eigen::BVMinimize(tree, minimizer);
  if (!minimizer.closest()) return std::nullopt;
  return SceneHit{*minimizer.closest(), minimizer.closest_index()};
}

}  // namespace

std::optional<SceneHit> KdBvh::closest_hit(const Ray& ray, const Interval& interval) const {
  if (empty_) return std::nullopt;
  RayMinimizer minimizer(ray, interval);
  return minimize(tree_, minimizer);
}

std::optional<SceneHit> KdBvh::closest_hit_counted(const Ray& ray, const Interval& interval,
                                                   TraversalCounts& counts) const {
  if (empty_) return std::nullopt;
  CountingRayMinimizer minimizer(ray, interval, counts);
  return minimize(tree_, minimizer);
}

}  // namespace raycast
