#include "core/image_memory.h"

#include <cstdio>

namespace raycast {

std::uint64_t image_bytes(ImageSize size, std::uint64_t bytes_per_pixel) {
  return std::uint64_t(size.width) * std::uint64_t(size.height) * bytes_per_pixel;
}

std::optional<std::string> image_too_big(ImageSize size, std::uint64_t bytes_per_pixel,
                                         const MemoryAvailable& available) {
  const std::uint64_t needed = image_bytes(size, bytes_per_pixel);
  if (needed <= available.bytes) return std::nullopt;
  char text[300];
  std::snprintf(text, sizeof text,
                "a %dx%d image needs about %.1f GB for its buffers (%d bytes a pixel), more than the %.1f GB "
                "available (%s)",
                size.width, size.height, double(needed) / 1e9, int(bytes_per_pixel), double(available.bytes) / 1e9,
                available.source.c_str());
  return std::string(text);
}

}  // namespace raycast
