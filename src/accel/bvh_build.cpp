#include "accel/bvh_build.h"

#include <algorithm>
#include <cmath>

namespace raycast {
namespace {

constexpr int kBins = 16;                 // candidate split planes per axis: bins - 1
constexpr double kTraversalCost = 1.0;    // a box test, against 1.0 for a shape test
constexpr int kMaxDepth = 60;             // below this every range becomes a leaf (the stack holds 64)
// Node boxes grow by this much of their largest coordinate (and 1e-9 absolute): a hit the
// shapes' own code finds just on a box's face, after rounding, must not be pruned away.
constexpr double kBoxGrowth = 1e-9;

struct BuildShape {
  Box3 box;           // the shape's bounds
  Vec3 centroid;      // the box's centre: where the shape is binned
  std::uint32_t index;  // position in the scene
};

double surface_area(const Box3& box) {
  if (box.isEmpty()) return 0;
  const Vec3 size = box.sizes();
  return 2 * (size.x() * size.y() + size.y() * size.z() + size.z() * size.x());
}

struct Split {
  int axis = -1;           // -1: no split better than a leaf
  double position = 0;     // centroids below go left
  double cost = 0;         // SAH cost of the split, in units of shape tests
};

class Builder {
 public:
  Builder(std::vector<BuildShape>& shapes, int max_leaf) : shapes_(shapes), max_leaf_(max_leaf) {}

  std::vector<Bvh::Node> nodes;

  void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, int depth) {
    Box3 box, centroids;
    for (std::uint32_t i = begin; i < end; ++i) {
      box.extend(shapes_[i].box);
      centroids.extend(shapes_[i].centroid);
    }
    set_box(nodes[node], box);
    const std::uint32_t count = end - begin;
    const Split split = best_split(begin, end, box, centroids);
    const double leaf_cost = double(count);
    const bool may_be_leaf = int(count) <= max_leaf_ || depth >= kMaxDepth;
    if (count <= 1 || depth >= kMaxDepth || (may_be_leaf && (split.axis < 0 || split.cost >= leaf_cost)))
      return make_leaf(node, begin, count);

    std::uint32_t middle = begin + count / 2;  // shapes that cannot be told apart: halve the range
    if (split.axis >= 0) {
      const auto goes_left = [&](const BuildShape& s) { return s.centroid[split.axis] < split.position; };
      middle = std::uint32_t(std::partition(shapes_.begin() + begin, shapes_.begin() + end, goes_left) -
                             shapes_.begin());
      if (middle == begin || middle == end) middle = begin + count / 2;
    }
    const std::uint32_t children = std::uint32_t(nodes.size());
    nodes.resize(nodes.size() + 2);
    nodes[node].first = children;
    nodes[node].count = 0;
    build(children, begin, middle, depth + 1);
    build(children + 1, middle, end, depth + 1);
  }

 private:
  void make_leaf(std::uint32_t node, std::uint32_t begin, std::uint32_t count) {
    nodes[node].first = begin;
    nodes[node].count = count;
  }

  static void set_box(Bvh::Node& node, const Box3& box) {
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = box.min()[axis], hi = box.max()[axis];
      const double growth = kBoxGrowth * (1 + std::max(std::abs(lo), std::abs(hi)));
      node.lo[axis] = lo - growth;
      node.hi[axis] = hi + growth;
    }
  }

  // The cheapest of the kBins - 1 planes on each axis by the surface area heuristic: a ray that
  // reaches the node tests a child's shapes with probability area(child) / area(node).
  Split best_split(std::uint32_t begin, std::uint32_t end, const Box3& node_box, const Box3& centroids) const {
    Split best;
    const double node_area = surface_area(node_box);
    if (node_area <= 0) return best;
    for (int axis = 0; axis < 3; ++axis) {
      const double lo = centroids.min()[axis], extent = centroids.max()[axis] - lo;
      if (!(extent > 0)) continue;
      Box3 bin_box[kBins];
      int bin_count[kBins] = {};
      for (std::uint32_t i = begin; i < end; ++i) {
        const int bin = std::min(kBins - 1, int((shapes_[i].centroid[axis] - lo) / extent * kBins));
        bin_box[bin].extend(shapes_[i].box);
        ++bin_count[bin];
      }
      // Areas and counts of everything right of each plane, then a sweep from the left.
      double right_area[kBins];
      int right_count[kBins];
      Box3 right;
      int count = 0;
      for (int b = kBins - 1; b > 0; --b) {
        right.extend(bin_box[b]);
        count += bin_count[b];
        right_area[b] = surface_area(right);
        right_count[b] = count;
      }
      Box3 left;
      int left_count = 0;
      for (int b = 1; b < kBins; ++b) {  // the plane between bin b - 1 and bin b
        left.extend(bin_box[b - 1]);
        left_count += bin_count[b - 1];
        if (left_count == 0 || right_count[b] == 0) continue;
        const double cost =
            kTraversalCost + (left_count * surface_area(left) + right_count[b] * right_area[b]) / node_area;
        if (best.axis < 0 || cost < best.cost) {
          best.axis = axis;
          best.position = lo + extent * b / kBins;
          best.cost = cost;
        }
      }
    }
    return best;
  }

  std::vector<BuildShape>& shapes_;
  int max_leaf_;
};

}  // namespace

BvhBuild build_bvh(const std::vector<std::unique_ptr<Shape>>& shapes, int max_leaf) {
  BvhBuild result;
  if (shapes.empty()) return result;
  std::vector<BuildShape> build_shapes;
  build_shapes.reserve(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Box3 box = shapes[i]->bounds();
    build_shapes.push_back({box, box.center(), std::uint32_t(i)});
  }
  Builder builder(build_shapes, max_leaf);
  builder.nodes.resize(1);
  builder.nodes.reserve(2 * shapes.size());
  builder.build(0, 0, std::uint32_t(build_shapes.size()), 0);
  result.nodes = std::move(builder.nodes);
  result.order.reserve(build_shapes.size());
  for (const BuildShape& s : build_shapes) result.order.push_back(s.index);
  return result;
}

}  // namespace raycast
