#include "accel/kdbvh.h"

#include <algorithm>
#include <limits>
#include <unordered_map>

#include "accel/ray_minimizer.h"
#include "accel/ray_walk.h"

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

// Where each volume and shape sits in the tree: what the walk needs to name the volume or shape
// Eigen asks about (it hands out references into the tree) and the volume it took off its queue
// to ask (their parent).
struct TreeMap {
  std::unordered_map<const Eigen::AlignedBox3f*, KdBvh::Tree::Index> volume_at;
  std::vector<int> level;                            // per volume index
  std::vector<KdBvh::Tree::Index> parent_of_volume;  // -1 for the root
  std::unordered_map<const KdBvhObject*, KdBvh::Tree::Index> parent_of_object;
};

TreeMap map_tree(const KdBvh::Tree& tree) {
  TreeMap map;
  const auto levels = volume_levels(tree);
  for (std::size_t level = 0; level < levels.size(); ++level) {
    for (const KdBvh::Tree::Index index : levels[level]) {
      if (std::size_t(index) >= map.level.size()) {
        map.level.resize(std::size_t(index) + 1, 0);
        map.parent_of_volume.resize(std::size_t(index) + 1, -1);
      }
      map.level[std::size_t(index)] = int(level);
      map.volume_at[&tree.getVolume(index)] = index;
    }
  }
  for (const auto& level : levels)
    for (const KdBvh::Tree::Index index : level) {
      const Children children = children_of(tree, index);
      for (auto volume = children.volumes; volume != children.volumes_end; ++volume)
        map.parent_of_volume[std::size_t(*volume)] = index;
      for (auto object = children.objects; object != children.objects_end; ++object)
        map.parent_of_object[&*object] = index;
    }
  return map;
}

// The counting minimizer, also recording each question Eigen asks in a walk. A volume whose bound
// is below Eigen's minimum is queued; Eigen takes every queued volume off its queue in the end,
// and the first question about one of its children shows when: then it is opened.
class WalkingRayMinimizer : public CountingRayMinimizer {
 public:
  WalkingRayMinimizer(const KdBvh::Tree& tree, const Ray& ray, const Interval& interval, RayWalk& walk)
      : CountingRayMinimizer(ray, interval, walk.counts), map_(map_tree(tree)), recorder_(walk) {}

  Scalar minimumOnVolume(const Eigen::AlignedBox3f& box) {
    const double limit = t_max();
    const double best = best_t();
    const Scalar value = CountingRayMinimizer::minimumOnVolume(box);
    const auto found = map_.volume_at.find(&box);
    const KdBvh::Tree::Index index = found == map_.volume_at.end() ? -1 : found->second;
    if (index >= 0) opening(map_.parent_of_volume[std::size_t(index)]);
    const std::optional<double> entry = ray_box_entry(ray_, inverse_direction_, box, limit);
    const bool missed = !(value < std::numeric_limits<Scalar>::infinity());
    const std::size_t step = recorder_.add_box(to_box3(box), index >= 0 ? map_.level[std::size_t(index)] : 0,
                                               missed || !entry ? kNoT : *entry, best, missed ? kNoT : double(value));
    if (!missed && value < minimum_ && index >= 0) queued_[index] = step;
    return value;
  }

  Scalar minimumOnObject(const KdBvhObject& object) {
    const auto parent = map_.parent_of_object.find(&object);
    if (parent != map_.parent_of_object.end()) opening(parent->second);
    const bool had = bool(closest_);
    const double best = best_t();
    const std::size_t index_before = closest_index_;
    const Scalar value = CountingRayMinimizer::minimumOnObject(object);
    const bool took = closest_ && (!had || closest_->t != best || closest_index_ != index_before);
    recorder_.add_shape(object.index, took, closest_ ? closest_->t : kNoT, best);
    minimum_ = std::min(minimum_, value);  // as BVMinimize keeps it
    return value;
  }

 private:
  double best_t() const { return closest_ ? closest_->t : std::numeric_limits<double>::infinity(); }
  void opening(KdBvh::Tree::Index volume) {
    const auto found = queued_.find(volume);
    if (found == queued_.end()) return;
    recorder_.opened(found->second);
    queued_.erase(found);
  }

  TreeMap map_;
  WalkRecorder recorder_;
  std::unordered_map<KdBvh::Tree::Index, std::size_t> queued_;  // volume -> its step
  Scalar minimum_ = std::numeric_limits<Scalar>::max();         // BVMinimize's starting minimum
};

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

std::optional<SceneHit> KdBvh::closest_hit_walked(const Ray& ray, const Interval& interval, RayWalk& walk) const {
  if (empty_) return std::nullopt;
  WalkingRayMinimizer minimizer(tree_, ray, interval, walk);
  if (misses_root(tree_, minimizer)) return std::nullopt;
  return minimize(tree_, minimizer);
}

}  // namespace raycast
