#include "render/frame.h"

#include <algorithm>
#include <cmath>

#include "render/depth_span.h"
#include "render/shape_colour.h"

namespace raycast {
namespace {

std::uint8_t to_byte(float value) {
  const float clamped = std::clamp(value, 0.0f, 1.0f);
  return static_cast<std::uint8_t>(std::lround(clamped * 255.0f));
}

Vec3f display_value(const Frame& frame, std::size_t i, ImageMode mode, const DepthRange& range) {
  switch (mode) {
    case ImageMode::kDiffuse: return frame.diffuse[i];
    case ImageMode::kDepth: {
      return Vec3f::Constant(float(range.grey(frame.depth[i])));
    }
    case ImageMode::kNormal: return (frame.normal[i] + Vec3f::Ones()) * 0.5f;
    case ImageMode::kId: {
      const Rgb8 colour = shape_colour(std::uint32_t(frame.shape_group[i]));
      return Vec3f(colour[0], colour[1], colour[2]) / 255.0f;
    }
    case ImageMode::kCost: break;  // not a per-hit value: cost_image.h draws it
  }
  return Vec3f::Zero();
}

}  // namespace

namespace {

// values as count copies of value. Buffers at least twice too big are given back: a window
// that was once made huge would otherwise hold that much memory for as long as it runs.
template <typename T>
void assign_fitted(std::vector<T>& values, std::size_t count, const T& value) {
  if (values.capacity() / 2 > count) std::vector<T>().swap(values);
  values.assign(count, value);
}

}  // namespace

void Frame::resize(int new_width, int new_height, bool with_cost) {
  width = new_width;
  height = new_height;
  const std::size_t count = std::size_t(width) * height;
  assign_fitted(diffuse, count, Vec3f(Vec3f::Zero()));
  assign_fitted(depth, count, 0.0f);
  assign_fitted(normal, count, Vec3f(Vec3f::Zero()));
  assign_fitted(hit, count, std::uint8_t{0});
  assign_fitted(shape, count, std::int32_t{-1});
  assign_fitted(shape_group, count, std::int32_t{-1});
  assign_fitted(cost, with_cost ? count : 0, RayCost{});
  cost_counted = false;
}

void Frame::prepare_for_pass(int new_width, int new_height, bool with_cost) {
  const std::size_t count = std::size_t(new_width) * new_height;
  const bool sized = width == new_width && height == new_height && diffuse.size() == count && depth.size() == count &&
                     normal.size() == count && hit.size() == count && shape.size() == count &&
                     shape_group.size() == count;
  if (!sized) {
    resize(new_width, new_height, with_cost);
    return;
  }
  if (!with_cost)
    std::vector<RayCost>().swap(cost);
  else if (cost.size() != count)
    assign_fitted(cost, count, RayCost{});
  cost_counted = false;
}

std::vector<std::uint8_t> to_rgb8(const Frame& frame, ImageMode mode, const DepthRange& requested_range) {
  std::vector<std::uint8_t> rgb(std::size_t(frame.width) * frame.height * 3, 0);
  const DepthRange depth_range = mode == ImageMode::kDepth && requested_range.automatic
                                     ? depth_range_in_use(requested_range, hit_depth_span(frame))
                                     : requested_range;
  for (int y = 0; y < frame.height; ++y) {
    const int row_from_top = frame.height - 1 - y;
    for (int x = 0; x < frame.width; ++x) {
      const std::size_t i = frame.index(x, y);
      if (!frame.hit[i]) continue;
      const Vec3f value = display_value(frame, i, mode, depth_range);
      std::uint8_t* out = &rgb[(std::size_t(row_from_top) * frame.width + x) * 3];
      for (int c = 0; c < 3; ++c) out[c] = to_byte(value[c]);
    }
  }
  return rgb;
}

}  // namespace raycast
