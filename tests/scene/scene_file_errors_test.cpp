// The reader goes on after an error: one read lists every error of a file at its FILE:LINE,
// without errors that are only echoes of an earlier one, and past kPrintedMessages counts the rest.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scene/scene_file.h"
#include "temp_dir.h"
#include "test_values.h"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;
using Catch::EndsWith;
using Catch::StartsWith;
using raycast::SceneError;

// A scene file written into a fresh folder, removed at the end, and what reading it gave.
struct ErrorScene {
  fs::path folder;
  std::string path;
  std::vector<std::string> warnings;
  std::vector<std::string> listed;  // the SceneError's errors; empty when the file loaded
  std::size_t count = 0;
  std::string first;  // its what()

  ErrorScene(const std::string& name, const std::string& text)
      : folder(raycast::fresh_temp_dir("raycast_scene_errors", name)), path((folder / "scene.scn").string()) {
    std::ofstream(path, std::ios::binary) << text;
  }
  ~ErrorScene() {
    std::error_code ignored;
    fs::remove_all(folder, ignored);
  }
  // Reads the file; true when it loaded.
  bool read() {
    try {
      raycast::load_scene(path, warnings);
      return true;
    } catch (const SceneError& error) {
      listed = error.listed();
      count = error.count();
      first = error.what();
      return false;
    }
  }
  std::string at(int line) const { return path + ":" + std::to_string(line) + ": "; }
};

const std::string kView = "screen 64 48\ncamera 0 0 5 0.5\nbrdf 0.5 0.5 0.5 0 0 0 1\n";  // lines 1-3

}  // namespace

TEST_CASE("Scene file errors: a bad number, a missing radius, a misspelt mesh and an unknown command in one read",
          "[scene][scene_file_errors]") {
  ErrorScene file("four", kView +
                              "sphere 0 0 0.1O 1\n"            // 4: a letter O for a zero
                              "cylinder 0 0 0 0 0 1\n"         // 5: no radius
                              "mesh tetrahedrn.obj 0 0 0 1\n"  // 6: tetrahedron.obj misspelt
                              "spehre 0 0 0 1\n"               // 7: sphere misspelt
                              "sphere 0 0 0 1\n");             // 8: fine
  fs::copy_file(raycast::kTestData + "/tetrahedron.obj", file.folder / "tetrahedron.obj");
  REQUIRE_FALSE(file.read());
  REQUIRE(file.count == 4);
  REQUIRE(file.listed.size() == 4);
  CHECK_THAT(file.listed[0], StartsWith(file.at(4) + "sphere: expected centre z (a number), found '0.1O': 'O' after "
                                                     "the digits looks like more of the number"));
  CHECK(file.listed[1] ==
        file.at(5) + "cylinder: expected 7 numbers (base x y z, axis x y z, radius), found 6: radius missing");
  CHECK(file.listed[2] == file.at(6) +
                              "mesh: expected a mesh file, found no 'tetrahedrn.obj' beside the scene file or in the "
                              "current directory (did you mean 'tetrahedron.obj'?)");
  CHECK(file.listed[3] == file.at(7) + "unknown command 'spehre' (did you mean sphere?)");
  CHECK(file.first == file.listed[0]);  // what() is the first, for callers that show one line
  CHECK(file.warnings.empty());
}

