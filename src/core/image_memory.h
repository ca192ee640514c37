// Whether an image's buffers fit in the memory this process may take, asked before any is
// allocated: a 16384 x 16384 frame needs gigabytes, and running out halfway through a render
// would cost the user the render and possibly the machine's other work.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/image_size.h"
#include "core/memory_available.h"

namespace raycast {

// The peak memory of each way of making an image, per pixel: the largest resident set
// (/usr/bin/time -v) at 4096 x 4096 minus that at 16 x 16 (the program and its libraries),
// divided by the pixels, on Debian 12 with Mesa 22.3, and rounded up by about a tenth.
// --write: 85.8: the frame (37), the cost pass's (49), the files' copies.
constexpr std::uint64_t kWriteBytesPerPixel = 95;
// --headless: 119.2 with OSMesa: --write's files, then the window's controller with its render
// job's frames, the GL frames and the window images.
constexpr std::uint64_t kHeadlessBytesPerPixel = 132;
// The window (under Xvfb, llvmpipe): 155 while `p` wrote the cost image's files when a frame held
// 29 bytes a pixel (the render job's two frames, the copy p writes, the files' bytes, the texture
// and the window's back buffer); the shape indices of the id image add 8 to each of the three
// frames: 179, not measured again.
constexpr std::uint64_t kWindowBytesPerPixel = 197;
constexpr std::uint64_t kTimeBytesPerPixel = 41;  // --time: 36.8; one frame, passes one after another
constexpr std::uint64_t kFlyBytesPerPixel = 82;   // --fly: 73.8; the render job's working and shown frames

std::uint64_t image_bytes(ImageSize size, std::uint64_t bytes_per_pixel);

// Nothing when an image of this size fits in what is available; else why not, with the estimate.
std::optional<std::string> image_too_big(ImageSize size, std::uint64_t bytes_per_pixel,
                                         const MemoryAvailable& available);

}  // namespace raycast
