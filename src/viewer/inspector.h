// The ray inspector's state: the image pixel a click picked, its ray's walk through the
// structure in use (render/ray_inspection.h), made for the view of the last full pass, and the
// steps a person steps through. A walk is one ray, made on the window's thread: again whenever
// the view, the image's size or the structure changes, so that what is drawn is what the
// picture shows.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "accel/accel_kinds.h"
#include "render/ray_inspection.h"
#include "scene/camera.h"
#include "viewer/render_size.h"

namespace raycast {

// What a walk is made for: the structure, the camera and the image's size of a picture.
struct InspectedView {
  AccelKind accel = AccelKind::kKdBvh;
  Camera camera;
  int width = 0, height = 0;  // the image's, pixels
};

class Inspector {
 public:
  // A new pixel of the image (top-left origin): walked at the next chance.
  void pick(ImagePixel pixel);
  const std::optional<ImagePixel>& pixel() const { return pixel_; }

  // A pixel is picked and no walk of it has been made for view yet.
  bool walk_due(const InspectedView& view) const;
  // Walks the pixel (moved inside the image if a smaller one left it outside) along view's
  // camera with accelerator, which is view.accel's.
  void walk(const Scene& scene, const InspectedView& view, const Accelerator& accelerator);
  // The scene was replaced: the walk names shapes that are gone. The pixel stays, walked again
  // in the new scene's next picture.
  void forget_walk();

  const std::optional<PixelInspection>& inspection() const { return inspection_; }
  const std::vector<std::size_t>& shown_steps() const { return shown_; }  // steps_to_show of the walk
  std::uint64_t walks() const { return walks_; }  // how many walks were made: each changes the drawing

 private:
  std::optional<ImagePixel> pixel_;
  std::optional<InspectedView> walked_for_;
  std::optional<PixelInspection> inspection_;
  std::vector<std::size_t> shown_;
  std::uint64_t walks_ = 0;
};

}  // namespace raycast
