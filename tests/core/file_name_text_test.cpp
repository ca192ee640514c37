// File names in JSON: every byte recoverable. The truths are hand-written escapes, and a decoder
// written here from the documented rule ("\\" is a backslash, "\xNN" the byte NN), not the code's.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "core/file_name_text.h"

using raycast::file_name_text;

namespace {

// The rule of src/app/README.md's render.json section, read backwards.
std::string decoded(const std::string& text) {
  std::string bytes;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\') {
      bytes += text[i];
    } else if (text.at(i + 1) == '\\') {
      bytes += '\\';
      ++i;
    } else {
      REQUIRE(text.at(i + 1) == 'x');
      bytes += char(std::stoi(text.substr(i + 2, 2), nullptr, 16));
      i += 3;
    }
  }
  return bytes;
}

// Whether JSON takes the text as a string without replacing anything (strict UTF-8).
bool is_valid_utf8(const std::string& text) {
  try {
    nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::strict);
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

}  // namespace

TEST_CASE("File name text: UTF-8 names stay as they are, bad bytes become hex escapes, backslashes double",
          "[json][file_name]") {
  CHECK(file_name_text("scenes/testscene.scn") == "scenes/testscene.scn");
  CHECK(file_name_text("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x90\x87.scn") ==
        "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x90\x87.scn");
  CHECK(file_name_text("bad\xff.scn") == "bad\\xff.scn");
  CHECK(file_name_text("a\\b") == "a\\\\b");
  CHECK(file_name_text("\\x41") == "\\\\x41");  // a name that looks like an escape is not one
  // Not well-formed UTF-8, byte by byte: a lone continuation byte, an overlong '/' (c0 af), a
  // surrogate (ed a0 80), a code point past U+10FFFF (f4 90 80 80), a sequence cut short (e2 82).
  CHECK(file_name_text("\x80") == "\\x80");
  CHECK(file_name_text("\xc0\xaf") == "\\xc0\\xaf");
  CHECK(file_name_text("\xed\xa0\x80") == "\\xed\\xa0\\x80");
  CHECK(file_name_text("\xf4\x90\x80\x80") == "\\xf4\\x90\\x80\\x80");
  CHECK(file_name_text("x\xe2\x82") == "x\\xe2\\x82");
  // The largest code point and the last before the surrogates are fine.
  CHECK(file_name_text("\xf4\x8f\xbf\xbf\xed\x9f\xbf") == "\xf4\x8f\xbf\xbf\xed\x9f\xbf");
}

TEST_CASE("File name text: every name of up to two bytes, and random ones, decode back and are UTF-8",
          "[json][file_name]") {
  for (int a = 0; a < 256; ++a) {
    for (int b = -1; b < 256; ++b) {
      std::string name(1, char(a));
      if (b >= 0) name += char(b);
      const std::string text = file_name_text(name);
      INFO(a << " " << b);
      REQUIRE(decoded(text) == name);
      REQUIRE(is_valid_utf8(text));
    }
  }
  std::mt19937 random(20250318);
  for (int i = 0; i < 2000; ++i) {
    std::string name(random() % 24, '\0');
    for (char& c : name) c = char(random() & 0xff);
    const std::string text = file_name_text(name);
    REQUIRE(decoded(text) == name);
    REQUIRE(is_valid_utf8(text));
  }
}
