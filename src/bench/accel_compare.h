// The accelerators side by side on one scene: each validated against the linear list on every
// pixel first, then timed in interleaved passes on one thread (wall and thread CPU time, so a
// loaded machine shows) and on every core (wall and the CPU time of all threads), with build
// times apart and the speed-up from one thread to all. The linear list is timed once on one
// thread (its validation trace) and once on every core. The structures that count their tests
// are also timed one ray at a time with and without counting, to show what counting costs.
#pragma once

#include <string>
#include <vector>

#include "accel/accel_kinds.h"
#include "bench/frame_trace.h"
#include "bench/thread_scaling.h"
#include "core/json_text.h"

namespace raycast {

struct ComparedAccel {
  AccelKind kind = AccelKind::kLinear;
  double build_ms = 0;
  int other_shape_pixels = 0;              // pixels where it disagreed with the linear list (see disagreements())
  std::vector<double> one_thread_ms;       // wall time of each pass on the calling thread
  std::vector<double> one_thread_cpu_ms;   // that thread's CPU time of each pass
  std::vector<double> all_threads_ms;      // wall time of each pass through the renderer, every core
  std::vector<double> all_threads_cpu_ms;  // the process's CPU time of each of those passes, all threads
  std::optional<TestsPerRay> tests;        // per ray over the frame; none for Embree
  // One ray at a time over the counting sample, one thread, CPU ns per ray of each pass: through
  // the uncounted query the renderer uses, and through the counting one. Empty for Embree.
  int counting_rays = 0;  // how many: the linear list, a thousand times slower, takes fewer
  std::vector<double> uncounted_ns_per_ray;
  std::vector<double> counted_ns_per_ray;
};

struct AccelComparison {
  std::string scene;
  int width = 0, height = 0;         // pixels: the scene's own `screen`
  int threads = 0;                   // of the all-threads passes
  int hit_pixels = 0;                // pixels whose ray hits something (by the linear list)
  std::vector<ComparedAccel> kinds;  // in accel_table() order
};

ThreadScaling thread_scaling(const ComparedAccel& compared, int threads);

// Throws SceneError for a bad scene, ValidationError (agreement.h) when an exact kind disagrees with
// the linear list on any pixel or Embree on more than 0.1% of the hit pixels.
AccelComparison compare_accelerators(const std::string& scene_path, int passes);

std::string comparison_table(const AccelComparison& comparison);
Json comparison_json(const AccelComparison& comparison);

}  // namespace raycast
