// One frame of primary rays traced through an accelerator: the answers, for checking two
// accelerators against each other, and the time, for the sweep.
#pragma once

#include <optional>
#include <vector>

#include "accel/accelerator.h"
#include "scene/camera.h"

namespace raycast {

// What one pixel's ray found; two accelerators agree on a pixel when these are equal.
struct PixelAnswer {
  bool hit = false;
  std::size_t shape_index = 0;  // position of the shape in the scene (when hit)
  double t = 0;                 // ray parameter of the hit (when hit)

  bool operator==(const PixelAnswer& other) const {
    return hit == other.hit && (!hit || (shape_index == other.shape_index && t == other.t));
  }
};

// The primary rays of a width x height image, row by row from the bottom, as the renderer
// casts them. Made once per scene so that the timed loop measures the closest-hit queries only.
std::vector<Ray> frame_rays(const Camera& camera, int width, int height);

std::vector<PixelAnswer> trace_answers(const Accelerator& accelerator, const std::vector<Ray>& rays);

// The first pixel where the two answer lists differ, or nothing when they agree everywhere.
std::optional<std::size_t> first_disagreement(const std::vector<PixelAnswer>& a, const std::vector<PixelAnswer>& b);

struct FrameTiming {
  double ms_per_frame = 0;  // wall-clock time of all frames / frames, steady_clock
  long long hits = 0;       // rays that hit something, summed over the frames
};

// Traces every ray frames times on the calling thread.
FrameTiming time_frames(const Accelerator& accelerator, const std::vector<Ray>& rays, int frames);

}  // namespace raycast
