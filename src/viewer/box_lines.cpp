#include "viewer/box_lines.h"

#include <algorithm>

namespace raycast {
namespace {

// Lines nearer than this (in units of the image plane's distance) are clipped: far enough from
// the eye that a box around it does not project to infinity, near enough to keep what is seen.
constexpr double kNearT = 1e-3;
constexpr double kFarT = 1e9;

}  // namespace

ShownBoxes shown_boxes(const Accelerator& accelerator, int level) {
  ShownBoxes shown;
  shown.levels = accelerator.box_levels();
  if (shown.levels == 0) return shown;
  shown.level = std::clamp(level, 0, shown.levels);
  shown.leaves = shown.level == shown.levels;
  shown.boxes = shown.leaves ? accelerator.leaf_boxes() : accelerator.boxes_at_level(shown.level);
  return shown;
}

std::string boxes_line(const std::string& accel, const ShownBoxes& shown) {
  if (shown.levels == 0) return "boxes: " + accel + " is not a tree (b: kdbvh or bvh)";
  const std::string level =
      shown.leaves ? "the leaves (level " + std::to_string(shown.level) + ")" : "level " + std::to_string(shown.level);
  return "boxes: " + accel + " " + level + " of 0.." + std::to_string(shown.levels) + ", " +
         std::to_string(shown.boxes.size()) + (shown.boxes.size() == 1 ? " box" : " boxes") + "  [v , .]";
}

void project_lines(LineSet& lines, const Camera& camera, int width, int height) {
  const Eigen::Matrix4f matrix = camera.clip_from_world(width, height, kNearT, kFarT).cast<float>();
  std::copy(matrix.data(), matrix.data() + 16, lines.clip_from_world.begin());  // Eigen is column-major too
}

LineSet box_lines(const std::vector<Box3>& boxes) {
  LineSet lines;
  lines.world_xyz.reserve(boxes.size() * 12 * 2 * 3);
  for (const Box3& box : boxes) {
    // Corner i takes max on the axes whose bit is set; an edge joins corners one bit apart.
    for (int i = 0; i < 8; ++i)
      for (int axis = 0; axis < 3; ++axis) {
        if (i & (1 << axis)) continue;
        for (const int corner : {i, i | (1 << axis)})
          for (int c = 0; c < 3; ++c)
            lines.world_xyz.push_back(float((corner & (1 << c)) ? box.max()[c] : box.min()[c]));
      }
  }
  return lines;
}

}  // namespace raycast
