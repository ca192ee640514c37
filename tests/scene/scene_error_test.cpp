// A SceneError's list of errors and how it is printed: the first kPrintedMessages, then a count.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "scene/scene_error.h"

using raycast::SceneError;

namespace {

std::vector<std::string> numbered_errors(std::size_t count) {
  std::vector<std::string> errors;
  for (std::size_t i = 1; i <= count; ++i) errors.push_back("s.scn:" + std::to_string(i) + ": sphere: bad");
  return errors;
}

}  // namespace

TEST_CASE("Scene error: one message is a list of one, and what() is the first of a list", "[scene][scene_error]") {
  const SceneError one("s.scn:3: sphere: bad");
  CHECK(std::string(one.what()) == "s.scn:3: sphere: bad");
  CHECK(one.listed() == std::vector<std::string>{"s.scn:3: sphere: bad"});
  CHECK(one.count() == 1);
  const SceneError three(numbered_errors(3), 3);
  CHECK(std::string(three.what()) == "s.scn:1: sphere: bad");
  CHECK(raycast::error_lines(three, "raycast: ") ==
        "raycast: s.scn:1: sphere: bad\nraycast: s.scn:2: sphere: bad\nraycast: s.scn:3: sphere: bad\n");
}

TEST_CASE("Scene error: past 20 errors the rest are one line counting them", "[scene][scene_error]") {
  const SceneError many(numbered_errors(25), 40);  // 25 given, 40 in the file
  CHECK(many.listed().size() == 20);
  CHECK(many.count() == 40);
  const std::string lines = raycast::error_lines(many, "raycast: ");
  CHECK(std::count(lines.begin(), lines.end(), '\n') == 21);
  CHECK_THAT(lines, Catch::EndsWith("raycast: s.scn:20: sphere: bad\nraycast: ... and 20 more errors\n"));
  CHECK_THAT(raycast::error_lines(SceneError(numbered_errors(20), 21), "x: "),
             Catch::EndsWith("x: ... and 1 more error\n"));
  // The warnings are capped alike, in their own word.
  CHECK(raycast::capped_lines({"a", "b"}, 3, "warning: ", "warning") ==
        "warning: a\nwarning: b\nwarning: ... and 1 more warning\n");
}
