// The crossover sweep: for each N, build every accelerator of accel_table() (time and memory),
// validate each against the linear list on the rays of a frame, then time them all in
// interleaved passes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "accel/accel_kinds.h"
#include "bench/agreement.h"
#include "bench/bvh_stats.h"
#include "bench/frame_trace.h"
#include "bench/memory_meter.h"
#include "bench/sweep_scene.h"

namespace raycast {

struct SweepSettings {
  int width = 64, height = 48;  // pixels of every frame, one ray each
  int passes = 3;               // timed passes per structure; the median is reported
  double min_pass_ms = 20;      // a pass repeats the frame until it lasts this long
  // Above this N the linear list is not timed, and it is validated on every k-th ray of the frame
  // only (k = ceil(N / linear_max_n)), so that checking costs what it did at linear_max_n.
  std::optional<std::size_t> linear_max_n;
  std::uint64_t seed = 1;
};

// One accelerator at one N.
struct SweepAccel {
  AccelKind kind = AccelKind::kLinear;
  double build_ms = 0;               // wall clock of the build, apart from the passes
  MemoryUse memory;                  // what the built structure holds, beside the scene's shapes
  int other_shape_pixels = 0;        // validation rays answered unlike the linear list (within the rule)
  int frames_per_pass = 0;           // 0 when not timed
  std::vector<double> pass_ms;       // wall ms per frame of each pass
  std::vector<double> pass_cpu_ms;   // the thread's CPU ms per frame of each pass: less when it waited
  std::optional<double> ms;          // median of pass_ms; none when not timed
  std::optional<TestsPerRay> tests;  // per ray, over the validation rays; none for Embree
};

// Which rays of the frame were checked against the linear list.
struct SweepValidation {
  std::size_t stride = 1;  // every stride-th ray of the frame, from the first
  std::size_t rays = 0;    // that many
  int hit_pixels = 0;      // of them, rays that hit a shape
};

struct SweepPoint {
  std::size_t n = 0;               // shapes in the scene
  double size = 0;                 // world units: sphere radius or triangle spread
  MemoryUse scene_memory;          // the scene's shape objects, measured while making the scene
  BvhShape tree;                   // the KdBVH's boxes and depth
  long long rays = 0;              // rays per frame, one per pixel
  long long hit_pixels = 0;        // rays of the frame that hit a shape (by the KdBVH, validated)
  SweepValidation validation;      // the rays the linear list answered to check the others
  std::vector<SweepAccel> accels;  // every kind of accel_table(), in its order
};

// The entry of kind, or nullptr when this build lacks it.
const SweepAccel* find_accel(const SweepPoint& point, AccelKind kind);

// Throws ValidationError when a kind disagrees with the linear list beyond agrees_closely_enough.
SweepPoint measure_sweep_point(SweepKind kind, std::size_t n, const SweepSettings& settings);

}  // namespace raycast
