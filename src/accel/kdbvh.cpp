#include "accel/kdbvh.h"

#include "accel/ray_minimizer.h"

namespace raycast {
namespace {

std::vector<Shape*> raw_pointers(const std::vector<std::unique_ptr<Shape>>& shapes) {
  std::vector<Shape*> pointers;
  pointers.reserve(shapes.size());
  for (const auto& shape : shapes) pointers.push_back(shape.get());
  return pointers;
}

}  // namespace

KdBvh::KdBvh(const std::vector<std::unique_ptr<Shape>>& shapes) {
  index_of_.reserve(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) index_of_.emplace(shapes[i].get(), i);
  const std::vector<Shape*> objects = raw_pointers(shapes);
  tree_.init(objects.begin(), objects.end());  // bounding_box(Shape*) is found by ADL
}

std::optional<SceneHit> KdBvh::closest_hit(const Ray& ray, const Interval& interval) const {
  if (index_of_.empty()) return std::nullopt;
  RayMinimizer minimizer(ray, interval, index_of_);
  Eigen::BVMinimize(tree_, minimizer);
  if (!minimizer.closest()) return std::nullopt;
  return SceneHit{*minimizer.closest(), minimizer.closest_index()};
}

}  // namespace raycast
