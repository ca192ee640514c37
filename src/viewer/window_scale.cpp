#include "viewer/window_scale.h"

#include <algorithm>

namespace raycast {

int window_scale(ImageSize image, ImageSize screen) {
  const int width = std::max(1, image.width), height = std::max(1, image.height);
  int scale = std::clamp((kComfortableWindowWidth + width - 1) / width, 1, kMaxWindowScale);
  const auto fits = [&](int s) {
    return (screen.width <= 0 || s * width <= kScreenShare * screen.width) &&
           (screen.height <= 0 || s * height <= kScreenShare * screen.height);
  };
  while (scale > 1 && !fits(scale)) --scale;
  return scale;
}

}  // namespace raycast
