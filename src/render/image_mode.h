// The images the ray caster produces: four from every pass (to_rgb8 in frame.h maps each to
// 8-bit colour), and the cost image from a pass that measures its rays (render/cost_image.h).
#pragma once

#include <array>
#include <cmath>
#include <string>

namespace raycast {

// In the order of kViewModes: the window's m steps through the enum's values.
enum class ImageMode { kDiffuse, kDepth, kNormal, kCost, kId };

// The images of every pass, written by --write; 1 2 3 show the first three, 5 the shape ids.
constexpr std::array<ImageMode, 4> kImageModes = {ImageMode::kDiffuse, ImageMode::kDepth, ImageMode::kNormal,
                                                  ImageMode::kId};
// Every mode the window shows, in the order 1 2 3 4 5 and m step through.
constexpr std::array<ImageMode, 5> kViewModes = {ImageMode::kDiffuse, ImageMode::kDepth, ImageMode::kNormal,
                                                 ImageMode::kCost, ImageMode::kId};

inline std::string image_mode_name(ImageMode mode) {
  switch (mode) {
    case ImageMode::kDiffuse: return "diffuse";
    case ImageMode::kDepth: return "depth";
    case ImageMode::kNormal: return "normal";
    case ImageMode::kCost: return "cost";
    case ImageMode::kId: return "id";
  }
  return "unknown";
}

// The distances that map to black and white in the depth image.
struct DepthRange {
  double near_t = 5.0;  // t shown black
  double far_t = 9.0;   // t shown white
  // --depth-range auto: each frame's own nearest and farthest hit instead (depth_range_in_use
  // in frame.h); near_t and far_t are then what a frame that hits nothing keeps.
  bool automatic = false;

  // (t - near) / (far - near), not clamped. Two finite ends can lie more than the largest double
  // apart (-1e308 and 1e308), and then far - near is infinite and every grey 0; halving every
  // term first keeps them finite. Halving is exact, so this is the plain formula's very value
  // wherever that does not overflow; it is used only where it does, since halving a tiny
  // subnormal range (0 to 5e-324) would round it to nothing.
  double grey(double t) const {
    const double span = far_t - near_t;
    if (std::isfinite(span)) return (t - near_t) / span;
    return (0.5 * t - 0.5 * near_t) / (0.5 * far_t - 0.5 * near_t);
  }
};

}  // namespace raycast