TEST_CASE("Scene file errors: a short line of each command names the numbers that are missing",
          "[scene][scene_file_errors]") {
  struct Short {
    std::string line;
    std::string error;  // after "FILE:4: "
  };
  // One number short of each command: its last field (or the last part of it) is missing.
  const std::vector<Short> lines = {
      {"screen 64", "screen: expected 2 numbers (width, height), found 1: height missing"},
      {"ambient 0.1 0.2", "ambient: expected 3 numbers (colour red green blue), found 2: colour blue missing"},
      {"light 1 1", "light: expected 3 numbers (colour red green blue), found 2: colour blue missing"},
      {"sphere 1 2 3", "sphere: expected 4 numbers (centre x y z, radius), found 3: radius missing"},
      {"box 0 0 0 1 1", "box: expected 6 numbers (corner x y z, diagonal x y z), found 5: diagonal z missing"},
      {"cylinder 0 0 0 0 0 1",
       "cylinder: expected 7 numbers (base x y z, axis x y z, radius), found 6: radius missing"},
      {"brdf 1 1 1 0 0 0",
       "brdf: expected at least 7 numbers (kd red green blue, ks red green blue, alpha), found 6: alpha missing"},
      {"camera 0 0 5", "camera: expected at least 4 numbers (eye x y z, ry), found 3: ry missing"},
      {"mesh a.obj 0 0 0",
       "mesh: expected at least 4 numbers after the file name (translation x y z, scale), found 3: scale missing"},
  };
  for (const Short& entry : lines) {
    CAPTURE(entry.line);
    ErrorScene file("short", kView + entry.line + "\n");
    REQUIRE_FALSE(file.read());
    CHECK(file.listed == std::vector<std::string>{file.at(4) + entry.error});
  }
  // More missing: every missing part is named, a point or colour cut short by its missing parts.
  ErrorScene two("two_short", kView + "sphere 1 2\ncylinder 0 0\n");
  REQUIRE_FALSE(two.read());
  CHECK(two.listed ==
        std::vector<std::string>{
            two.at(4) + "sphere: expected 4 numbers (centre x y z, radius), found 2: centre z, radius missing",
            two.at(5) + "cylinder: expected 7 numbers (base x y z, axis x y z, radius), found 2: base z, axis x y z, "
                        "radius missing"});
}

TEST_CASE("Scene file errors: past 20 errors the rest are counted, not listed", "[scene][scene_file_errors]") {
  std::string text = kView;
  for (int i = 0; i < 25; ++i) text += "sphere 0 0\n";  // lines 4 to 28
  ErrorScene file("many", text);
  REQUIRE_FALSE(file.read());
  CHECK(file.count == 25);
  REQUIRE(file.listed.size() == 20);
  CHECK_THAT(file.listed.front(), StartsWith(file.at(4) + "sphere: expected 4 numbers"));
  CHECK_THAT(file.listed.back(), StartsWith(file.at(23) + "sphere: expected 4 numbers"));
  const std::string printed = raycast::error_lines(SceneError(file.listed, file.count), "raycast: ");
  CHECK(std::count(printed.begin(), printed.end(), '\n') == 21);
  CHECK_THAT(printed, EndsWith(file.listed.back() + "\nraycast: ... and 5 more errors\n"));

  std::string exactly = kView;
  for (int i = 0; i < 20; ++i) exactly += "sphere 0 0\n";
  ErrorScene twenty("twenty", exactly);
  REQUIRE_FALSE(twenty.read());
  CHECK(twenty.count == 20);
  CHECK_THAT(raycast::error_lines(SceneError(twenty.listed, twenty.count), "raycast: "), !Contains("more error"));
}

TEST_CASE("Scene file errors: a line in error does not make the lines after it errors or warnings",
          "[scene][scene_file_errors]") {
  // A bad camera line is the only error: not also "no camera command" at the end.
  ErrorScene camera("camera", "screen 64 48\ncamera 0 0 5 -1\nbrdf 0.5 0.5 0.5 0 0 0 1\nsphere 0 0 0 1\n");
  REQUIRE_FALSE(camera.read());
  CHECK(camera.listed ==
        std::vector<std::string>{camera.at(2) + "camera: expected ry (a positive number), found '-1'"});
  // A bad brdf or light: the shapes after it draw no "default grey material" warning.
  for (const std::string material : {"brdf 0.5 0.5 x 0 0 0 1", "light 1 1"}) {
    CAPTURE(material);
    ErrorScene shapes("material", "camera 0 0 5 0.5\n" + material + "\nsphere 0 0 0 1\nbox 0 0 0 1 1 1\n");
    REQUIRE_FALSE(shapes.read());
    CHECK(shapes.count == 1);
    CHECK_THAT(shapes.first, StartsWith(shapes.at(2)));
    CHECK(shapes.warnings.empty());
  }
  // A misspelt camera or brdf line stands for the command it was meant to be, alike.
  ErrorScene misspelt("misspelt", "camra 0 0 5 0.5\nbrfd 0.5 0.5 0.5 0 0 0 1\nsphere 0 0 0 1\n");
  REQUIRE_FALSE(misspelt.read());
  CHECK(misspelt.listed == std::vector<std::string>{misspelt.at(1) + "unknown command 'camra' (did you mean camera?)",
                                                    misspelt.at(2) + "unknown command 'brfd' (did you mean brdf?)"});
  CHECK(misspelt.warnings.empty());
  // The good lines after an error are read as before: only the bad line is reported.
  ErrorScene screen("screen", "screen 64 0\ncamera 0 0 5 0.5\nbrdf 0.5 0.5 0.5 0 0 0 1\nsphere 0 0 0 1\n");
  REQUIRE_FALSE(screen.read());
  CHECK(screen.count == 1);
  CHECK_THAT(screen.first, StartsWith(screen.at(1) + "screen: expected height"));
}

