// Our BVH against Embree used as its own users use it (embree_frames.h), on one scene at its own
// size, one thread. Validate, then time: our BVH's answers are checked against the linear list on
// a sample of rays, and every Embree frame against our BVH on every pixel, before any frame is
// timed. Then, in interleaved passes, each frame kind:
//   - the query frames: ray generation, the closest-hit query, the raw hit stored, for our BVH
//     (closest_shape, and closest_shapes on 4x2 tiles, one packet each, checked against it bit
//     for bit) and for Embree (rtcIntersect1 at quality HIGH and at its default, MEDIUM;
//     rtcIntersect8 on 4x2 tiles and rtcIntersect16 on 4x4, HIGH);
//   - the renderer's whole frame on one thread (what the window pays), with our BVH and with
//     --accel embree;
//   - the builds on every core: our BVH, and Embree at MEDIUM and HIGH.
#pragma once

#include <string>
#include <vector>

#include "core/json_text.h"

namespace raycast {

struct TimedKind {
  std::string name;
  std::vector<double> wall_ms;  // one per pass
  std::vector<double> cpu_ms;   // the CPU time of the same passes (the thread's, or the process's for the renderer)
  int other_shape_pixels = 0;   // pixels where its answer differs from our BVH's (Embree's frames)
};

struct YardstickResult {
  std::string scene;
  int width = 0, height = 0;
  std::size_t shapes = 0;
  int hit_pixels = 0;           // by our BVH
  std::size_t linear_rays = 0;  // rays on which our BVH was checked against the linear list
  bool embree_native_ray16 = false;
  std::vector<TimedKind> frames;  // one thread
  std::vector<TimedKind> builds;  // every core
};

// Throws SceneError for a bad scene, ValidationError (agreement.h) when our BVH disagrees with
// the linear list on a ray of the sample or an Embree frame with our BVH on more than 0.1% of
// the hit pixels.
YardstickResult measure_yardstick(const std::string& scene_path, int passes);

// The ratios the targets are stated in, from the medians: query frame / Embree's rtcIntersect1
// HIGH (and MEDIUM), renderer frame / query frame and / packet frame (the renderer traces packets
// too), query frame / rtcIntersect8 and 16, our packet frame / rtcIntersect8 and / our query
// frame, build / Embree's MEDIUM build.
Json yardstick_ratios(const YardstickResult& result);

std::string yardstick_table(const YardstickResult& result);
Json yardstick_json(const YardstickResult& result);
// Over every scene: each ratio's largest value and the scene it comes from, in yardstick_ratios' order.
Json yardstick_worst_json(const std::vector<YardstickResult>& results);

}  // namespace raycast
