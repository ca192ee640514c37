// The warning tally on its own: the lines of one kind of oddity folded into one warning, in the
// words of its first occurrence, with the lines listed up to kListedLines.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "scene/warning_tally.h"

using namespace raycast;

TEST_CASE("Warning tally: a line added twice counts twice but is one line of the list", "[scene][warning_tally]") {
  LineTally tally;
  CHECK(tally.line_list().empty());
  tally.add(3);
  tally.add(3);
  tally.add(5);
  CHECK(tally.count == 3);
  CHECK(tally.line_count == 2);
  CHECK(tally.lines == std::vector<std::size_t>{3, 5});
  CHECK(tally.last_line == 5);
  CHECK(tally.line_list() == "3,5");
}

TEST_CASE("Warning tally: the list names the first kListedLines lines, then says there are more",
          "[scene][warning_tally]") {
  LineTally tally;
  for (std::size_t line = 1; line <= kListedLines; ++line) tally.add(line * 2);
  CHECK(tally.line_list() == "2,4,6,8,10,12,14,16,18,20");  // exactly kListedLines = 10: no "..."
  tally.add(22);
  tally.add(24);
  CHECK(tally.line_list() == "2,4,6,8,10,12,14,16,18,20,...");
  CHECK(tally.line_count == 12);
  CHECK(tally.lines.size() == kListedLines);
}

TEST_CASE("Warning tally: the first warning of a kind is FILE:LINE and its message", "[scene][warning_tally]") {
  std::vector<std::string> out;
  GroupedWarnings warnings(out);
  warnings.add("room.scn", 7, "extra values", "sphere: ignored extra values '0'");
  CHECK(out == std::vector<std::string>{"room.scn:7: sphere: ignored extra values '0'"});
}

TEST_CASE("Warning tally: more lines of a kind rewrite its one warning, counting the lines after the first",
          "[scene][warning_tally]") {
  std::vector<std::string> out;
  GroupedWarnings warnings(out);
  warnings.add("room.scn", 3, "extra values", "sphere: ignored extra values '0'");
  warnings.add("room.scn", 5, "extra values", "box: ignored extra values '1 2'");  // the first one's words stand
  REQUIRE(out.size() == 1);
  CHECK(out[0] == "room.scn:3,5: sphere: ignored extra values '0' (and the like on 1 more line)");
  warnings.add("room.scn", 9, "extra values", "sphere: ignored extra values '4'");
  REQUIRE(out.size() == 1);
  CHECK(out[0] == "room.scn:3,5,9: sphere: ignored extra values '0' (and the like on 2 more lines)");
}

TEST_CASE("Warning tally: the same kind twice on one line is still one line, with no 'and the like'",
          "[scene][warning_tally]") {
  std::vector<std::string> out;
  GroupedWarnings warnings(out);
  warnings.add("room.scn", 4, "trailing text", "sphere: read '1x' as 1 (ignored trailing 'x')");
  warnings.add("room.scn", 4, "trailing text", "sphere: read '2y' as 2 (ignored trailing 'y')");
  CHECK(out == std::vector<std::string>{"room.scn:4: sphere: read '1x' as 1 (ignored trailing 'x')"});
}

TEST_CASE("Warning tally: kinds keep the order of their first line, and warnings already there are kept",
          "[scene][warning_tally]") {
  std::vector<std::string> out = {"an earlier warning"};
  GroupedWarnings warnings(out);
  warnings.add("a.scn", 1, "unknown foo", "unknown command 'foo' skipped");
  warnings.add("a.scn", 2, "unknown bar", "unknown command 'bar' skipped");
  warnings.add("a.scn", 4, "unknown foo", "unknown command 'foo' skipped");
  CHECK(out == std::vector<std::string>{"an earlier warning",
                                        "a.scn:1,4: unknown command 'foo' skipped (and the like on 1 more line)",
                                        "a.scn:2: unknown command 'bar' skipped"});
}

TEST_CASE("Warning tally: a kind on more than kListedLines lines lists ten and counts them all",
          "[scene][warning_tally]") {
  std::vector<std::string> out;
  GroupedWarnings warnings(out);
  for (std::size_t line = 3; line <= 40; ++line) warnings.add("big.scn", line, "extra values", "sphere: extra");
  REQUIRE(out.size() == 1);
  CHECK(out[0] == "big.scn:3,4,5,6,7,8,9,10,11,12,...: sphere: extra (and the like on 37 more lines)");
}
