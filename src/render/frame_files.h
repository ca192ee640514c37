// Writing one rendered frame as the files of `--write DIR` (and of the window's `p` key).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accel/accel_kinds.h"
#include "core/output_folder.h"
#include "render/cost_image.h"
#include "render/depth_span.h"
#include "render/frame.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace raycast {

// What render.json says about the render whose images lie beside it.
struct RenderRecord {
  std::string scene;          // the scene file
  std::size_t shapes = 0;     // in the scene
  std::size_t triangles = 0;  // of which mesh triangles
  Camera camera;              // the view rendered (render.json holds it as a camera line)
  AccelKind accel = AccelKind::kLinear;
  double build_ms = 0;              // building the accelerator, apart from the render
  RenderStats stats;                // the render itself
  std::optional<CostSummary> cost;  // tests and ns per ray, from a cost pass apart from the timed one
  bool cost_counted = false;        // cost holds test counts (Embree's holds times only)
  // The cost pass's wall time: it runs after the timed pass and takes about three times as long,
  // so a summary giving render_ms alone hides most of the wait.
  double cost_pass_ms = 0;
  // Filled by add_frame_files from the frame: the t of its hits (none when nothing is hit) and
  // the range depth.png shows.
  std::optional<DepthSpan> hit_t;
  DepthRange depth_png;
};

RenderRecord render_record(const Scene& scene, const Camera& camera, AccelKind accel, double build_ms,
                           const RenderStats& stats);

// render.json's text for a frame of width x height pixels.
std::string render_json(const RenderRecord& record, int width, int height);

// Writes diffuse/depth/normal/id .png and .pfm (id.pfm: each pixel's Frame::shape), cost.png and cost.pfm when the
// frame has a cost pass (cost.png shows tests per ray, or for Embree ns per ray; cost.pfm's three channels are box
// tests, shape tests and ns per ray) and render.json into folder's new set (the caller adds what else belongs to it,
// then commits). Throws FileError.
void add_frame_files(OutputFolder& folder, const Frame& frame, const DepthRange& depth_range,
                     const RenderRecord& record);

}  // namespace raycast
