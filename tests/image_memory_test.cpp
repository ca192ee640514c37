// The check that refuses an image whose buffers would not fit in memory, against numbers worked
// out by hand.
#include <catch2/catch.hpp>

#include "core/image_memory.h"

using namespace raycast;

TEST_CASE("Image memory: 48 bytes a pixel, refused above what is available, with the estimate", "[image_size]") {
  CHECK(image_bytes(ImageSize{400, 300}) == 400ull * 300 * 48);
  CHECK(image_bytes(ImageSize{16384, 16384}) == 16384ull * 16384 * 48);  // 12.9 GB: no int overflow
  CHECK_FALSE(image_too_big(ImageSize{400, 300}, 400ull * 300 * 48));   // exactly enough
  const std::optional<std::string> refused = image_too_big(ImageSize{16384, 16384}, 8'000'000'000ull);
  REQUIRE(refused);
  CHECK(*refused ==
        "a 16384x16384 image needs about 12.9 GB for its buffers (48 bytes a pixel), more than the 8.0 GB this machine "
        "has available");
}

TEST_CASE("Image memory: the machine's available memory is read and plausible", "[image_size]") {
  const std::optional<std::uint64_t> available = available_memory_bytes();
  REQUIRE(available);  // Linux always has MemAvailable
  CHECK(*available > 16ull << 20);
}
