// One frame of primary rays traced through an accelerator: the answers, for checking two
// accelerators against each other, and the time, for the sweep.
#pragma once

#include <optional>
#include <vector>

#include "accel/accelerator.h"
#include "bench/agreement.h"
#include "core/json_text.h"
#include "scene/camera.h"

namespace raycast {

// The primary rays of a width x height image, row by row from the bottom, as the renderer
// casts them. Made once per scene so that the timed loop measures the closest-hit queries only.
std::vector<Ray> frame_rays(const Camera& camera, int width, int height);

// items[0], items[k], items[2k], ...: a sample spread over the whole frame.
template <typename Item>
std::vector<Item> every_kth(const std::vector<Item>& items, std::size_t k) {
  std::vector<Item> picked;
  for (std::size_t i = 0; i < items.size(); i += k) picked.push_back(items[i]);
  return picked;
}

// Every ray of the frame through one closest_hits call, so that the linear list traces them in
// packets as it does for the renderer.
FrameAnswers trace_frame(const Accelerator& accelerator, const std::vector<Ray>& rays);

struct FrameTiming {
  double ms_per_frame = 0;      // wall-clock time of all frames / frames, steady_clock
  double cpu_ms_per_frame = 0;  // the calling thread's CPU time / frames: below the wall time when it waited
  long long hits = 0;           // rays that hit something, summed over the frames
};

// Box tests and shape tests per ray, averaged over a frame's rays.
struct TestsPerRay {
  double box_tests = 0;
  double shape_tests = 0;
};

// What the structure's counting path reports for these rays; nothing for a structure that cannot
// count (Embree). Untimed: counting is a separate traversal, the timed passes do not count.
std::optional<TestsPerRay> tests_per_ray(const Accelerator& accelerator, const std::vector<Ray>& rays);
Json tests_per_ray_json(const std::optional<TestsPerRay>& tests);

// One ray at a time on the calling thread, through closest_hit, or through closest_hit_counted
// when counted: the thread's CPU time per ray, ns. Beside each other they show what counting
// costs, and that the uncounted query, which the renderer uses, does not pay it.
double single_ray_ns(const Accelerator& accelerator, const std::vector<Ray>& rays, bool counted);

// Traces every ray frames times on the calling thread.
FrameTiming time_frames(const Accelerator& accelerator, const std::vector<Ray>& rays, int frames);

}  // namespace raycast
