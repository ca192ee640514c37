// Whether an image's buffers fit in the memory this machine has free, asked before any is
// allocated: a 16384 x 16384 frame needs about 13 GB, and running out halfway through a render
// would cost the user the render and possibly the machine's other work.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/image_size.h"

namespace raycast {

// What the program holds per pixel at most, rounded up: the frame's diffuse, depth, normal and
// hit (29 bytes), and what writing or showing one image adds (an 8-bit copy, a float copy).
constexpr std::uint64_t kImageBytesPerPixel = 48;

std::uint64_t image_bytes(ImageSize size);

// The kernel's estimate of the memory available to a new allocation (MemAvailable in
// /proc/meminfo), or nothing where it cannot be read.
std::optional<std::uint64_t> available_memory_bytes();

// Nothing when an image of this size fits in available bytes; else why not, with the estimate.
std::optional<std::string> image_too_big(ImageSize size, std::uint64_t available);

}  // namespace raycast
