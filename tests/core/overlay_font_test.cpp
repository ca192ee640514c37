// The overlay font as layout measures it: what it draws for any text, and how wide.
#include <catch2/catch.hpp>

#include "core/overlay_font.h"

using namespace raycast;

TEST_CASE("Overlay font: ASCII only, an ellipsis as three dots, micro as u, any other character as one ?",
          "[overlay]") {
  CHECK(overlay_printable("rendering\xe2\x80\xa6") == "rendering...");
  CHECK(overlay_printable("caf\xc3\xa9 \xe2\x80\x94 x") == "caf? ? x");  // two- and three-byte characters
  CHECK(overlay_printable("a\tb\x01") == "a b?");
  CHECK(overlay_printable("\xe2\x80") == "?");  // a character cut short
  CHECK(overlay_printable("2.1 \xc2\xb5s") == "2.1 us");
  CHECK(overlay_printable("plain [4]") == "plain [4]");
}

TEST_CASE("Overlay font: a text's width is the sum of its characters', and proportional", "[overlay]") {
  CHECK(overlay_text_width("") == 0);
  CHECK(overlay_text_width("abcabc") == 2 * overlay_text_width("abc"));
  CHECK(overlay_text_width("mmmm") > overlay_text_width("iiii"));  // why columns cannot be made of blanks
  CHECK(overlay_text_width("rendering\xe2\x80\xa6") == overlay_text_width("rendering..."));
}
