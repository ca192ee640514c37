#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "scene/line_reader.h"
#include "scene/scene_file.h"
#include "shape_test_support.h"
#include "test_values.h"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;
using Catch::Equals;
using Catch::StartsWith;
using raycast::Box3;
using raycast::Ray;
using raycast::require_near;
using raycast::Scene;
using raycast::SceneError;
using raycast::Vec3;
using raycast::Vec3f;

// A fresh folder under the system's temporary directory, removed with everything in it.
class TempFolder {
 public:
  TempFolder() {
    std::random_device random;
    path_ = fs::temp_directory_path() / ("raycast_scene_test_" + std::to_string(random()));
    fs::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  const fs::path& path() const { return path_; }

  std::string write(const std::string& name, const std::string& contents) const {
    const fs::path file = path_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << contents;
    return file.string();
  }

 private:
  fs::path path_;
};

// Changes the current directory for the lifetime of the guard.
class CurrentDirectory {
 public:
  explicit CurrentDirectory(const fs::path& path) : previous_(fs::current_path()) { fs::current_path(path); }
  ~CurrentDirectory() { fs::current_path(previous_); }

 private:
  fs::path previous_;
};

// A scene file with the given text, its path, and what loading it warned.
struct SceneText {
  TempFolder folder;
  std::string path;
  std::vector<std::string> warnings;

  explicit SceneText(const std::string& text) : path(folder.write("scene.scn", text)) {}
  Scene load() { return raycast::load_scene(path, warnings); }
};

Scene load_text(const std::string& text) { return SceneText(text).load(); }

void require_box(const Box3& box, const Vec3& min, const Vec3& max) {
  require_near(box.min(), min);
  require_near(box.max(), max);
}

const std::string kCamera = "camera 0 0 5 0.5\n";
const std::string kBrdf = "brdf 0.5 0.5 0.5 0 0 0 1\n";

}  // namespace

// ---- commands --------------------------------------------------------------------------------

TEST_CASE("Scene file: screen, camera and ambient set the image size, the view and the ambient colour",
          "[scene][scene_file]") {
  SceneText file("screen 640 480\ncamera 1 2 3 0.25 y 90\nambient 0.1 0.2 0.3\n");
  const Scene scene = file.load();
  REQUIRE(scene.path == file.path);
  REQUIRE(scene.width == 640);
  REQUIRE(scene.height == 480);
  require_near(scene.camera.eye, Vec3(1, 2, 3));
  REQUIRE(scene.camera.ry == 0.25);
  // y 90 is a half angle of 45 degrees about Y: (w, x, y, z) = (sqrt(1/2), 0, sqrt(1/2), 0).
  REQUIRE(scene.camera.orientation.w() == Approx(std::sqrt(0.5)));
  REQUIRE(scene.camera.orientation.y() == Approx(std::sqrt(0.5)));
  REQUIRE(scene.camera.orientation.x() == 0);
  REQUIRE(scene.camera.orientation.z() == 0);
  REQUIRE(scene.ambient.isApprox(Vec3f(0.1f, 0.2f, 0.3f)));
  REQUIRE(scene.shapes.empty());
  REQUIRE(scene.materials.empty());
  REQUIRE(file.warnings.empty());
}

TEST_CASE("Scene file: without screen the image keeps its default size", "[scene][scene_file]") {
  const Scene scene = load_text(kCamera);
  REQUIRE(scene.width == 400);
  REQUIRE(scene.height == 300);
}

TEST_CASE("Scene file: a sphere spans its centre plus or minus its radius", "[scene][scene_file]") {
  const Scene scene = load_text(kCamera + kBrdf + "sphere 1 2 3 0.5\n");
  REQUIRE(scene.shapes.size() == 1);
  require_box(scene.shapes[0]->bounds(), Vec3(0.5, 1.5, 2.5), Vec3(1.5, 2.5, 3.5));
  // From (1, 2, 10) straight down -z the ray meets the top of the sphere, z = 3.5, at t = 6.5.
  const auto hit = scene.shapes[0]->intersect(Ray{Vec3(1, 2, 10), Vec3(0, 0, -1)}, {});
  REQUIRE(hit);
  REQUIRE(hit->t == Approx(6.5));
  REQUIRE(scene.triangle_count == 0);
}

TEST_CASE("Scene file: a box spans its corner and corner + diagonal, whatever the signs", "[scene][scene_file]") {
  // Corner (1,2,3) plus diagonal (-1,2,-3) is (0,4,0): x in [0,1], y in [2,4], z in [0,3].
  const Scene scene = load_text(kCamera + kBrdf + "box 1 2 3 -1 2 -3\n");
  REQUIRE(scene.shapes.size() == 1);
  require_box(scene.shapes[0]->bounds(), Vec3(0, 2, 0), Vec3(1, 4, 3));
}

