// turbo(position): the nearest of the table's 256 entries, clamped to [0, 1]. The end points and
// the middle are Google's polynomial worked out by hand; the table itself is checked entry by
// entry in cost_image_test.cpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "render/colour_map.h"

using namespace raycast;

namespace {

// Rec. 709 luma of an 8-bit colour, 0 to 255: how bright it looks.
double luma(const Rgb8& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

}  // namespace

TEST_CASE("Colour map: position 0 is the polynomial's constant terms, 1 its coefficients' sums",
          "[render][colour_map]") {
  // At 0: 255 * (0.13572138, 0.09140261, 0.10667330) = (34.61, 23.31, 27.20).
  CHECK(turbo(0.0) == Rgb8{35, 23, 27});
  // At 1 the sums of the coefficients: red 0.565859, green 0.050389, blue -0.025521 (clamped to 0),
  // times 255: (144.29, 12.85, -6.51).
  CHECK(turbo(1.0) == Rgb8{144, 13, 0});
}

TEST_CASE("Colour map: the middle, 0.5, is entry 128 (127.5 rounds up), the polynomial at 128 / 255",
          "[render][colour_map]") {
  // 255 * (0.59462, 0.98070, 0.31010) = (151.63, 250.08, 79.08).
  CHECK(turbo(0.5) == Rgb8{152, 250, 79});
  CHECK(turbo(0.5) == kTurbo[128]);
}

TEST_CASE("Colour map: a position takes the nearest entry, on either side of the half-way point",
          "[render][colour_map]") {
  for (int i = 0; i < kColourMapSize; ++i) {
    INFO("entry " << i);
    CHECK(turbo(i / 255.0) == kTurbo[std::size_t(i)]);
    if (i > 0) CHECK(turbo((i - 0.4) / 255.0) == kTurbo[std::size_t(i)]);
    if (i < kColourMapSize - 1) CHECK(turbo((i + 0.4) / 255.0) == kTurbo[std::size_t(i)]);
    if (i < kColourMapSize - 1) CHECK(turbo((i + 0.6) / 255.0) == kTurbo[std::size_t(i + 1)]);
  }
}

TEST_CASE("Colour map: positions outside [0, 1], infinities and NaN are clamped to an end", "[render][colour_map]") {
  const double infinity = std::numeric_limits<double>::infinity();
  CHECK(turbo(-0.001) == kTurbo[0]);
  CHECK(turbo(-infinity) == kTurbo[0]);
  CHECK(turbo(1.001) == kTurbo[255]);
  CHECK(turbo(infinity) == kTurbo[255]);
  CHECK(turbo(1e300) == kTurbo[255]);
  CHECK(turbo(std::nan("")) == kTurbo[0]);  // no value at all shows as the low end, not as garbage
}

TEST_CASE("Colour map: dark at both ends, brightest near the middle", "[render][colour_map]") {
  const double low = luma(turbo(0)), quarter = luma(turbo(0.25)), middle = luma(turbo(0.5));
  const double three_quarters = luma(turbo(0.75)), high = luma(turbo(1));
  CHECK(low < 0.2 * 255);
  CHECK(high < 0.2 * 255);
  CHECK(middle > 0.8 * 255);
  CHECK(low < quarter);
  CHECK(quarter < middle);
  CHECK(middle > three_quarters);
  CHECK(three_quarters > high);
  // Blue rules the lower quarter and red the upper: cold means cheap, hot dear.
  CHECK(turbo(0.15)[2] > turbo(0.15)[0]);
  CHECK(turbo(0.85)[0] > turbo(0.85)[2]);
}
