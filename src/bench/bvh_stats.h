// The shape of a KdBVH (counted by walking it, not by formula) and the time it takes to build.
#pragma once

#include <string>
#include <vector>

#include "accel/kdbvh.h"
#include "core/json_text.h"

namespace raycast {

struct BvhShape {
  std::size_t nodes = 0;       // bounding boxes (Eigen's internal nodes)
  std::size_t leaf_nodes = 0;  // boxes with at least one shape among their children
  std::size_t objects = 0;     // shapes reached from the root: must be every shape of the scene
  int depth = 0;               // boxes on the longest root-to-shape path (0 for one shape)
  double mean_depth = 0;       // boxes on the root-to-shape path, averaged over the shapes
};

BvhShape bvh_shape(const KdBvh::Tree& tree);

struct BvhReport {
  std::string scene;             // the scene file
  std::size_t shapes = 0;        // in the scene
  std::size_t triangles = 0;     // of which mesh triangles
  BvhShape shape;                // of the tree built over them
  std::vector<double> build_ms;  // each build, steady_clock, KdBvh's constructor whole
  double build_median_ms = 0;
};

// Loads the scene and builds its KdBVH builds times. Throws SceneError (or std::runtime_error
// when the tree does not reach every shape).
BvhReport bvh_report(const std::string& scene_path, int builds);

std::string bvh_report_table(const BvhReport& report);  // human lines
Json bvh_report_json(const BvhReport& report);          // one JSON object

}  // namespace raycast