TEST_CASE("Scene file: a cylinder runs from its base along its axis with its radius", "[scene][scene_file]") {
  const Scene scene = load_text(kCamera + kBrdf + "cylinder 0 0 0 0 0 2 0.5\n");
  REQUIRE(scene.shapes.size() == 1);
  const raycast::Shape& cylinder = *scene.shapes[0];
  // Down the axis from z = 10 the top cap z = 0 + 2 is met at t = 8.
  const auto cap = cylinder.intersect(Ray{Vec3(0, 0, 10), Vec3(0, 0, -1)}, {});
  REQUIRE(cap);
  REQUIRE(cap->t == Approx(8));
  // Sideways at mid-height from x = 5 the side x = 0.5 is met at t = 4.5.
  const auto side = cylinder.intersect(Ray{Vec3(5, 0, 1), Vec3(-1, 0, 0)}, {});
  REQUIRE(side);
  REQUIRE(side->t == Approx(4.5));
  // Sideways above the top, z = 2.5, there is nothing.
  REQUIRE_FALSE(cylinder.intersect(Ray{Vec3(5, 0, 2.5), Vec3(-1, 0, 0)}, {}));
  REQUIRE(cylinder.bounds().contains(Box3(Vec3(-0.5, -0.5, 0), Vec3(0.5, 0.5, 2))));
}

TEST_CASE("Scene file: brdf sets the material of the shapes that follow, with optional KT IOR and texture",
          "[scene][scene_file]") {
  SceneText file(kCamera +                                               // 1
                 "brdf 0.1 0.2 0.3 0.4 0.5 0.6 20\n"                     // 2: material 0
                 "sphere 0 0 0 1\n"                                      // 3
                 "brdf 0.7 0.8 0.9 0 0 0 1 0.25 0.5 0.75 1.5\n"          // 4: material 1, KT and IOR
                 "sphere 0 0 0 1\n"                                      // 5
                 "box 0 0 0 1 1 1\n"                                     // 6
                 "brdf 0.5 0.5 0.5 0 0 0 1 wood.png\n"                   // 7: material 2, texture
                 "brdf 0.5 0.5 0.5 0 0 0 1 0.1 0.1 0.1 1.3 8ball.png\n"  // 8: material 3, both
                 "cylinder 0 0 0 0 1 0 1\n");                            // 9
  const Scene scene = file.load();
  REQUIRE(file.warnings.empty());
  REQUIRE(scene.materials.size() == 4);
  REQUIRE(scene.material_of_shape == std::vector<std::size_t>{0, 1, 1, 3});

  const raycast::Material& plain = scene.materials[0];
  REQUIRE(plain.kd.isApprox(Vec3f(0.1f, 0.2f, 0.3f)));
  REQUIRE(plain.ks.isApprox(Vec3f(0.4f, 0.5f, 0.6f)));
  REQUIRE(plain.alpha == 20.0f);
  REQUIRE(plain.kt == Vec3f::Zero());
  REQUIRE(plain.ior == 1.0f);
  REQUIRE(plain.texture.empty());
  REQUIRE_FALSE(plain.is_light);

  const raycast::Material& glass = scene.materials[1];
  REQUIRE(glass.kd.isApprox(Vec3f(0.7f, 0.8f, 0.9f)));
  REQUIRE(glass.kt.isApprox(Vec3f(0.25f, 0.5f, 0.75f)));
  REQUIRE(glass.ior == 1.5f);
  REQUIRE(glass.texture.empty());

  REQUIRE(scene.materials[2].texture == "wood.png");
  REQUIRE(scene.materials[2].kt == Vec3f::Zero());
  REQUIRE(scene.materials[3].texture == "8ball.png");
  REQUIRE(scene.materials[3].ior == Approx(1.3f));
  REQUIRE(&scene.material_of(3) == &scene.materials[3]);
}

TEST_CASE("Scene file: light makes the shapes that follow emitters of its colour", "[scene][scene_file]") {
  const Scene scene = load_text(kCamera + kBrdf + "sphere 0 0 0 1\nlight 1 0.9 0.8\nsphere 0 3 0 1\n");
  REQUIRE(scene.materials.size() == 2);
  REQUIRE(scene.material_of_shape == std::vector<std::size_t>{0, 1});
  REQUIRE_FALSE(scene.materials[0].is_light);
  REQUIRE(scene.materials[1].is_light);
  REQUIRE(scene.materials[1].emission.isApprox(Vec3f(1.0f, 0.9f, 0.8f)));
}

TEST_CASE("Scene file: shapes before any brdf or light get the default grey material, with one warning",
          "[scene][scene_file]") {
  SceneText file(kCamera + "sphere 0 0 0 1\nbox 0 0 0 1 1 1\n" + kBrdf + "sphere 0 0 0 2\n");
  const Scene scene = file.load();
  REQUIRE(scene.materials.size() == 2);
  REQUIRE(scene.materials[0].kd == raycast::Material().kd);
  REQUIRE_FALSE(scene.materials[0].is_light);
  REQUIRE(scene.material_of_shape == std::vector<std::size_t>{0, 0, 1});
  REQUIRE(file.warnings.size() == 1);
  REQUIRE_THAT(file.warnings[0], StartsWith(file.path + ":2: ") && Contains("default grey"));
}

TEST_CASE("Scene file: the default material exists only when a shape uses it", "[scene][scene_file]") {
  REQUIRE(load_text(kCamera + kBrdf + "sphere 0 0 0 1\n").materials.size() == 1);
  REQUIRE(load_text(kCamera).materials.empty());
}

