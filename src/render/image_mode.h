// The three images the ray caster produces (to_rgb8 in frame.h maps each to 8-bit colour).
#pragma once

#include <array>
#include <string>

namespace raycast {

enum class ImageMode { kDiffuse, kDepth, kNormal };

constexpr std::array<ImageMode, 3> kImageModes = {ImageMode::kDiffuse, ImageMode::kDepth, ImageMode::kNormal};

inline std::string image_mode_name(ImageMode mode) {
  switch (mode) {
    case ImageMode::kDiffuse: return "diffuse";
    case ImageMode::kDepth: return "depth";
    case ImageMode::kNormal: return "normal";
  }
  return "unknown";
}

// The distances that map to black and white in the depth image.
struct DepthRange {
  double near_t = 5.0;  // t shown black
  double far_t = 9.0;   // t shown white
};

}  // namespace raycast
