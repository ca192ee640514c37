#include "viewer/render_size.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace raycast {

RenderSize fitted_render_size(ImageSize window, int max_texture_side, std::uint64_t budget_bytes,
                              std::uint64_t bytes_per_pixel) {
  const double width = std::max(1, window.width), height = std::max(1, window.height);
  // One scale for both sides keeps the aspect; each limit gives the largest scale it allows.
  double scale = 1;
  const bool texture_limited = max_texture_side > 0 && std::max(width, height) > max_texture_side;
  if (texture_limited) scale = max_texture_side / std::max(width, height);
  const double pixels_allowed = double(budget_bytes) / double(std::max<std::uint64_t>(1, bytes_per_pixel));
  const bool memory_limited = width * height * scale * scale > pixels_allowed;
  if (memory_limited) scale = std::sqrt(pixels_allowed / (width * height));
  if (!texture_limited && !memory_limited) return RenderSize{ImageSize{int(width), int(height)}, ""};

  // 1e-6: 32767 * (8192 / 32767.0) is 8191.99999..., which is 8192 pixels.
  const auto side = [&](double full) {
    const int scaled = std::max(1, int(full * scale + 1e-6));
    return max_texture_side > 0 ? std::min(scaled, max_texture_side) : scaled;
  };
  ImageSize size{side(width), side(height)};
  // The square root may round up by a pixel: step down until the buffers do fit.
  while (memory_limited && std::uint64_t(size.width) * std::uint64_t(size.height) * bytes_per_pixel > budget_bytes &&
         (size.width > 1 || size.height > 1)) {
    size.width = std::max(1, size.width - 1);
    size.height = std::max(1, int(size.width * height / width));
  }
  char note[200];
  const bool gigabytes = budget_bytes >= 1'000'000'000;  // else megabytes: "0.0 GB" would say nothing
  if (memory_limited)
    std::snprintf(note, sizeof note, "rendering at %dx%d, not %dx%d: %.1f %s of memory left (%d bytes a pixel)",
                  size.width, size.height, int(width), int(height), double(budget_bytes) / (gigabytes ? 1e9 : 1e6),
                  gigabytes ? "GB" : "MB", int(bytes_per_pixel));
  else
    std::snprintf(note, sizeof note, "rendering at %dx%d, not %dx%d: the GL texture limit is %d", size.width,
                  size.height, int(width), int(height), max_texture_side);
  return RenderSize{size, note};
}

ImagePixel image_pixel_under(int x, int y, ImageSize window, ImageSize image) {
  // Window pixel x's centre, x + 0.5, lies at (x + 0.5) / window.width of the picture's width.
  const auto texel_of = [](int at, int window_side, int image_side) {
    const std::int64_t texel = (2 * std::int64_t(at) + 1) * image_side / (2 * std::int64_t(std::max(1, window_side)));
    return int(std::clamp<std::int64_t>(texel, 0, std::max(0, image_side - 1)));
  };
  return {texel_of(x, window.width, image.width), texel_of(y, window.height, image.height)};
}

}  // namespace raycast
