// LineReader and its token helpers on their own: how a line is split, how a quoted file name is
// written and read back, and that every error and warning names FILE:LINE and the command.
#include <catch2/catch.hpp>

#include <cfloat>
#include <string>
#include <vector>

#include "scene/line_reader.h"
#include "scene/scene_file.h"

using namespace raycast;
using Catch::Contains;
using Catch::StartsWith;
using Tokens = std::vector<std::string>;

namespace {

// A reader of one line of room.scn, line 12, with its warnings.
struct Line {
  std::vector<std::string> warnings;
  GroupedWarnings grouped{warnings};
  LineReader reader;
  explicit Line(const std::string& text) : reader("room.scn", 12, split_tokens(text), grouped) {}
};

}  // namespace

TEST_CASE("Line reader: a line splits at any white space strtod skips, a quoted token runs to its closing quote",
          "[scene][line_reader]") {
  CHECK(split_tokens("").empty());
  CHECK(split_tokens(" \t\r\n\v\f ").empty());
  CHECK(split_tokens("sphere\t1  2\r\n") == Tokens{"sphere", "1", "2"});
  CHECK(split_tokens("mesh \"my mesh.obj\" 0") == Tokens{"mesh", "\"my mesh.obj\"", "0"});
  CHECK(split_tokens(R"(mesh "a \" b" 1)") == Tokens{"mesh", R"("a \" b")", "1"});  // an escaped quote does not close
  CHECK(split_tokens(R"(mesh "a b"c d)") == Tokens{"mesh", R"("a b"c)", "d"});      // runs on to white space
  CHECK(split_tokens("mesh \"a b") == Tokens{"mesh", "\"a b"});                     // unclosed: to the line's end
  CHECK(split_tokens("mesh ab\"c d\"") == Tokens{"mesh", "ab\"c", "d\""});          // a quote inside is a character
}

TEST_CASE("Line reader: any file name written by quoted_file_name reads back as itself", "[scene][line_reader]") {
  for (const std::string name : {"plain.obj", "with space.obj", "q\"uote", "back\\slash", "\"", "\\", "\\\"", "",
                                 "C:\\meshes\\a \"b\".ply", "  spaces  "}) {
    INFO("[" << name << "] written " << quoted_file_name(name));
    Line line("mesh " + quoted_file_name(name) + " 0 0 0 1");
    CHECK(line.reader.next_file_name() == name);
    CHECK(line.reader.remaining() == 4);
  }
  CHECK(quoted_file_name("a\"b\\c") == R"("a\"b\\c")");
  Line unquoted("mesh bunny.ply 0");
  CHECK(unquoted.reader.next_file_name() == "bunny.ply");  // taken as it is
}

TEST_CASE("Line reader: a badly quoted file name is an error at FILE:LINE saying what is wrong",
          "[scene][line_reader]") {
  Line unclosed("mesh \"a b");
  CHECK_THROWS_WITH(unclosed.reader.next_file_name(),
                    "room.scn:12: mesh: expected a closing quote after the file name '\"a b'");
  Line trailing("mesh \"a\"b 0");
  CHECK_THROWS_WITH(trailing.reader.next_file_name(),
                    "room.scn:12: mesh: expected white space after the closing quote of the file name '\"a\"b', "
                    "found 'b'");
  Line escape(R"(mesh "a\nb")");
  CHECK_THROWS_WITH(escape.reader.next_file_name(), StartsWith("room.scn:12: mesh: expected \\\" or \\\\ after a "
                                                               "backslash in the quoted file name"));
}

TEST_CASE("Line reader: a quoted token in a message has no control bytes and at most 40 of its bytes",
          "[scene][line_reader]") {
  CHECK(quoted("abc") == "'abc'");
  CHECK(quoted("a\tb\001c\177") == "'a?b?c?'");
  CHECK(quoted("caf\xc3\xa9") == "'caf\xc3\xa9'");  // UTF-8 is printable and kept
  const std::string forty(40, 'x');
  CHECK(quoted(forty) == "'" + forty + "'");
  CHECK(quoted(forty + "y") == "'" + forty + "...'");
  CHECK(quoted(std::string(1 << 20, 'z')).size() == 40 + 5);
}

TEST_CASE("Line reader: numbers are read in turn, and a bad one is an error at FILE:LINE naming what was expected",
          "[scene][line_reader]") {
  Line line("sphere 1.5 -2e3 0x10 two");
  CHECK(line.reader.command() == "sphere");
  CHECK(line.reader.where() == "room.scn:12");
  CHECK(line.reader.numbers_ahead() == 3);  // strtod reads 0x10 as 16
  CHECK(line.reader.next_number("centre x") == 1.5);
  CHECK(line.reader.next_number("centre y") == -2000.0);
  CHECK(line.reader.next_number("centre z") == 16.0);
  CHECK(line.reader.remaining() == 1);
  CHECK_THROWS_AS(line.reader.next_number("radius"), SceneError);
  CHECK_THROWS_WITH(line.reader.next_number("radius"), "room.scn:12: sphere: expected radius (a number), found 'two'");
  CHECK(line.warnings.empty());

  Line short_line("sphere 1 2");
  CHECK_THROWS_WITH(short_line.reader.next_vec3("centre"),
                    "room.scn:12: sphere: expected centre z (a number), found end of line");
  Line few("box 1 2");
  CHECK_THROWS_WITH(few.reader.require(6, "6 numbers"), "room.scn:12: box: expected 6 numbers, found 2");
  CHECK_NOTHROW(few.reader.require(2, "2 numbers"));
  const raycast::NumberFields box = {{"corner", FieldKind::kPoint}, {"diagonal", FieldKind::kPoint}};
  CHECK_THROWS_WITH(few.reader.next_numbers(box, false),
                    "room.scn:12: box: expected 6 numbers (corner x y z, diagonal x y z), found 2: corner z, "
                    "diagonal x y z missing");
  CHECK_THROWS_WITH(few.reader.next_numbers(box, true, " after the name"),
                    StartsWith("room.scn:12: box: expected at least 6 numbers after the name (corner"));
}

TEST_CASE("Line reader: magnitudes up to 1e100 are numbers, larger ones and non-finite ones are errors",
          "[scene][line_reader]") {
  Line line("camera 1e100 -1e100 1.0000001e100 1e999 nan");
  CHECK(line.reader.next_number("x") == 1e100);
  CHECK(line.reader.next_number("y") == -1e100);
  CHECK_THROWS_WITH(line.reader.next_number("z"),
                    StartsWith("room.scn:12: camera: expected z (a number of magnitude at most 1e100") &&
                        Contains("found '1.0000001e100'"));
  Line infinite("camera 1e999");
  CHECK_THROWS_WITH(infinite.reader.next_number("x"),
                    "room.scn:12: camera: expected x (a finite number), found '1e999'");
  Line colour("brdf 3.4e38 3.5e38 0");
  CHECK(colour.reader.next_float("kd red") == Approx(3.4e38));
  CHECK_THROWS_WITH(colour.reader.next_float("kd green"),
                    "room.scn:12: brdf: expected kd green (a number within float range), found '3.5e38'");
  Line rgb("brdf 0.25 0.5");
  CHECK_THROWS_WITH(rgb.reader.next_color("kd"), "room.scn:12: brdf: expected kd blue (a number), found end of line");
}

TEST_CASE("Line reader: trailing text after a number is a warning, unless it looks like more digits",
          "[scene][line_reader]") {
  Line line("sphere 2.5x 1.0, 7");
  CHECK(line.reader.next_number("centre x") == 2.5);
  CHECK(line.reader.next_number("centre y") == 1.0);
  CHECK(line.reader.next_is_whole_number());
  CHECK(line.reader.next_number("centre z") == 7.0);
  CHECK_FALSE(line.reader.next_is_whole_number());  // at the end
  REQUIRE(line.warnings.size() == 1);               // one kind, on one line
  CHECK(line.warnings[0] == "room.scn:12: sphere: read '2.5x' as 2.5 (ignored trailing 'x')");

  for (const char* typo : {"3OO", "1o", "2I", "2l", "2,4"}) {
    Line bad(std::string("screen ") + typo);
    INFO(typo);
    CHECK_FALSE(bad.reader.next_is_whole_number());
    CHECK_THROWS_WITH(bad.reader.next_number("width"), StartsWith(std::string("room.scn:12: screen: expected width "
                                                                              "(a number), found '") +
                                                                  typo + "'") &&
                                                           Contains("looks like more of the number"));
  }
}

TEST_CASE("Line reader: values left over are one warning quoting them, and the reader is then at the end",
          "[scene][line_reader]") {
  Line line("sphere 0 0 0 1 5 six");
  for (int i = 0; i < 4; ++i) line.reader.next_number("value");
  line.reader.ignore_rest();
  CHECK(line.reader.at_end());
  CHECK(line.reader.remaining() == 0);
  REQUIRE(line.warnings.size() == 1);
  CHECK(line.warnings[0] == "room.scn:12: sphere: ignored extra values '5 six'");
  line.reader.ignore_rest();  // nothing left: no second warning
  CHECK(line.warnings.size() == 1);

  Line empty("");
  CHECK(empty.reader.command().empty());
  CHECK(empty.reader.at_end());
}

TEST_CASE("Line reader: next_numbers reads each field under its name, in order", "[scene][line_reader]") {
  const NumberFields cylinder = {
      {"base", FieldKind::kPoint}, {"axis", FieldKind::kPoint}, {"radius", FieldKind::kNumber}};
  Line line("cylinder 1 2 3 4 5 6 0.50");
  const Numbers numbers = line.reader.next_numbers(cylinder, false);
  CHECK(numbers.point(0) == Vec3(1, 2, 3));
  CHECK(numbers.point(1) == Vec3(4, 5, 6));
  CHECK(numbers.number(2) == 0.5);
  CHECK(numbers.token(2) == "0.50");
  CHECK(line.reader.at_end());

  Line bad("cylinder 1 2 3 4 abc 6 1");
  CHECK_THROWS_WITH(bad.reader.next_numbers(cylinder, false),
                    "room.scn:12: cylinder: expected axis y (a number), found 'abc'");
  // A colour and a float field are floats: 1e39 is a double no float holds.
  const NumberFields material = {{"kd", FieldKind::kColour}, {"alpha", FieldKind::kFloat}};
  Line colour("brdf 0.25 0.5 1 20");
  const Numbers read = colour.reader.next_numbers(material, false);
  CHECK(read.colour(0) == Vec3f(0.25f, 0.5f, 1.0f));
  CHECK(read.real(1) == 20.0f);
  Line huge("brdf 0.25 0.5 1 1e39");
  CHECK_THROWS_WITH(huge.reader.next_numbers(material, false),
                    "room.scn:12: brdf: expected alpha (a number within float range), found '1e39'");
}
