// One render of the scene's camera, with a progress bar on a terminal: what --write and
// --headless both start from.
#pragma once

#include "accel/accel_kinds.h"
#include "render/frame.h"
#include "render/frame_files.h"
#include "scene/scene.h"

namespace raycast {

struct RenderedFrame {
  Frame frame;
  RenderRecord record;     // the scene, the accelerator, its build time and the render's statistics
  BuiltAccelerator built;  // the structure it was traced with (its boxes, for --headless's v)
};

// Builds the accelerator (timed apart from the render) and renders camera's view at width x
// height on threads threads (0 = all cores), then measures every ray in a second pass for the
// cost image (frame.cost, record.cost). quiet: no progress bar.
RenderedFrame render_once(const Scene& scene, const Camera& camera, AccelKind accel, int width, int height, int threads,
                          bool quiet);

}  // namespace raycast
