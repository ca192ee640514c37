// The camera as a scene file line and back: `l` prints it, render.json holds it, --camera
// reads it. The truth is the double itself: the text must read back to the same bits.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "scene/camera_line.h"
#include "scene/scene_file.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

Camera random_camera(std::mt19937_64& random) {
  std::uniform_real_distribution<double> coordinate(-50, 50), positive(1e-3, 2);
  Camera camera;
  camera.eye = Vec3(coordinate(random), coordinate(random), coordinate(random));
  camera.ry = positive(random);
  // Unnormalised on purpose: course files carry quaternions of norm 0.9996, used as written.
  camera.orientation = Quat(coordinate(random), coordinate(random), coordinate(random), coordinate(random));
  return camera;
}

}  // namespace

TEST_CASE("Camera line: 1000 random cameras read back from their line to the bit", "[scene][camera]") {
  std::mt19937_64 random(20261214);
  for (int i = 0; i < 1000; ++i) {
    const Camera camera = random_camera(random);
    const std::string line = camera_line(camera);
    INFO(line);
    REQUIRE(line.rfind("camera ", 0) == 0);
    REQUIRE(same_camera(parse_camera_values(line), camera));
  }
}

TEST_CASE("Camera line: short numbers stay short, and the default scene's camera reads back", "[scene][camera]") {
  Camera camera;
  camera.eye = Vec3(0, -6.6, 2.6);
  camera.ry = 0.32;
  camera.orientation = Quat(1, 0, 0, 0);
  CHECK(camera_line(camera) == "camera 0 -6.6 2.6 0.32 q 1 0 0 0");
  CHECK(screen_line(640, 480) == "screen 640 480");

  // `x 76` becomes a quaternion of irrational parts, which the line must still carry exactly.
  std::vector<std::string> warnings;
  const Scene scene = load_scene(RAYCAST_SOURCE_DIR "/scenes/testscene.scn", warnings);
  REQUIRE(same_camera(parse_camera_values(camera_line(scene.camera)), scene.camera));
}

TEST_CASE("Camera line: --camera takes the file's syntax, with or without the camera word", "[scene][camera]") {
  const Camera from_file = load_text("camera_syntax", "screen 8 6\ncamera 1 2 3 0.4 x 30 z 15\n").camera;
  REQUIRE(same_camera(parse_camera_values("1 2 3 0.4 x 30 z 15"), from_file));
  REQUIRE(same_camera(parse_camera_values("camera 1 2 3 0.4 x 30 z 15"), from_file));
  REQUIRE(same_camera(parse_camera_values("  1\t2 3 0.4  x 30 z 15 "), from_file));
}

TEST_CASE("Camera line: a bad --camera names what it expected, and trailing text is an error", "[scene][camera]") {
  const auto message = [](const std::string& text) {
    try {
      parse_camera_values(text);
    } catch (const SceneError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("1 2 3"),
             Catch::Contains("--camera: expected at least 4 numbers (eye x y z, ry), found 3: ry missing"));
  CHECK_THAT(message("1 2 3 -0.5"), Catch::Contains("--camera: expected ry (a positive number)"));
  CHECK_THAT(message("1 2 3 0.3 w 4"), Catch::Contains("expected an orientation item"));
  CHECK_THAT(message("1 2 3 0.3 x 4O"), Catch::Contains("looks like more of the number"));
  // The file tolerates '4b' with a warning; typed on the command line it is a mistake.
  CHECK_THAT(message("1 2 3 0.3 x 4b"), Catch::Contains("on the command line, trailing text is an error"));
  CHECK_THAT(message(""), Catch::StartsWith("--camera: "));
  // A quaternion of norm squared 0 or 1e200 gave a black picture: an error naming the option.
  CHECK_THAT(message("0 0 5 0.5 q 0 0 0 0"),
             Catch::StartsWith("--camera: expected an orientation whose quaternion has a norm squared from 1e-150"));
  CHECK_THAT(message("camera 0 0 5 0.5 q 1e100 0 0 0"), Catch::StartsWith("--camera: expected an orientation"));
}

TEST_CASE("Camera line: same_camera tells apart cameras that differ in one bit", "[scene][camera]") {
  Camera a;
  a.eye = Vec3(1, 2, 3);
  Camera b = a;
  REQUIRE(same_camera(a, b));
  b.eye.y() = std::nextafter(2.0, 3.0);
  REQUIRE_FALSE(same_camera(a, b));
  b = a;
  b.orientation.z() = -0.0;  // equal as numbers, not as bits: a different line, so different
  REQUIRE_FALSE(same_camera(a, b));
}