TEST_CASE("Scene file: comments and blank lines are skipped", "[scene][scene_file]") {
  SceneText file("# a comment\n\n   \t\n  #sphere 0 0 0 1 (an indented comment)\n" + kCamera + "#box 0 0 0 1 1 1\r\n");
  const Scene scene = file.load();
  REQUIRE(scene.shapes.empty());
  REQUIRE(file.warnings.empty());
}

TEST_CASE("Scene file: Windows line ends are white space", "[scene][scene_file]") {
  SceneText file("camera 0 0 5 0.5\r\n" + std::string("brdf 0.5 0.5 0.5 0 0 0 1\r\nsphere 0 0 0 1\r\n"));
  REQUIRE(file.load().shapes.size() == 1);
  REQUIRE(file.warnings.empty());
}

// ---- tolerances of real course files ---------------------------------------------------------

TEST_CASE("Scene file: a number with trailing characters reads as its leading number, with a warning",
          "[scene][scene_file]") {
  SceneText file(kCamera + kBrdf + "sphere 0 0 2.900874b 1\n");
  const Scene scene = file.load();
  REQUIRE(scene.shapes.size() == 1);
  // Centre z = 2.900874, radius 1: the box's z range starts at 1.900874.
  REQUIRE(scene.shapes[0]->bounds().min().z() == Approx(1.900874));
  REQUIRE(file.warnings.size() == 1);
  REQUIRE_THAT(file.warnings[0], StartsWith(file.path + ":3: ") && Contains("'2.900874b'"));
}

TEST_CASE("Scene file: a number whose trailing text looks like more of it is an error at its line",
          "[scene][scene_file]") {
  // A letter O or l for a digit, or a decimal comma: read leniently, each would quietly give
  // another number (400x3 instead of 400x300, 2 instead of 2.4).
  for (const char* typo : {"screen 400 3OO\n", "screen 1O 10\n", "screen 2l 10\n"}) {
    SceneText file(typo + kCamera);
    INFO(typo);
    REQUIRE_THROWS_WITH(file.load(), StartsWith(file.path + ":1: ") && Contains("looks like more of the number"));
  }
  SceneText comma(kCamera + kBrdf + "sphere 0 0 0 2,4\n");
  REQUIRE_THROWS_WITH(comma.load(), StartsWith(comma.path + ":3: ") && Contains("'2,4'") && Contains("decimal comma"));
  // A lone trailing comma, as real course files have, stays a warning.
  SceneText trailing(kCamera + kBrdf + "sphere 0 0 0 1.0,\n");
  REQUIRE(trailing.load().shapes.size() == 1);
  REQUIRE(trailing.warnings.size() == 1);
}

TEST_CASE("Scene file: values after those a command takes are ignored, with a warning", "[scene][scene_file]") {
  SceneText file("screen 10 20 30\n" + kCamera + kBrdf + "sphere 1 2 3 0.5 0\n");
  const Scene scene = file.load();
  REQUIRE(scene.width == 10);
  REQUIRE(scene.height == 20);
  REQUIRE(scene.shapes.size() == 1);
  require_box(scene.shapes[0]->bounds(), Vec3(0.5, 1.5, 2.5), Vec3(1.5, 2.5, 3.5));
  // One kind of oddity: one warning listing both lines, in the first one's words.
  REQUIRE(file.warnings.size() == 1);
  REQUIRE(file.warnings[0] == file.path + ":1,4: screen: ignored extra values '30' (and the like on 1 more line)");
}

TEST_CASE("Scene file: an unknown command is skipped with one warning listing all its lines", "[scene][scene_file]") {
  // Names no typo away from a command (those are errors: scene_file_errors_test.cpp).
  SceneText file(kCamera + "texture 1\nplane\ntexture\ntexture 2 3\n");
  const Scene scene = file.load();
  REQUIRE(scene.shapes.empty());
  REQUIRE(file.warnings.size() == 2);
  REQUIRE(file.warnings[0] == file.path + ":2,4,5: unknown command 'texture' skipped");
  REQUIRE(file.warnings[1] == file.path + ":3: unknown command 'plane' skipped");
}

TEST_CASE("Scene file: degenerate shapes are skipped and counted in one warning at the end", "[scene][scene_file]") {
  SceneText file(kCamera + kBrdf +           // 1, 2
                 "sphere 0 0 0 0\n"          // 3: no radius
                 "sphere 0 0 0 -1\n"         // 4: negative radius
                 "box 0 0 0 1 0 1\n"         // 5: flat box
                 "cylinder 0 0 0 0 0 0 1\n"  // 6: no axis
                 "cylinder 0 0 0 0 0 1 0\n"  // 7: no radius
                 "sphere 0 0 0 1\n");        // 8: the one real shape
  const Scene scene = file.load();
  REQUIRE(scene.shapes.size() == 1);
  REQUIRE(scene.material_of_shape.size() == 1);
  REQUIRE(file.warnings.size() == 1);
  REQUIRE_THAT(file.warnings[0], StartsWith(file.path + ":3,4,5,6,7: skipped 5 degenerate shapes ("));
}

