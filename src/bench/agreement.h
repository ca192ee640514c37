// When an accelerator's answers count as the linear list's: the one rule that both --compare
// and the sweep validate with, so that no speed is reported for wrong answers.
#pragma once

#include <optional>
#include <stdexcept>
#include <vector>

#include "accel/accel_kinds.h"

namespace raycast {

// Thrown when a structure disagrees with the linear list beyond the rule below.
class ValidationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using FrameAnswers = std::vector<std::optional<SceneHit>>;  // one closest hit (or none) per ray

struct Agreement {
  int other_shape_pixels = 0;              // rays answered differently (see count_disagreements)
  std::optional<std::size_t> first_pixel;  // the first of them, for the error message
};

// Rays where answers differ from expected. An exact kind must find the same shape at the same
// t; Embree (float) differs where it finds another shape at another point (another shape at the
// same t, within 1e-4, is a neighbouring triangle across a shared edge: the same surface).
Agreement count_disagreements(const FrameAnswers& expected, const FrameAnswers& answers, bool exact);

// An exact kind may differ nowhere; Embree on at most 0.1% of the hit_pixels.
bool agrees_closely_enough(const Agreement& agreement, bool exact, int hit_pixels);

int count_hits(const FrameAnswers& answers);

}  // namespace raycast
