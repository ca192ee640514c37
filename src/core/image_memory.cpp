#include "core/image_memory.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace raycast {

std::uint64_t image_bytes(ImageSize size) {
  return std::uint64_t(size.width) * std::uint64_t(size.height) * kImageBytesPerPixel;
}

std::optional<std::uint64_t> available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line)) {
    std::istringstream words(line);
    std::string key;
    std::uint64_t kibibytes = 0;
    if (words >> key >> kibibytes && key == "MemAvailable:") return kibibytes * 1024;
  }
  return std::nullopt;
}

std::optional<std::string> image_too_big(ImageSize size, std::uint64_t available) {
  const std::uint64_t needed = image_bytes(size);
  if (needed <= available) return std::nullopt;
  char text[200];
  std::snprintf(text, sizeof text,
                "a %dx%d image needs about %.1f GB for its buffers (%d bytes a pixel), more than the %.1f GB this "
                "machine has available",
                size.width, size.height, double(needed) / 1e9, int(kImageBytesPerPixel), double(available) / 1e9);
  return std::string(text);
}

}  // namespace raycast
