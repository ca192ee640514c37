// The window's scale: the least integer that makes a scene about 800 pixels wide, as long as
// the window fits on the screen.
#include <catch2/catch.hpp>

#include "viewer/window_scale.h"

using namespace raycast;

TEST_CASE("Window scale: a 400x300 scene opens at 800x600 on a 1920x1080 screen", "[viewer][scale]") {
  CHECK(window_scale(ImageSize{400, 300}, ImageSize{1920, 1080}) == 2);
  CHECK(window_scale(ImageSize{401, 300}, ImageSize{1920, 1080}) == 2);  // 802 wide: at least 800
  CHECK(window_scale(ImageSize{399, 300}, ImageSize{1920, 1080}) == 3);  // 798 is not
  CHECK(window_scale(ImageSize{64, 48}, ImageSize{1920, 1080}) == 13);   // 832x624
  CHECK(window_scale(ImageSize{800, 600}, ImageSize{1920, 1080}) == 1);
  CHECK(window_scale(ImageSize{1024, 768}, ImageSize{1920, 1080}) == 1);
}

TEST_CASE("Window scale: never larger than nine tenths of the screen, and never below 1", "[viewer][scale]") {
  CHECK(window_scale(ImageSize{400, 300}, ImageSize{1024, 768}) == 2);    // 800x600 fits in 921x691
  CHECK(window_scale(ImageSize{200, 1000}, ImageSize{1920, 1080}) == 1);  // 4x would be 4000 tall
  CHECK(window_scale(ImageSize{300, 300}, ImageSize{1920, 1080}) == 3);   // 900x900 fits in 972 tall
  CHECK(window_scale(ImageSize{300, 400}, ImageSize{1920, 1080}) == 2);   // 3x would be 1200 tall
  CHECK(window_scale(ImageSize{4000, 3000}, ImageSize{1920, 1080}) == 1);
}

TEST_CASE("Window scale: with the screen not known, only the width counts, up to 16", "[viewer][scale]") {
  CHECK(window_scale(ImageSize{400, 300}, ImageSize{0, 0}) == 2);
  CHECK(window_scale(ImageSize{1, 1}, ImageSize{0, 0}) == kMaxWindowScale);
  CHECK(window_scale(ImageSize{0, 0}, ImageSize{0, 0}) == kMaxWindowScale);  // a degenerate size is taken as 1x1
}