// ---- errors ------------------------------------------------------------------------------------

TEST_CASE("Scene file: a value that is not a number is an error naming line, expectation and token",
          "[scene][scene_file]") {
  SceneText file(kCamera + kBrdf + "sphere 0 0 0 abc\n");
  REQUIRE_THROWS_WITH(file.load(), file.path + ":3: sphere: expected radius (a number), found 'abc'");
}

TEST_CASE("Scene file: too few values is an error saying how many were expected and found", "[scene][scene_file]") {
  SceneText sphere(kCamera + kBrdf + "sphere 0 0 0\n");
  REQUIRE_THROWS_WITH(sphere.load(),
                      sphere.path + ":3: sphere: expected 4 numbers (centre x y z, radius), found 3: radius missing");
  SceneText brdf(kCamera + "brdf 1 1 1 0 0\n");
  REQUIRE_THROWS_WITH(brdf.load(), brdf.path +
                                       ":2: brdf: expected at least 7 numbers (kd red green blue, ks red green blue, "
                                       "alpha), found 5: ks blue, alpha missing");
  SceneText camera("camera 0 0\n");
  REQUIRE_THROWS_WITH(
      camera.load(),
      camera.path + ":1: camera: expected at least 4 numbers (eye x y z, ry), found 2: eye z, ry missing");
  SceneText mesh(kCamera + "mesh\n");
  REQUIRE_THROWS_WITH(mesh.load(), mesh.path + ":2: mesh: expected a file name and 4 numbers, found 0");
}

TEST_CASE("Scene file: NaN, infinity and overflowing numbers are errors", "[scene][scene_file]") {
  for (const std::string token : {"nan", "inf", "-infinity", "1e999", "-1e999"}) {
    SceneText file(kCamera + kBrdf + "sphere 0 " + token + " 0 1\n");
    CAPTURE(token);
    REQUIRE_THROWS_WITH(file.load(),
                        file.path + ":3: sphere: expected centre y (a finite number), found '" + token + "'");
  }
  // 1e39 is a finite double but no float can hold it, and colours are floats.
  SceneText colour(kCamera + "brdf 1e39 0 0 0 0 0 1\n");
  REQUIRE_THROWS_WITH(colour.load(), StartsWith(colour.path + ":2: brdf: ") && Contains("float range"));
}

TEST_CASE("Scene file: numbers whose squares would overflow are errors at their line, 1e100 still loads",
          "[scene][scene_file]") {
  // Each of these rendered a quietly wrong picture with exit 0 before: a cylinder axis whose
  // length overflows, a sphere around the eye whose |o - c|^2 - r^2 overflows, a quaternion
  // whose norm overflows (every ray NaN).
  SceneText axis(kCamera + kBrdf + "cylinder 0 0 -5 1e160 1e160 1e160 0.5\n");
  REQUIRE_THROWS_WITH(axis.load(), StartsWith(axis.path + ":3: cylinder: expected axis x (a number of magnitude at "
                                                          "most 1e100") &&
                                       Contains("found '1e160'"));
  SceneText sphere(kCamera + kBrdf + "sphere 0 0 0 1e155\n");
  REQUIRE_THROWS_WITH(sphere.load(), StartsWith(sphere.path + ":3: sphere: ") && Contains("at most 1e100"));
  SceneText turned("camera 0 0 0 1 q 1e300 1e300 1e300 1e300\n");
  REQUIRE_THROWS_WITH(turned.load(), StartsWith(turned.path + ":1: camera: ") && Contains("at most 1e100"));
  SceneText largest(kCamera + kBrdf + "sphere 0 0 -1e100 1e100\n");
  CHECK(largest.load().shapes.size() == 1);
}

TEST_CASE("Scene file: a scene without a camera is an error at its last line", "[scene][scene_file]") {
  SceneText file(kBrdf + "sphere 0 0 0 1\n");
  REQUIRE_THROWS_WITH(file.load(), StartsWith(file.path + ":2: no camera command"));
  SceneText empty("");
  REQUIRE_THROWS_WITH(empty.load(), StartsWith(empty.path + ":0: no camera command"));
}

TEST_CASE("Scene file: an image side must be a whole number of pixels from 1 to 16384", "[scene][scene_file]") {
  for (const std::string size : {"0 100", "100 -5", "16385 100", "100 1e9", "100.5 100"}) {
    SceneText file("screen " + size + "\n" + kCamera);
    CAPTURE(size);
    REQUIRE_THROWS_WITH(file.load(), StartsWith(file.path + ":1: screen: expected "));
  }
  const Scene largest = load_text("screen 16384 1\n" + kCamera);
  REQUIRE(largest.width == 16384);
  REQUIRE(largest.height == 1);
}

TEST_CASE("Scene file: a camera ry that is not positive is an error", "[scene][scene_file]") {
  SceneText file("camera 0 0 5 0\n");
  REQUIRE_THROWS_WITH(file.load(), file.path + ":1: camera: expected ry (a positive number), found '0'");
}

