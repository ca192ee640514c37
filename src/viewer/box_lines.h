// A tree's boxes as lines over the picture (the window's v): which boxes the chosen level
// shows, and their twelve edges each, projected by the camera that made the image.
#pragma once

#include <string>
#include <vector>

#include "accel/accelerator.h"
#include "core/line_set.h"
#include "scene/camera.h"

namespace raycast {

// The boxes of level of accelerator's tree: levels 0 .. box_levels() - 1 are the tree's own,
// level box_levels() its leaves (the boxes holding shapes). level is clamped to that range.
struct ShownBoxes {
  std::vector<Box3> boxes;
  int level = 0;        // the level shown, after clamping
  int levels = 0;       // the tree's levels of boxes (0: not a tree)
  bool leaves = false;  // the level shown is the leaves'
};
ShownBoxes shown_boxes(const Accelerator& accelerator, int level);

// The overlay's line: "boxes: level 3 of 0..16, 8 boxes [v , .]", or why there are none.
std::string boxes_line(const std::string& accel, const ShownBoxes& shown);

// Every edge of every box, with no projection yet (world_xyz only: it does not change as the
// camera moves, so the window keeps it while the view changes).
LineSet box_lines(const std::vector<Box3>& boxes);

// lines' projection set to camera's, for a width x height image.
void project_lines(LineSet& lines, const Camera& camera, int width, int height);

}  // namespace raycast
