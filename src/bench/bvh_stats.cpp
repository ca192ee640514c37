#include "bench/bvh_stats.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "core/statistics.h"
#include "core/stopwatch.h"
#include "scene/scene_file.h"

namespace raycast {

BvhShape bvh_shape(const KdBvh::Tree& tree) {
  // Depth-first from the root; a shape's depth is the number of boxes above it. Eigen's
  // root index is -1 when the tree has fewer than two shapes: getChildren then lists them all.
  BvhShape shape;
  double depth_sum = 0;
  std::vector<std::pair<KdBvh::Tree::Index, int>> todo{{tree.getRootIndex(), 0}};
  while (!todo.empty()) {
    const auto [index, depth] = todo.back();
    todo.pop_back();
    const int boxes_above = index < 0 ? 0 : depth + 1;
    if (index >= 0) ++shape.nodes;
    KdBvh::Tree::VolumeIterator volume = nullptr, volume_end = nullptr;
    KdBvh::Tree::ObjectIterator object = nullptr, object_end = nullptr;
    tree.getChildren(index, volume, volume_end, object, object_end);
    if (object != object_end && index >= 0) ++shape.leaf_nodes;
    for (; object != object_end; ++object) {
      ++shape.objects;
      depth_sum += boxes_above;
      shape.depth = std::max(shape.depth, boxes_above);
    }
    for (; volume != volume_end; ++volume) todo.emplace_back(*volume, boxes_above);
  }
  shape.mean_depth = shape.objects ? depth_sum / double(shape.objects) : 0;
  return shape;
}

BvhReport bvh_report(const std::string& scene_path, int builds) {
  std::vector<std::string> warnings;  // a scene the renderer accepts is good enough here
  const Scene scene = load_scene(scene_path, warnings);
  BvhReport report;
  report.scene = scene_path;
  report.shapes = scene.shapes.size();
  report.triangles = scene.triangle_count;
  for (int i = 0; i < std::max(1, builds); ++i) {
    const Stopwatch build;
    const KdBvh tree(scene.shapes);
    report.build_ms.push_back(build.elapsed_ms());
    if (i == 0) report.shape = bvh_shape(tree.tree());
  }
  report.build_median_ms = median(report.build_ms);
  if (report.shape.objects != report.shapes)
    throw std::runtime_error("the KdBVH of " + scene_path + " reaches " + std::to_string(report.shape.objects) +
                             " of its " + std::to_string(report.shapes) + " shapes");
  return report;
}

std::string bvh_report_table(const BvhReport& r) {
  char text[512];
  std::snprintf(text, sizeof text,
                "KdBVH of %s: %zu shapes (%zu triangles)\n"
                "  %zu boxes, %zu of them holding shapes, depth %d (mean shape depth %.1f)\n"
                "  build %.1f ms (median of %zu build%s)\n",
                r.scene.c_str(), r.shapes, r.triangles, r.shape.nodes, r.shape.leaf_nodes, r.shape.depth,
                r.shape.mean_depth, r.build_median_ms, r.build_ms.size(), r.build_ms.size() == 1 ? "" : "s");
  return text;
}

Json bvh_report_json(const BvhReport& r) {
  Json json;
  json["scene"] = r.scene;
  json["shapes"] = r.shapes;
  json["triangles"] = r.triangles;
  json["nodes"] = r.shape.nodes;
  json["leaf_nodes"] = r.shape.leaf_nodes;
  json["objects"] = r.shape.objects;
  json["depth"] = r.shape.depth;
  json["mean_depth"] = r.shape.mean_depth;
  json["builds"] = r.build_ms.size();
  json["build_ms"] = r.build_ms;
  json["build_median_ms"] = r.build_median_ms;
  return json;
}

}  // namespace raycast
