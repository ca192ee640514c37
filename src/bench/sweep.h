// The crossover sweep: for each N, validate that the linear list and the KdBVH agree on
// every pixel of a frame, then time both.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/bvh_stats.h"
#include "bench/sweep_scene.h"

namespace raycast {

struct SweepSettings {
  int width = 64, height = 48;              // pixels of every frame, one ray each
  int passes = 3;                           // timed passes per structure; the median is reported
  double min_pass_ms = 20;                  // a pass repeats the frame until it lasts this long
  std::optional<std::size_t> linear_max_n;  // above this N the linear list is validated, not timed
  std::uint64_t seed = 1;
};

struct SweepPoint {
  std::size_t n = 0;                        // shapes in the scene
  double size = 0;                          // world units: sphere radius or triangle spread
  double build_ms = 0;                      // one KdBVH build, apart from the passes
  BvhShape tree;                            // the KdBVH's boxes and depth
  long long rays = 0;                       // rays per frame, one per pixel
  long long hit_pixels = 0;                 // rays of the frame that hit a shape
  int linear_frames = 0, kdbvh_frames = 0;  // frames per pass of each structure
  std::vector<double> linear_pass_ms;       // ms per frame of each pass (empty when not timed)
  std::vector<double> kdbvh_pass_ms;
  std::optional<double> linear_ms;  // median of the passes, ms per frame
  double kdbvh_ms = 0;
};

// Thrown when the two structures disagree on a pixel: no speed is reported for wrong answers.
class ValidationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

SweepPoint measure_sweep_point(SweepKind kind, std::size_t n, const SweepSettings& settings);

}  // namespace raycast
