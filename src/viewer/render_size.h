// The size the window renders at: its own, unless that would not fit in the memory the
// process may take or in a GL texture. Then the largest size that fits, with the window's
// aspect, which the display stretches over the window: a resize to 20000 x 20000 once climbed
// until the kernel killed the process, and at 32767 x 32767 Mesa's llvmpipe crashed.
#pragma once

#include <cstdint>
#include <string>

#include "core/image_size.h"

namespace raycast {

struct RenderSize {
  ImageSize size;    // what to render, pixels
  std::string note;  // why it is smaller than the window, for the overlay; empty when it is not
};

// window: the window's size; max_texture_side: GL_MAX_TEXTURE_SIZE (0: not known, no limit);
// budget_bytes: what the render's buffers may take, at bytes_per_pixel.
RenderSize fitted_render_size(ImageSize window, int max_texture_side, std::uint64_t budget_bytes,
                              std::uint64_t bytes_per_pixel);

// The pixel of an image stretched over a window (by --scale, or a render smaller than the
// window) that shows at window pixel (x, y), both counted from the top left: the texel the
// display's nearest sampling reads at that pixel's centre. (x, y) must lie inside the window.
struct ImagePixel {
  int x = 0, y = 0;
};
ImagePixel image_pixel_under(int x, int y, ImageSize window, ImageSize image);

}  // namespace raycast
