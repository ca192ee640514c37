#include "accel/kdbvh.h"

#include <limits>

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

namespace {

// The root's own box first. BVMinimize starts inside the root and tests its children's boxes,
// so without this a ray that misses the whole scene would test two boxes to learn it; with
// it, one (the counted query counts it like any other box). One shape has no box at all.
template <typename Minimizer>
bool misses_root(const KdBvh::Tree& tree, Minimizer& minimizer) {
  if (tree.getRootIndex() < 0) return false;
  return !(minimizer.minimumOnVolume(tree.getVolume(tree.getRootIndex())) <
           std::numeric_limits<RayMinimizer::Scalar>::infinity());
}

}  // namespace

std::optional<SceneHit> KdBvh::closest_hit(const Ray& ray, const Interval& interval) const {
  if (empty_) return std::nullopt;
  RayMinimizer minimizer(ray, interval);
  if (misses_root(tree_, minimizer)) return std::nullopt;
  return minimize(tree_, minimizer);
}

std::optional<SceneHit> KdBvh::closest_hit_counted(const Ray& ray, const Interval& interval,
                                                   TraversalCounts& counts) const {
  if (empty_) return std::nullopt;
  CountingRayMinimizer minimizer(ray, interval, counts);
  if (misses_root(tree_, minimizer)) return std::nullopt;
  return minimize(tree_, minimizer);
}

}  // namespace raycast
