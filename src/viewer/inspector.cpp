#include "viewer/inspector.h"

#include <algorithm>

#include "scene/camera_line.h"

namespace raycast {

void Inspector::pick(ImagePixel pixel) {
  pixel_ = pixel;
  walked_for_.reset();
}

bool Inspector::walk_due(const InspectedView& view) const {
  if (!pixel_) return false;
  if (!walked_for_) return true;
  const InspectedView& walked = *walked_for_;
  return walked.accel != view.accel || walked.width != view.width || walked.height != view.height ||
         !same_camera(walked.camera, view.camera);
}

void Inspector::walk(const Scene& scene, const InspectedView& view, const Accelerator& accelerator) {
  if (!pixel_ || view.width <= 0 || view.height <= 0) return;
  // The pixel keeps its place in the window; one a smaller image leaves outside goes to its edge.
  pixel_->x = std::clamp(pixel_->x, 0, view.width - 1);
  pixel_->y = std::clamp(pixel_->y, 0, view.height - 1);
  // The old walk goes first: a linear list's holds a step for every shape of the scene.
  inspection_.reset();
  inspection_ = inspect_pixel(scene, view.camera, view.width, view.height, accelerator, accel_name(view.accel),
                              pixel_->x, pixel_->y);
  shown_ = steps_to_show(*inspection_);
  walked_for_ = view;
  ++walks_;
}

void Inspector::forget_walk() {
  inspection_.reset();
  shown_.clear();
  walked_for_.reset();
  ++walks_;
}

}  // namespace raycast