TEST_CASE("Scene file: a bad orientation is an error at its line", "[scene][scene_file]") {
  SceneText file("screen 10 10\ncamera 0 0 5 0.5 x 10 w 20\n");
  REQUIRE_THROWS_WITH(file.load(), StartsWith(file.path + ":2: camera: ") && Contains("'w'"));
}

TEST_CASE("Scene file: a camera or mesh quaternion of unusable size is an error at its line, not a warning",
          "[scene][scene_file]") {
  for (const std::string q : {"q 0 0 0 0", "q 1e-200 0 0 0", "q 1e100 0 0 0"}) {
    CAPTURE(q);
    SceneText camera("screen 10 10\ncamera 0 0 5 0.5 " + q + "\n");
    REQUIRE_THROWS_WITH(camera.load(),
                        StartsWith(camera.path + ":2: camera: expected an orientation whose quaternion"));
    CHECK(camera.warnings.empty());
    SceneText mesh(kCamera + "mesh " + raycast::kTestData + "/tetrahedron.obj 0 0 0 1 " + q + "\n");
    REQUIRE_THROWS_WITH(mesh.load(), StartsWith(mesh.path + ":2: mesh: expected an orientation whose quaternion"));
  }
}

TEST_CASE("Scene file: a mesh given as the scene is refused at once, with the scene line that draws it",
          "[scene][scene_file][not_a_scene]") {
  // The bunny drew 35,339 warnings before its one error; a refusal comes without any.
  std::vector<std::string> warnings;
  const std::string bunny = RAYCAST_SOURCE_DIR "/scenes/bunny.ply";
  REQUIRE_THROWS_WITH(raycast::load_scene(bunny, warnings),
                      bunny +
                          ": this looks like a mesh file, not a scene: its first line is 'ply', the start of a PLY "
                          "file; to draw it, name it in a scene file after a camera line, as in: mesh \"" +
                          bunny + "\" 0 0 0 1");
  CHECK(warnings.empty());
  const std::string obj = raycast::kTestData + "/tetrahedron.obj";
  REQUIRE_THROWS_WITH(raycast::load_scene(obj, warnings),
                      StartsWith(obj + ": this looks like a mesh file, not a scene: 8 of its first 8 command lines "
                                       "are OBJ statements") &&
                          Contains("mesh \"" + obj + "\" 0 0 0 1"));
  const std::string x = RAYCAST_SOURCE_DIR "/scenes/cube.x";
  REQUIRE_THROWS_WITH(raycast::load_scene(x, warnings), StartsWith(x + ": this looks like a mesh file, not a scene: "
                                                                       "it starts with 'xof '"));
  SceneText crlf("ply\r\nformat ascii 1.0\r\n");
  REQUIRE_THROWS_WITH(crlf.load(), StartsWith(crlf.path + ": this looks like a mesh file"));
  CHECK(warnings.empty());
}

TEST_CASE("Scene file: a binary file, or one whose lines mostly start with no word, is refused at once",
          "[scene][scene_file][not_a_scene]") {
  std::mt19937 random(7);
  std::string bytes(1 << 20, '\0');
  for (char& c : bytes) c = char(random() & 0xff);
  const std::size_t first_nul = bytes.find('\0');
  SceneText binary(kCamera + bytes);
  REQUIRE_THROWS_WITH(binary.load(), binary.path + ": this looks like a binary file, not a scene: byte " +
                                         std::to_string(kCamera.size() + first_nul + 1) +
                                         " is a NUL, which a text file does not hold");
  CHECK(binary.warnings.empty());
  // Lines 1 and 3 start with numbers, line 2 with a word: 2 of 3, and no scene command.
  SceneText numbers("1 2 3\nfrobnicate\n-4.5 6\n");
  REQUIRE_THROWS_WITH(numbers.load(), numbers.path +
                                          ": this does not look like a scene file: 2 of its first 3 command "
                                          "lines start with no command word (line 1: '1') and none is a "
                                          "scene command (screen, camera, sphere, ...)");
  // Any scene command among the first lines, and the file is read as a scene, oddities and all.
  SceneText odd("1 2 3\n-4.5 6\n" + kCamera);
  CHECK_NOTHROW(odd.load());
  CHECK(odd.warnings.size() == 2);
}

TEST_CASE("Scene file: every scene of the repository still loads", "[scene][scene_file][not_a_scene]") {
  const std::string root = RAYCAST_SOURCE_DIR;
  for (const std::string& path :
       {root + "/scenes/testscene.scn", root + "/scenes/bunny_closeup.scn", raycast::kTestData + "/tetra_scene.scn"}) {
    CAPTURE(path);
    std::vector<std::string> warnings;
    CHECK_NOTHROW(raycast::load_scene(path, warnings));
  }
}

TEST_CASE("Scene file: a scene file that cannot be opened is an error", "[scene][scene_file]") {
  std::vector<std::string> warnings;
  const std::string missing = raycast::kTestData + "/no_such_scene.scn";
  // No line to name: the file, and the system's reason.
  REQUIRE_THROWS_WITH(raycast::load_scene(missing, warnings),
                      Equals(missing + ": cannot open the scene file: No such file or directory"));
  REQUIRE_THROWS_WITH(raycast::load_scene(raycast::kTestData, warnings),
                      Equals(raycast::kTestData + ": cannot open the scene file: not a regular file"));
}

