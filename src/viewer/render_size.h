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

}  // namespace raycast
