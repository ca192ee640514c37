// The depth range a frame is shown with: the one asked for, or with --depth-range auto the
// frame's own nearest and farthest hit.
#pragma once

#include <optional>
#include <string>

#include "render/frame.h"

namespace raycast {

// The t of a frame's hits, as the depth image holds them (floats).
struct DepthSpan {
  float nearest = 0;   // smallest t of any hit
  float farthest = 0;  // largest t of any hit
};

// Nothing when no pixel's ray hit anything.
std::optional<DepthSpan> hit_depth_span(const Frame& frame);

// requested itself unless it is automatic. Automatic: the frame's nearest hit black and its
// farthest white; when every hit has one t, that t is white and 1 nearer black (a t so large
// that t - 1 rounds back to t: the next double below it), so that the hits stand out from the
// black of the misses; when nothing is hit, requested's own near_t and far_t.
DepthRange depth_range_in_use(const DepthRange& requested, const std::optional<DepthSpan>& span);

// "depth: t 5 to 9", "depth: t 3.2 to 11.7 (auto)", "depth: t 5 to 9 (auto: nothing hit)":
// what the overlay says in the depth mode. in_use: depth_range_in_use's answer.
std::string depth_range_text(const DepthRange& in_use, bool automatic, bool anything_hit);

}  // namespace raycast