// ---- meshes --------------------------------------------------------------------------------------

TEST_CASE("Scene file: mesh adds every triangle placed by Translate(T) Scale(S) Rotate(ORIENT)",
          "[scene][scene_file][mesh]") {
  // tetra_scene.scn: mesh tetrahedron.obj 1 2 3 2 z 90. z 90 maps (x,y,z) to (-y,x,z), so the
  // vertices (0,0,0) (1,0,0) (0,1,0) (0,0,1) go to (0,0,0) (0,1,0) (-1,0,0) (0,0,1), scaled
  // by 2 and moved by (1,2,3): (1,2,3) (1,4,3) (-1,2,3) (1,2,5).
  std::vector<std::string> warnings;
  const Scene scene = raycast::load_scene(raycast::kTestData + "/tetra_scene.scn", warnings);
  REQUIRE(warnings.empty());
  REQUIRE(scene.triangle_count == 4);
  REQUIRE(scene.shapes.size() == 4);
  REQUIRE(scene.material_of_shape == std::vector<std::size_t>(4, 0));
  Box3 box;
  for (const auto& shape : scene.shapes) box.extend(shape->bounds());
  require_box(box, Vec3(-1, 2, 3), Vec3(1, 4, 5));
}

TEST_CASE("Scene file: a mesh path resolves beside the scene file first, then in the current directory",
          "[scene][scene_file][mesh]") {
  TempFolder folder;
  // The same name in two places: a triangle near x = 0 beside the scene, near x = 5 in the
  // folder the test runs from.
  const std::string scene_path = folder.write("scenes/room.scn", kCamera + kBrdf + "mesh m.obj 0 0 0 1\n");
  const std::string beside = folder.write("scenes/m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  folder.write("m.obj", "v 5 0 0\nv 6 0 0\nv 5 1 0\nf 1 2 3\n");
  const CurrentDirectory run_from(folder.path());
  std::vector<std::string> warnings;

  REQUIRE(raycast::load_scene(scene_path, warnings).shapes[0]->bounds().min().x() == 0);
  fs::remove(beside);
  REQUIRE(raycast::load_scene(scene_path, warnings).shapes[0]->bounds().min().x() == 5);
  fs::remove(folder.path() / "m.obj");
  REQUIRE_THROWS_WITH(raycast::load_scene(scene_path, warnings),
                      StartsWith(scene_path + ":3: mesh: ") && Contains("'m.obj'"));
}

TEST_CASE("Scene file: mesh_files lists the file each mesh command read, in file order, as found",
          "[scene][scene_file][mesh]") {
  TempFolder folder;
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  // One mesh beside the scene, one only in the folder the test runs from, one by its absolute
  // path, and the first again: a name the reader found beside the scene is that folder's path.
  const std::string mesh_lines =
      "mesh beside.obj 0 0 0 1\n"
      "mesh here.obj 0 0 0 1\n"
      "mesh " +
      raycast::kTestData +
      "/tetrahedron.obj 0 0 0 1\n"
      "sphere 0 0 0 1\n"
      "mesh beside.obj 1 0 0 1\n";
  const std::string scene_path = folder.write("scenes/room.scn", kCamera + kBrdf + mesh_lines);
  const std::string beside = folder.write("scenes/beside.obj", triangle);
  folder.write("here.obj", triangle);
  const CurrentDirectory run_from(folder.path());
  std::vector<std::string> warnings;

  const Scene scene = raycast::load_scene(scene_path, warnings);
  REQUIRE(scene.meshes.size() == 4);
  CHECK_THAT(scene.mesh_files,
             Equals(std::vector<std::string>{beside, "here.obj", raycast::kTestData + "/tetrahedron.obj", beside}));
  CHECK(load_text(kCamera + "sphere 0 0 0 1\n").mesh_files.empty());
}

TEST_CASE("Scene file: a quoted mesh path may hold spaces, and escaped quotes and backslashes",
          "[scene][scene_file][mesh]") {
  TempFolder folder;
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  folder.write("path with spaces.obj", triangle);
  folder.write("a \"quoted\" \\ name.obj", triangle);
  std::vector<std::string> warnings;
  const std::string spaces = folder.write("spaces.scn", kCamera + kBrdf + "mesh \"path with spaces.obj\" 0 0 0 1\n");
  CHECK(raycast::load_scene(spaces, warnings).triangle_count == 1);
  const std::string escaped =
      folder.write("escaped.scn", kCamera + kBrdf + "mesh \"a \\\"quoted\\\" \\\\ name.obj\" 0 0 0 1 x 90\n");
  CHECK(raycast::load_scene(escaped, warnings).triangle_count == 1);
  // What quoted_file_name writes, the reader reads back.
  const std::string written = folder.write(
      "written.scn", kCamera + kBrdf + "mesh " + raycast::quoted_file_name("a \"quoted\" \\ name.obj") + " 0 0 0 1\n");
  CHECK(raycast::load_scene(written, warnings).triangle_count == 1);
  CHECK(warnings.empty());
  // Unquoted names are read as before: up to the white space, a backslash an ordinary byte.
  folder.write("back\\slash.obj", triangle);
  const std::string plain = folder.write("plain.scn", kCamera + kBrdf + "mesh back\\slash.obj 0 0 0 1\n");
  CHECK(raycast::load_scene(plain, warnings).triangle_count == 1);
}

TEST_CASE("Scene file: a badly quoted mesh path is an error at its line saying what is wrong",
          "[scene][scene_file][mesh]") {
  SceneText open_quote(kCamera + "mesh \"never closed.obj 0 0 0 1\n");
  REQUIRE_THROWS_WITH(open_quote.load(), open_quote.path +
                                             ":2: mesh: expected a closing quote after the file name "
                                             "'\"never closed.obj 0 0 0 1'");
  SceneText glued(kCamera + "mesh \"a b\"c 0 0 0 1\n");
  REQUIRE_THROWS_WITH(glued.load(), StartsWith(glued.path + ":2: mesh: expected white space after the closing quote"));
  SceneText escape(kCamera + "mesh \"a\\nb.obj\" 0 0 0 1\n");
  REQUIRE_THROWS_WITH(escape.load(), StartsWith(escape.path + ":2: mesh: expected \\\" or \\\\ after a backslash"));
  SceneText short_line(kCamera + "mesh \"a b.obj\" 0 0 0\n");
  REQUIRE_THROWS_WITH(short_line.load(), short_line.path +
                                             ":2: mesh: expected at least 4 numbers after the file name (translation "
                                             "x y z, scale), found 3: scale missing");
}

TEST_CASE("Scene file: a mesh path that is a loop of symbolic links says so", "[scene][scene_file][mesh]") {
  TempFolder folder;
  fs::create_symlink("loop2.obj", folder.path() / "loop1.obj");
  fs::create_symlink("loop1.obj", folder.path() / "loop2.obj");
  const std::string scene = folder.write("loop.scn", kCamera + "mesh loop1.obj 0 0 0 1\n");
  std::vector<std::string> warnings;
  REQUIRE_THROWS_WITH(raycast::load_scene(scene, warnings), scene + ":2: mesh: cannot read mesh '" +
                                                                (folder.path() / "loop1.obj").string() +
                                                                "': Too many levels of symbolic links");
}

TEST_CASE("Scene file: a mesh command naming a file that is not a mesh is an error at its line",
          "[scene][scene_file][mesh]") {
  SceneText itself(kCamera + kBrdf + "mesh scene.scn 0 0 0 1\n");
  REQUIRE_THROWS_WITH(itself.load(), StartsWith(itself.path + ":3: mesh: ") && Contains("scene.scn"));
  SceneText prose(kCamera + "mesh " + raycast::kTestData + "/not_a_mesh.obj 0 0 0 1\n");
  REQUIRE_THROWS_WITH(prose.load(), StartsWith(prose.path + ":2: mesh: ") && Contains("not_a_mesh.obj"));
  SceneText folder(kCamera + "mesh " + raycast::kTestData + " 0 0 0 1\n");
  REQUIRE_THROWS_WITH(folder.load(), StartsWith(folder.path + ":2: mesh: ") && Contains("not a regular file"));
}

TEST_CASE("Scene file: zero-area mesh triangles join the degenerate shapes warning", "[scene][scene_file][mesh]") {
  SceneText file(kCamera + kBrdf + "mesh " + raycast::kTestData + "/degenerate_face.obj 0 0 0 1\nsphere 0 0 0 0\n");
  const Scene scene = file.load();
  REQUIRE(scene.triangle_count == 1);
  REQUIRE(file.warnings.size() == 1);
  REQUIRE_THAT(file.warnings[0], StartsWith(file.path + ":3,4: skipped 2 degenerate shapes ("));
}

// ---- robustness --------------------------------------------------------------------------------

namespace {

// Loading either works or throws SceneError; anything else escapes and fails the test.
bool loads(const std::string& text) {
  try {
    load_text(text);
    return true;
  } catch (const SceneError&) {
    return false;
  }
}

}  // namespace

TEST_CASE("Scene file: no content makes the reader crash: it loads or throws SceneError",
          "[scene][scene_file][robustness]") {
  std::mt19937 random(20240601);  // fixed seed: the same garbage every run
  SECTION("random bytes") {
    for (int i = 0; i < 20; ++i) {
      std::string bytes(4096, '\0');
      for (char& c : bytes) c = static_cast<char>(random() & 0xff);
      REQUIRE_FALSE(loads(bytes));  // no camera command among random bytes
      CHECK_NOTHROW(loads(kCamera + bytes));
    }
  }
  SECTION("very long lines") {
    REQUIRE(loads(kCamera + std::string(1 << 20, 'x') + "\n"));  // one unknown command
    std::string numbers = "sphere";
    for (int i = 0; i < 200000; ++i) numbers += " 1";
    REQUIRE(loads(kCamera + kBrdf + numbers + "\n"));  // extra values, ignored
    REQUIRE(loads(kCamera + std::string(1 << 20, ' ') + "\n"));
  }
  SECTION("huge, tiny and odd numbers") {
    for (const std::string token : {"1e308", "-1e308", "1e-400", "0x1p1023", "1e99999999999", "nan(1)", "infinity",
                                    "-0", "+5", ".", "-", "e5", "0x", "1e", "\x01"}) {
      CAPTURE(token);
      CHECK_NOTHROW(loads(kCamera + kBrdf + "sphere " + token + " 0 0 1\n"));
      CHECK_NOTHROW(loads("screen " + token + " 10\n" + kCamera));
      CHECK_NOTHROW(loads("camera 0 0 0 1 a " + token + " 1 " + token + " 0\n"));
      CHECK_NOTHROW(loads(kCamera + "brdf " + token + " 0 0 0 0 0 " + token + " 1 1 1 " + token + "\n"));
      CHECK_NOTHROW(loads(kCamera + "mesh " + raycast::kTestData + "/tetrahedron.obj 0 0 0 " + token + " q " + token +
                          " 0 0 0\n"));
    }
  }
  SECTION("a mesh command pointing at non-meshes") {
    for (const std::string file : {"scene.scn", "/dev/null", "/dev/zero", "/", "\x01\x02", "."}) {
      CAPTURE(file);
      REQUIRE_FALSE(loads(kCamera + "mesh " + file + " 0 0 0 1\n"));
    }
    REQUIRE_FALSE(loads(kCamera + "mesh " + std::string("a\0b", 3) + " 0 0 0 1\n"));
  }
  SECTION("random lines of plausible tokens") {
    const std::vector<std::string> pool = {"screen",
                                           "camera",
                                           "ambient",
                                           "brdf",
                                           "light",
                                           "sphere",
                                           "box",
                                           "cylinder",
                                           "mesh",
                                           "#",
                                           "x",
                                           "y",
                                           "z",
                                           "q",
                                           "a",
                                           "0",
                                           "1",
                                           "-1",
                                           "0.5",
                                           "1e999",
                                           "nan",
                                           "2.9b",
                                           "abc",
                                           "16385",
                                           raycast::kTestData + "/tetrahedron.obj",
                                           raycast::kTestData + "/not_a_mesh.obj",
                                           "scene.scn",
                                           "\xff\xfe",
                                           ""};
    std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1), length(0, 12);
    int loaded = 0;
    for (int scene = 0; scene < 300; ++scene) {
      std::string text = scene % 2 ? kCamera : "";
      for (int line = 0; line < 8; ++line) {
        const std::size_t count = length(random);
        for (std::size_t t = 0; t < count; ++t) text += pool[pick(random)] + " ";
        text += "\n";
      }
      CAPTURE(text);
      bool ok = false;
      CHECK_NOTHROW(ok = loads(text));
      loaded += ok;
    }
    REQUIRE(loaded > 0);  // the fuzz reaches scenes that load, not only early errors
  }
}

