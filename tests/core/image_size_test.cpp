// parse_image_size, the one reader of "WxH": the sizes at either end of the range, what separates
// the sides, and which side a message names. (The plain cases: parse_number_test.cpp.)
#include <catch2/catch.hpp>

#include "core/image_size.h"

using namespace raycast;

namespace {

bool is_size(const ImageSizeText& parsed, int width, int height) {
  return parsed.size && parsed.has_x && parsed.bad_side.empty() && parsed.size->width == width &&
         parsed.size->height == height;
}

// Not a size, with an 'x', naming side as the bad one.
bool names_bad_side(const ImageSizeText& parsed, const std::string& side) {
  return !parsed.size && parsed.has_x && parsed.bad_side == side;
}

}  // namespace

TEST_CASE("Image size: 1 and 16384 pixels are the ends of the range on either side, 0 and 16385 are not",
          "[core][image_size]") {
  CHECK(kMaxImageSide == 16384);
  CHECK(is_size(parse_image_size("1x1"), 1, 1));
  CHECK(is_size(parse_image_size("16384x16384"), 16384, 16384));
  CHECK(is_size(parse_image_size("1x16384"), 1, 16384));
  CHECK(names_bad_side(parse_image_size("0x1"), "0"));
  CHECK(names_bad_side(parse_image_size("1x0"), "0"));
  CHECK(names_bad_side(parse_image_size("16385x1"), "16385"));
  CHECK(names_bad_side(parse_image_size("1x16385"), "16385"));
  CHECK(names_bad_side(parse_image_size("99999999999999999999x1"), "99999999999999999999"));  // beyond long long
}

TEST_CASE("Image size: only a lower-case x separates the sides, and the first x does", "[core][image_size]") {
  const ImageSizeText upper = parse_image_size("640X480");
  CHECK_FALSE(upper.size);
  CHECK_FALSE(upper.has_x);
  CHECK(upper.bad_side.empty());  // without an x nothing else is looked at
  const ImageSizeText empty = parse_image_size("");
  CHECK((!empty.size && !empty.has_x));
  CHECK(names_bad_side(parse_image_size("4x3x2"), "3x2"));  // the height is all after the first x
  CHECK(names_bad_side(parse_image_size("0x10"), "0"));     // not hexadecimal: a width of 0
}

TEST_CASE("Image size: a side is a whole number alone: a leading + is read, a sign -, a space or a point are not",
          "[core][image_size]") {
  CHECK(is_size(parse_image_size("+640x+480"), 640, 480));
  CHECK(is_size(parse_image_size("0640x0480"), 640, 480));  // leading zeros are base 10, not octal
  CHECK(names_bad_side(parse_image_size("-640x480"), "-640"));
  CHECK(names_bad_side(parse_image_size(" 640x480"), " 640"));
  CHECK(names_bad_side(parse_image_size("640 x480"), "640 "));
  CHECK(names_bad_side(parse_image_size("640x480 "), "480 "));
  CHECK(names_bad_side(parse_image_size("640.0x480"), "640.0"));
  CHECK(names_bad_side(parse_image_size("640x4e2"), "4e2"));
}

TEST_CASE("Image size: an empty side is the bad one, the width before the height", "[core][image_size]") {
  CHECK(names_bad_side(parse_image_size("x480"), ""));
  CHECK(names_bad_side(parse_image_size("x"), ""));
  CHECK(names_bad_side(parse_image_size("x0"), ""));  // both bad: the width is named
  CHECK(names_bad_side(parse_image_size("abcx"), "abc"));
  CHECK(names_bad_side(parse_image_size("640x"), ""));
}
