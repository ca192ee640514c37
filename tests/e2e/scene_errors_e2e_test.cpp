// End to end: raycast on a scene file with several errors prints them all in one run, each at
// its FILE:LINE, then exits 2 without writing an image; past 20 it counts the rest.
#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "run_raycast.h"
#include "temp_dir.h"
#include "test_values.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> stderr_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

TEST_CASE("raycast on a scene with four errors prints all four at their lines and exits 2", "[e2e][scene_errors]") {
  const fs::path dir = fresh_temp_dir("raycast_e2e", "scene_errors");
  fs::copy_file(kTestData + "/tetrahedron.obj", dir / "tetrahedron.obj");
  const std::string scene = (dir / "mine.scn").string();
  write_text(scene,
             "screen 64 48\n"
             "camera 0 0 5 0.5\n"
             "brdf 0.5 0.5 0.5 0 0 0 1\n"
             "sphere 0 0 0.1O 1\n"            // 4
             "sphere 1 2 3\n"                 // 5
             "mesh tetrahedrn.obj 0 0 0 1\n"  // 6
             "spehre 0 0 0 1\n"               // 7
             "box -1 -1 -1 2 2 2\n");
  const RunResult run = run_raycast("'" + scene + "' --write '" + (dir / "out").string() + "'", dir);
  INFO(run.err);
  CHECK(run.status == 2);
  const std::vector<std::string> lines = stderr_lines(run.err);
  REQUIRE(lines.size() == 4);
  CHECK_THAT(lines[0], Catch::StartsWith("raycast: " + scene +
                                         ":4: sphere: expected centre z (a number), found "
                                         "'0.1O'"));
  CHECK(lines[1] ==
        "raycast: " + scene + ":5: sphere: expected 4 numbers (centre x y z, radius), found 3: radius missing");
  CHECK(lines[2] == "raycast: " + scene +
                        ":6: mesh: expected a mesh file, found no 'tetrahedrn.obj' beside the scene file or in the "
                        "current directory (did you mean 'tetrahedron.obj'?)");
  CHECK(lines[3] == "raycast: " + scene + ":7: unknown command 'spehre' (did you mean sphere?)");
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("raycast lists the first 20 errors of a scene and counts the rest", "[e2e][scene_errors]") {
  const fs::path dir = fresh_temp_dir("raycast_e2e", "scene_error_cap");
  const std::string scene = (dir / "many.scn").string();
  std::string text = "camera 0 0 5 0.5\n";
  for (int i = 0; i < 23; ++i) text += "box 0 0 0 1 1\n";  // lines 2 to 24
  write_text(scene, text);
  const RunResult run = run_raycast("'" + scene + "' --write '" + (dir / "out").string() + "'", dir);
  CHECK(run.status == 2);
  const std::vector<std::string> lines = stderr_lines(run.err);
  REQUIRE(lines.size() == 21);
  CHECK(lines[19] == "raycast: " + scene +
                         ":21: box: expected 6 numbers (corner x y z, diagonal x y z), found 5: diagonal z missing");
  CHECK(lines[20] == "raycast: ... and 3 more errors");
  fs::remove_all(dir);
}
