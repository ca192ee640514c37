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

// The root's own box first. BVMinimize starts inside the root and tests its children's boxes,
// so without this a ray that misses the whole scene would test two boxes to learn it; with
// it, one (the counted query counts it like any other box). One shape has no box at all.
template <typename Minimizer>
bool misses_root(const KdBvh::Tree& tree, Minimizer& minimizer) {
  if (tree.getRootIndex() < 0) return false;
  return !(minimizer.minimumOnVolume(tree.getVolume(tree.getRootIndex())) <
           std::numeric_limits<RayMinimizer::Scalar>::infinity());
}

Box3 to_box3(const Eigen::AlignedBox3f& box) { return Box3(box.min().cast<double>(), box.max().cast<double>()); }

// A volume's children as Eigen hands them out: the volumes, then the shapes, directly below it.
struct Children {
  KdBvh::Tree::VolumeIterator volumes = nullptr, volumes_end = nullptr;
  KdBvh::Tree::ObjectIterator objects = nullptr, objects_end = nullptr;
};
Children children_of(const KdBvh::Tree& tree, KdBvh::Tree::Index volume) {
  Children children;
  tree.getChildren(volume, children.volumes, children.volumes_end, children.objects, children.objects_end);
  return children;
}

// The tree's volumes level by level from the root (none for fewer than two shapes: Eigen then
// makes no volume at all).
std::vector<std::vector<KdBvh::Tree::Index>> volume_levels(const KdBvh::Tree& tree) {
  std::vector<std::vector<KdBvh::Tree::Index>> levels;
  if (tree.getRootIndex() < 0) return levels;
  levels.push_back({tree.getRootIndex()});
  while (!levels.back().empty()) {
    std::vector<KdBvh::Tree::Index> next;
    for (const KdBvh::Tree::Index index : levels.back()) {
      const Children children = children_of(tree, index);
      next.insert(next.end(), children.volumes, children.volumes_end);
    }
    levels.push_back(std::move(next));
  }
  levels.pop_back();
  return levels;
}

}  // namespace

int KdBvh::box_levels() const { return int(volume_levels(tree_).size()); }

std::vector<Box3> KdBvh::boxes_at_level(int level) const {
  const auto levels = volume_levels(tree_);
  std::vector<Box3> boxes;
  if (level < 0 || level >= int(levels.size())) return boxes;
  for (const Tree::Index index : levels[std::size_t(level)]) boxes.push_back(to_box3(tree_.getVolume(index)));
  return boxes;
}

std::vector<Box3> KdBvh::leaf_boxes() const {
  std::vector<Box3> boxes;
  for (const auto& level : volume_levels(tree_))
    for (const Tree::Index index : level) {
      const Children children = children_of(tree_, index);
      if (children.objects != children.objects_end) boxes.push_back(to_box3(tree_.getVolume(index)));
    }
  return boxes;
}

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