TEST_CASE("Scene file errors: a missing camera is reported after the errors of the lines",
          "[scene][scene_file_errors]") {
  ErrorScene file("no_camera", "brdf 0.5 0.5 0.5 0 0 0 1\nsphere 0 0\nsphere 0 0 0 1\n");
  REQUIRE_FALSE(file.read());
  REQUIRE(file.count == 2);
  CHECK_THAT(file.listed[0], StartsWith(file.at(2) + "sphere: "));
  CHECK_THAT(file.listed[1], StartsWith(file.at(3) + "no camera command"));
}

TEST_CASE("Scene file errors: a file that is not a scene is one message, not a list", "[scene][scene_file_errors]") {
  std::vector<std::string> warnings;
  for (const std::string& path : {raycast::kTestData + "/tetrahedron.obj", raycast::kTestData + "/cube.ply"}) {
    CAPTURE(path);
    try {
      raycast::load_scene(path, warnings);
      FAIL("a mesh loaded as a scene");
    } catch (const SceneError& error) {
      CHECK(error.count() == 1);
      CHECK(error.listed() == std::vector<std::string>{error.what()});
      CHECK_THAT(error.what(), StartsWith(path + ": this looks like a mesh file, not a scene"));
    }
  }
  ErrorScene numbers("numbers", "1 2 3\n4 5 6\n7 8 9\n");
  REQUIRE_FALSE(numbers.read());
  CHECK(numbers.count == 1);
  CHECK_THAT(numbers.first, StartsWith(numbers.path + ": this does not look like a scene file"));
  CHECK(warnings.empty());
}

TEST_CASE("Scene file errors: an unknown command surely misspelt is an error naming the command, others warn",
          "[scene][scene_file_errors]") {
  ErrorScene file("unknown", kView + "shpere 0 0 0 1\ncylnder 0 0 0 0 0 1 1\nBox 0 0 0 1 1 1\ntexture 1\n");
  REQUIRE_FALSE(file.read());
  CHECK(file.listed == std::vector<std::string>{file.at(4) + "unknown command 'shpere' (did you mean sphere?)",
                                                file.at(5) + "unknown command 'cylnder' (did you mean cylinder?)",
                                                file.at(6) + "unknown command 'Box' (did you mean box?)"});
  // A name far from every command is a command of a later project, which course files carry.
  CHECK(file.warnings == std::vector<std::string>{file.at(7) + "unknown command 'texture' skipped"});
  // Two neighbouring letters swapped is a typo; two letters of three changed may be a command of
  // its own, so it warns, with the nearest command.
  ErrorScene swapped("swapped", kView + "mehs cube.x 0 0 0 1\nbxo 0 0 0 1 1 1\nfog 0.1\n");
  REQUIRE_FALSE(swapped.read());
  CHECK(swapped.listed == std::vector<std::string>{swapped.at(4) + "unknown command 'mehs' (did you mean mesh?)",
                                                   swapped.at(5) + "unknown command 'bxo' (did you mean box?)"});
  CHECK(swapped.warnings ==
        std::vector<std::string>{swapped.at(6) + "unknown command 'fog' skipped (did you mean box?)"});
  ErrorScene later("later", kView + "frobnicate 1 2\nsphere 0 0 0 1\n");
  CHECK(later.read());
  CHECK(later.warnings == std::vector<std::string>{later.at(4) + "unknown command 'frobnicate' skipped"});
}
