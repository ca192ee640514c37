#include "render/depth_span.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace raycast {

std::optional<DepthSpan> hit_depth_span(const Frame& frame) {
  std::optional<DepthSpan> span;
  for (std::size_t i = 0; i < frame.hit.size(); ++i) {
    if (!frame.hit[i]) continue;
    const float t = frame.depth[i];
    if (!span)
      span = DepthSpan{t, t};
    else
      span = DepthSpan{std::min(span->nearest, t), std::max(span->farthest, t)};
  }
  return span;
}

DepthRange depth_range_in_use(const DepthRange& requested, const std::optional<DepthSpan>& span) {
  if (!requested.automatic || !span) return requested;
  DepthRange range = requested;
  range.far_t = span->farthest;
  range.near_t = span->nearest < span->farthest ? double(span->nearest) : double(span->farthest) - 1.0;
  if (!(range.near_t < range.far_t))
    range.near_t = std::nextafter(range.far_t, -std::numeric_limits<double>::infinity());
  return range;
}

std::string depth_range_text(const DepthRange& in_use, bool automatic, bool anything_hit) {
  char text[128];
  std::snprintf(text, sizeof text, "depth: t %.4g to %.4g", in_use.near_t, in_use.far_t);
  if (!automatic) return text;
  return std::string(text) + (anything_hit ? " (auto)" : " (auto: nothing hit)");
}

}  // namespace raycast
