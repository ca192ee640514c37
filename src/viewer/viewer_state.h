// What the window shows: the image mode, the accelerator, the overlay and the camera. Plain
// state that the key handler changes, shared by the window, --headless --keys and the tests.
#pragma once

#include "accel/accel_kinds.h"
#include "render/cost_image.h"
#include "render/image_mode.h"
#include "scene/camera.h"

namespace raycast {

struct ViewerState {
  ImageMode mode = ImageMode::kDiffuse;              // the image on screen
  CostView cost_view = CostView::kTests;             // what the cost image shows: tests or time per ray
  CostScaleKind cost_scale = CostScaleKind::kFixed;  // ... on the fixed scale or the frame's own
  AccelKind accel = AccelKind::kKdBvh;               // the structure renders use
  bool overlay = true;                               // the text overlay is drawn
  bool help = false;                                 // the overlay lists the keys
  int help_page = 0;                                 // the page of the key list shown, from 0 (h steps through them)
  int help_pages = 1;                                // how many the window's size makes: the window sets it
  bool show_boxes = false;                           // v: the tree's boxes drawn over the picture
  int box_level = 0;                                 // their level (, and . move it); the leaves past the last
  bool inspecting = false;                           // i: a click walks the pixel's ray, drawn over the picture
  int inspect_step = 0;    // the step shown, an index into the walk's steps_to_show ([ ] Home End move it)
  Camera camera;           // the view; starts as the scene's camera
  Camera home_camera;      // what Backspace returns to: the file's camera, or --camera's
  double move_step = 0.1;  // world units one w/a/s/d/e/c press moves the eye (+ and - double, halve)
};

}  // namespace raycast
