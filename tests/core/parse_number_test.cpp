// The command lines' number and size readers: the whole word must be the number.
#include <catch2/catch.hpp>

#include "core/image_size.h"
#include "core/parse_number.h"

using namespace raycast;

TEST_CASE("parse_whole_number: base-10 digits within the range, and nothing else", "[core][parse_number]") {
  CHECK(parse_whole_number("42", 1, 100) == 42LL);
  CHECK(parse_whole_number("-7", -10, 10) == -7LL);
  CHECK(parse_whole_number("+7", 1, 10) == 7LL);
  CHECK(parse_whole_number("0", 0, 0) == 0LL);
  CHECK(parse_whole_number("9223372036854775807", 0, 9223372036854775807LL) == 9223372036854775807LL);
  for (const char* bad : {"", "+", "-", "+-7", "++7", " 7", "7 ", "7x", "0x10", "1e3", "2.0", "seven"}) {
    INFO("'" << bad << "'");
    CHECK_FALSE(parse_whole_number(bad, -1000, 1000));
  }
  CHECK_FALSE(parse_whole_number("101", 1, 100));
  CHECK_FALSE(parse_whole_number("0", 1, 100));
  CHECK_FALSE(parse_whole_number("9223372036854775808", 0, 9223372036854775807LL));  // beyond long long
}

TEST_CASE("parse_finite_number: a decimal number, not infinity or trailing text", "[core][parse_number]") {
  CHECK(parse_finite_number("5") == 5.0);
  CHECK(parse_finite_number("-0.25") == -0.25);
  CHECK(parse_finite_number("+1.5") == 1.5);
  CHECK(parse_finite_number("1e3") == 1000.0);
  CHECK(parse_finite_number(".5") == 0.5);
  for (const char* bad : {"", "+", "+-1", " 1", "1 ", "1,5", "1.5.2", "inf", "-inf", "nan", "1e999", "0x1p3", "five"}) {
    INFO("'" << bad << "'");
    CHECK_FALSE(parse_finite_number(bad));
  }
}

TEST_CASE("parse_image_size: WxH with both sides from 1 to kMaxImageSide", "[core][parse_number]") {
  const ImageSizeText good = parse_image_size("400x300");
  REQUIRE(good.size);
  CHECK((good.size->width == 400 && good.size->height == 300));
  CHECK(parse_image_size("16384x1").size);
  const ImageSizeText no_x = parse_image_size("400");
  CHECK((!no_x.size && !no_x.has_x));
  const ImageSizeText too_wide = parse_image_size("16385x300");
  CHECK((!too_wide.size && too_wide.has_x && too_wide.bad_side == "16385"));
  const ImageSizeText no_height = parse_image_size("400x");
  CHECK((!no_height.size && no_height.has_x && no_height.bad_side.empty()));
  CHECK(parse_image_size("400x0").bad_side == "0");
  CHECK(parse_image_size("ax0").bad_side == "a");  // the first bad side is named
}
