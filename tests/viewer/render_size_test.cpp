// fitted_render_size where viewer_test.cpp's cases do not go: both limits at once, windows tall
// and degenerate, the note's units either side of a gigabyte, and for a spread of windows and
// budgets that the fitted buffers always fit, with the window's aspect, as large as they can be.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include "viewer/render_size.h"

using namespace raycast;

namespace {

constexpr std::uint64_t kNoLimit = std::numeric_limits<std::uint64_t>::max();

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

TEST_CASE("Render size: with both limits the stricter one decides, and the note names it", "[viewer][render_size]") {
  // The texture limit alone would allow 16384 x 8192; 8e8 bytes at 100 a pixel allow 8e6
  // pixels, a tenth of each side.
  const RenderSize memory = fitted_render_size(ImageSize{40000, 20000}, 16384, 800'000'000, 100);
  CHECK((memory.size.width == 4000 && memory.size.height == 2000));
  CHECK(memory.note == "rendering at 4000x2000, not 40000x20000: 800.0 MB of memory left (100 bytes a pixel)");
  // Memory for 2e8 pixels is more than the texture limit's 16384 x 8192 = 1.3e8 needs.
  const RenderSize texture = fitted_render_size(ImageSize{40000, 20000}, 16384, 20'000'000'000, 100);
  CHECK((texture.size.width == 16384 && texture.size.height == 8192));
  CHECK(texture.note == "rendering at 16384x8192, not 40000x20000: the GL texture limit is 16384");
}

TEST_CASE("Render size: the texture limit bounds the longer side, for a tall window too", "[viewer][render_size]") {
  const RenderSize tall = fitted_render_size(ImageSize{1000, 40000}, 16384, kNoLimit, 100);
  CHECK(tall.size.height == 16384);
  CHECK(tall.size.width == 409);  // 1000 * 16384 / 40000 = 409.6
  // 32767 * (8192 / 32767.0) is a hair under 8192 in doubles: still 8192 pixels, not 8191.
  const RenderSize odd = fitted_render_size(ImageSize{32767, 16000}, 8192, kNoLimit, 100);
  CHECK(odd.size.width == 8192);
  CHECK(odd.size.height == 4000);  // 16000 * 8192 / 32767 = 4000.1
  CHECK(odd.note == "rendering at 8192x4000, not 32767x16000: the GL texture limit is 8192");
  // At the limit exactly, nothing changes.
  const RenderSize square = fitted_render_size(ImageSize{8192, 8192}, 8192, kNoLimit, 100);
  CHECK((square.size.width == 8192 && square.size.height == 8192));
  CHECK(square.note.empty());
}

TEST_CASE("Render size: a window with no pixels (minimised) renders one pixel, and says nothing",
          "[viewer][render_size]") {
  const RenderSize none = fitted_render_size(ImageSize{0, 0}, 16384, kNoLimit, 100);
  CHECK((none.size.width == 1 && none.size.height == 1));
  CHECK(none.note.empty());
  const RenderSize line = fitted_render_size(ImageSize{300, 0}, 16384, kNoLimit, 100);
  CHECK((line.size.width == 300 && line.size.height == 1));
}

TEST_CASE("Render size: the note gives gigabytes from 1e9 bytes up, megabytes below", "[viewer][render_size]") {
  const ImageSize huge{100000, 100000};  // 1e12 bytes at 100 a pixel: far over either budget
  CHECK(ends_with(fitted_render_size(huge, 0, 1'000'000'000, 100).note, ": 1.0 GB of memory left (100 bytes a pixel)"));
  CHECK(
      ends_with(fitted_render_size(huge, 0, 999'999'999, 100).note, ": 1000.0 MB of memory left (100 bytes a pixel)"));
  CHECK(ends_with(fitted_render_size(huge, 0, 40'000'000, 24).note, ": 40.0 MB of memory left (24 bytes a pixel)"));
}

TEST_CASE("Render size: fitted to memory, the buffers fit, keep the window's aspect and are nearly as large as allowed",
          "[viewer][render_size]") {
  for (const ImageSize window : {ImageSize{333, 77}, ImageSize{1000, 500}, ImageSize{1919, 1080}, ImageSize{77, 900}})
    for (const std::uint64_t budget : {std::uint64_t(1000), std::uint64_t(123'457), std::uint64_t(2'000'003)})
      for (const std::uint64_t per_pixel : {std::uint64_t(1), std::uint64_t(7), std::uint64_t(40)}) {
        const double window_pixels = double(window.width) * window.height;
        if (window_pixels * double(per_pixel) <= double(budget)) continue;  // fits as it is: viewer_test's case
        INFO(window.width << "x" << window.height << ", " << budget << " bytes at " << per_pixel << " a pixel");
        const ImageSize size = fitted_render_size(window, 0, budget, per_pixel).size;
        REQUIRE(size.width >= 1);
        REQUIRE(size.height >= 1);
        const double scale = std::sqrt(double(budget) / double(per_pixel) / window_pixels);
        if (window.width * scale >= 2 && window.height * scale >= 2) {  // not clamped to one pixel a side
          CHECK(std::uint64_t(size.width) * std::uint64_t(size.height) * per_pixel <= budget);
          // Each side the window's times the one allowed scale (the aspect kept), within the pixel
          // or two of rounding.
          CHECK(size.width >= std::floor(window.width * scale) - 2);
          CHECK(size.width <= std::ceil(window.width * scale));
          CHECK(size.height >= std::floor(window.height * scale) - 2);
          CHECK(size.height <= std::ceil(window.height * scale));
        }
      }
}

TEST_CASE("Render size: a window pixel shows the image pixel under its centre, at any stretch",
          "[viewer][render_size][inspect]") {
  // --scale 3: window pixels 3x .. 3x + 2 show image pixel x, each way.
  for (int x = 0; x < 12; ++x) {
    const ImagePixel pixel = image_pixel_under(x, 11 - x, ImageSize{12, 12}, ImageSize{4, 4});
    CHECK(pixel.x == x / 3);
    CHECK(pixel.y == (11 - x) / 3);
  }
  // A 30-pixel image over 100 window pixels: pixel x's centre x + 0.5 lies over image pixel
  // floor((x + 0.5) * 30 / 100); the edges stay inside the image.
  CHECK(image_pixel_under(0, 0, ImageSize{100, 10}, ImageSize{30, 10}).x == 0);
  CHECK(image_pixel_under(49, 0, ImageSize{100, 10}, ImageSize{30, 10}).x == 14);  // 49.5 * 0.3 = 14.85
  CHECK(image_pixel_under(50, 0, ImageSize{100, 10}, ImageSize{30, 10}).x == 15);  // 50.5 * 0.3 = 15.15
  CHECK(image_pixel_under(99, 9, ImageSize{100, 10}, ImageSize{30, 10}).x == 29);
  CHECK(image_pixel_under(99, 9, ImageSize{100, 10}, ImageSize{30, 10}).y == 9);
  // At the image's own size, each window pixel is its own.
  CHECK(image_pixel_under(17, 5, ImageSize{64, 48}, ImageSize{64, 48}).x == 17);
  CHECK(image_pixel_under(17, 5, ImageSize{64, 48}, ImageSize{64, 48}).y == 5);
}
