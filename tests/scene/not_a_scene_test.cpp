// not_a_scene on its own: which heads are refused at once and with what message, counted by
// hand. (The repository's meshes given as scenes: scene_file_test.cpp.)
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "scene/not_a_scene.h"

using namespace raycast;
using Catch::StartsWith;

namespace {

bool is_command(const std::string& word) {
  static const std::set<std::string> kCommands = {"screen", "camera", "sphere", "box", "brdf"};
  return kCommands.count(word) > 0;
}

std::optional<std::string> check(const std::string& head) { return not_a_scene("in.scn", head, is_command); }

}  // namespace

TEST_CASE("Not a scene: an empty head, or one of blank lines and comments only, may be a scene",
          "[scene][not_a_scene]") {
  CHECK_FALSE(check(""));
  CHECK_FALSE(check("\n\n   \n"));
  CHECK_FALSE(check("# v 1 2 3\n# f 1 2 3\n\n#1 2 3\n"));
}

TEST_CASE("Not a scene: a NUL byte makes a binary file, named by its 1-based position", "[scene][not_a_scene]") {
  CHECK(check(std::string("ab\0cd", 5)).value_or("") ==
        std::string("in.scn: this looks like a binary file, not a scene: byte 3 is a NUL, which a text file does "
                    "not hold"));
  CHECK(check(std::string("\0", 1)).value_or("") ==
        std::string("in.scn: this looks like a binary file, not a scene: byte 1 is a "
                    "NUL, which a text file does not hold"));
  // A scene command does not save it: no scene file holds a NUL.
  CHECK(check(std::string("camera 0 0 10 1\n\0", 17)));
}

TEST_CASE("Not a scene: a binary PLY or DirectX file is called a mesh, not a binary file", "[scene][not_a_scene]") {
  const std::string ply = std::string("ply\nformat binary_little_endian 1.0\nend_header\n") + std::string(24, '\0');
  CHECK_THAT(check(ply).value_or(""), StartsWith("in.scn: this looks like a mesh file, not a scene: its first line "
                                                 "is 'ply'"));
  const std::string x = std::string("xof 0303bin 0032") + std::string(8, '\0');
  CHECK_THAT(check(x).value_or(""), StartsWith("in.scn: this looks like a mesh file, not a scene: it starts with "
                                               "'xof '"));
  CHECK_FALSE(check("plywood 1 2 3\ncamera 0 0 10 1\n"));  // a first line that only starts with "ply"
}

TEST_CASE("Not a scene: more than half of the command lines as OBJ statements is a mesh, half is not enough",
          "[scene][not_a_scene]") {
  // 3 OBJ statements of 5 command lines; the comment and blank line do not count.
  const std::string three_of_five = "# exported\nv 0 0 0\nv 1 0 0\n\nf 1 2 3\nusage here\nnotes too\n";
  CHECK(check(three_of_five).value_or("") ==
        std::string("in.scn: this looks like a mesh file, not a scene: 3 of its first 5 command lines are OBJ "
                    "statements (v, f, ...) and none is a scene command; to draw it, name it in a scene file after "
                    "a camera line, as in: mesh \"in.scn\" 0 0 0 1"));
  CHECK_FALSE(check("v 0 0 0\nf 1 2 3\nusage here\nnotes too\n"));  // 2 of 4
  // One scene command among them, and it is read as a scene.
  CHECK_FALSE(check("v 0 0 0\nv 1 0 0\nf 1 2 3\nsphere 0 0 0 1\n"));
}

TEST_CASE("Not a scene: lines mostly without a command word are refused, naming the first such line",
          "[scene][not_a_scene]") {
  CHECK(check("# numbers\n\n1 2 3\n-4 5\nhello\n").value_or("") ==
        std::string("in.scn: this does not look like a scene file: 2 of its first 3 command lines start with no "
                    "command word (line 3: '1') and none is a scene command (screen, camera, sphere, ...)"));
  CHECK_FALSE(check("1 2 3\nhello\nworld\n"));  // 1 of 3
  CHECK_FALSE(check("1 2 3\n-4 5\nhello\nsphere 0 0 0 1\n"));
}

TEST_CASE("Not a scene: the mesh message's scene line quotes the path as a scene file's quoted name",
          "[scene][not_a_scene]") {
  const std::optional<std::string> message = not_a_scene("my \"best\" mesh.ply", "ply\n", is_command);
  REQUIRE(message);
  CHECK_THAT(*message, Catch::EndsWith("as in: mesh \"my \\\"best\\\" mesh.ply\" 0 0 0 1"));
  CHECK_THAT(*message, StartsWith("my \"best\" mesh.ply: this looks like a mesh file"));
}

TEST_CASE("Not a scene: a head cut at kSceneHeadBytes does not count its last, partial line", "[scene][not_a_scene]") {
  // Whole OBJ lines, then the start of a camera line that the cut went through.
  const std::string partial = "camera 0 0 10 0.5";
  const std::size_t whole_lines = (kSceneHeadBytes - partial.size()) / 8;
  std::string head;
  for (std::size_t i = 0; i < whole_lines; ++i) head += "v 0 0 0\n";  // 8 bytes each
  const std::size_t padding = kSceneHeadBytes - partial.size() - head.size();
  head.insert(7, padding, ' ');  // trailing blanks on the first line
  head += partial;
  REQUIRE(head.size() == kSceneHeadBytes);
  const std::string count = std::to_string(whole_lines);
  CHECK_THAT(check(head).value_or(""), StartsWith("in.scn: this looks like a mesh file, not a scene: " + count +
                                                  " of its first " + count + " command lines are OBJ statements"));
  // The same lines in a shorter file: its last line is whole, and it is a scene command.
  head.erase(7, padding);
  REQUIRE(head.size() < kSceneHeadBytes);
  CHECK_FALSE(check(head));
}