TEST_CASE("Scene file: the same kind of warning on many lines is one warning listing the lines",
          "[scene][scene_file]") {
  std::string text = kCamera + kBrdf;                                                     // lines 1 and 2
  for (int i = 0; i < 13; ++i) text += "sphere " + std::to_string(3 * i) + " 0 0 1 0\n";  // lines 3..15: an extra 0
  text += "sphere 0 9 0 2.5x\n";                                                          // line 16: another kind
  SceneText file(text);
  const Scene scene = file.load();
  REQUIRE(scene.shapes.size() == 14);
  REQUIRE(file.warnings.size() == 2);
  CHECK(file.warnings[0] == file.path + ":3,4,5,6,7,8,9,10,11,12,...: sphere: ignored extra values '0' " +
                                "(and the like on 12 more lines)");
  CHECK_THAT(file.warnings[1], StartsWith(file.path + ":16: sphere: read '2.5x' as 2.5"));
}

TEST_CASE("Scene file: past 20 warnings only their count is printed, so the line after them stays in sight",
          "[scene][scene_file][warnings]") {
  std::vector<std::string> warnings;
  for (int i = 1; i <= 25; ++i)
    warnings.push_back("s.scn:" + std::to_string(i) + ": unknown command 'x" + std::to_string(i) + "' skipped");
  std::string expected;
  for (int i = 1; i <= 20; ++i) expected += "warning: " + warnings[i - 1] + "\n";
  CHECK(raycast::warning_lines(warnings, false) == expected + "warning: ... and 5 more warnings\n");
  CHECK_THAT(raycast::warning_lines(warnings, true),
             StartsWith("raycast: error (--strict): s.scn:1: ") &&
                 Contains("\nraycast: error (--strict): s.scn:20: ") &&
                 Catch::EndsWith("\nraycast: error (--strict): ... and 5 more warnings\n") && !Contains("s.scn:21:"));
  warnings.resize(21);
  CHECK_THAT(raycast::warning_lines(warnings, false),
             Catch::EndsWith("s.scn:20: unknown command 'x20' skipped\nwarning: ... and 1 more warning\n"));
  warnings.resize(20);
  CHECK(raycast::warning_lines(warnings, false) == expected);
}
