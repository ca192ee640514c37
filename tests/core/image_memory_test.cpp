// The check that refuses an image whose buffers would not fit in memory, against numbers worked
// out by hand.
#include <catch2/catch.hpp>

#include "core/image_memory.h"

using namespace raycast;

TEST_CASE("Image memory: a path's bytes a pixel, refused above what is available, with the estimate and its source",
          "[image_size][memory]") {
  CHECK(image_bytes(ImageSize{400, 300}, 80) == 400ull * 300 * 80);
  CHECK(image_bytes(ImageSize{16384, 16384}, 80) == 16384ull * 16384 * 80);  // 21.5 GB: no int overflow
  CHECK_FALSE(image_too_big(ImageSize{400, 300}, 80, MemoryAvailable{400ull * 300 * 80, "x"}));  // exactly enough
  const std::optional<std::string> refused = image_too_big(
      ImageSize{6000, 6000}, 80, MemoryAvailable{1'000'000'000ull, "cgroup v2 /box's limit minus its usage"});
  REQUIRE(refused);
  CHECK(*refused ==
        "a 6000x6000 image needs about 2.9 GB for its buffers (80 bytes a pixel), more than the 1.0 GB available "
        "(cgroup v2 /box's limit minus its usage)");
}

TEST_CASE("Image memory: each way of making an image counts at least the frame it renders into",
          "[image_size][memory]") {
  // A frame holds 37 bytes a pixel (diffuse, depth, normal, hit, shape, shape group); --write and the window keep two.
  for (const std::uint64_t bytes :
       {kTimeBytesPerPixel, kFlyBytesPerPixel, kWriteBytesPerPixel, kHeadlessBytesPerPixel, kWindowBytesPerPixel})
    CHECK(bytes >= 37);
  CHECK(kHeadlessBytesPerPixel >= kWriteBytesPerPixel);  // --headless writes all that --write writes, and more
}
