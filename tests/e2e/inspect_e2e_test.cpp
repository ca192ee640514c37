// raycast --inspect X,Y end to end: the walk in inspect.json against the files the same render
// writes beside it (the pixel's box and shape tests in cost.pfm, its t in depth.pfm, its shape
// in id.pfm, its normal in normal.pfm), for every structure, with --write and --headless; what
// it prints; the output folder's rules for it; and its usage errors, before anything is written.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "accel/accel_kinds.h"
#include "core/image_io.h"
#include "folder_names.h"
#include "run_raycast.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

// The upper half of the view is a wall and the lower half has none, so that a pixel counted from
// the bottom instead of the top would name another shape or a miss; spheres of several depths,
// a cylinder and a mesh give the trees some levels.
fs::path inspect_scene(const fs::path& dir) {
  std::string text = "screen 40 30\ncamera 0.05 0.03 9 0.45\nbrdf 0.7 0.5 0.3 0 0 0 1\n";
  text += "box -8 0.5 -2.5 16 6 0.5\nsphere 0 0 -1 0.6\ncylinder 2.3 1.2 -1 0 0.4 0.6 0.3\n";
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      text += "sphere " + std::to_string(-2.4 + 1.6 * i) + ' ' + std::to_string(-2.2 + 1.2 * j) + ' ' +
              std::to_string((i + j) % 3 * 0.7 - 1) + " 0.5\n";
  text += "mesh " RAYCAST_SOURCE_DIR "/scenes/octahedron.obj -1.6 1.8 0 0.8 x 20\n";
  write_text(dir / "inspect.scn", text);
  return dir / "inspect.scn";
}

std::string quoted_path(const fs::path& path) { return "'" + path.string() + "'"; }

nlohmann::json inspect_json_in(const fs::path& out) { return nlohmann::json::parse(read_text(out / "inspect.json")); }

// The value of pixel (x, y), y from the top, channel c, in a PFM read bottom row first.
float pfm_value(const FloatImage& image, int x, int y, int c) {
  return image.values[(std::size_t(image.height - 1 - y) * image.width + x) * image.channels + c];
}

struct StepTally {
  long long boxes = 0, shapes = 0;
};

StepTally tally_steps(const nlohmann::json& inspection) {
  StepTally tally;
  for (const nlohmann::json& step : inspection.at("steps"))
    (step.at("kind") == "box" ? tally.boxes : tally.shapes) += 1;
  return tally;
}

// inspect.json in out against the render's own files beside it, at pixel (x, y). Returns
// whether the ray hit something.
bool check_inspection_against_files(const fs::path& out, const std::string& accel, int x, int y) {
  const nlohmann::json inspection = inspect_json_in(out);
  const FloatImage depth = read_pfm((out / "depth.pfm").string());
  const FloatImage id = read_pfm((out / "id.pfm").string());
  const FloatImage normal = read_pfm((out / "normal.pfm").string());
  const FloatImage cost = read_pfm((out / "cost.pfm").string());
  REQUIRE(cost.channels == 3);
  CHECK(inspection.at("pixel") == nlohmann::json::array({x, y}));
  CHECK(inspection.at("accel") == accel);
  CHECK(nlohmann::json::parse(read_text(out / "render.json")).at("accel") == accel);
  CHECK(inspection.at("steps_known") == true);
  CHECK(inspection.at("box_tests").get<double>() == pfm_value(cost, x, y, 0));
  CHECK(inspection.at("shape_tests").get<double>() == pfm_value(cost, x, y, 1));
  const StepTally tally = tally_steps(inspection);
  CHECK(tally.boxes == inspection.at("box_tests").get<long long>());
  CHECK(tally.shapes == inspection.at("shape_tests").get<long long>());
  const nlohmann::json& hit = inspection.at("hit");
  if (pfm_value(id, x, y, 0) < 0) {
    CHECK(hit.is_null());
    CHECK(pfm_value(depth, x, y, 0) == 0.0f);
    return false;
  }
  REQUIRE(hit.is_object());
  CHECK(hit.at("shape").get<double>() == pfm_value(id, x, y, 0));
  CHECK(float(hit.at("t").get<double>()) == pfm_value(depth, x, y, 0));
  for (int c = 0; c < 3; ++c) CHECK(float(hit.at("normal")[c].get<double>()) == pfm_value(normal, x, y, c));
  return true;
}

}  // namespace

TEST_CASE("raycast --inspect: the walk's counts, t, shape and normal are the render's at that pixel, for each tree",
          "[e2e][inspect]") {
  const fs::path dir = fresh_temp_dir("raycast_inspect", "files");
  const fs::path scene = inspect_scene(dir);
  // The centre, the wall's top corners, the empty bottom corners, between the spheres.
  const std::vector<std::pair<int, int>> pixels = {{20, 15}, {3, 2}, {37, 1}, {0, 29}, {39, 28}, {12, 21}, {28, 8}};
  for (const char* accel : {"linear", "kdbvh", "bvh"}) {
    int hits = 0;
    for (const auto& [x, y] : pixels) {
      const std::string pixel = std::to_string(x) + "," + std::to_string(y);
      INFO(accel << " pixel " << pixel);
      const fs::path out = dir / (std::string(accel) + "_" + std::to_string(x) + "_" + std::to_string(y));
      const RunResult run = run_raycast(
          quoted_path(scene) + " --accel " + accel + " --inspect " + pixel + " --write " + quoted_path(out), dir);
      INFO(run.err);
      REQUIRE(run.status == 0);
      hits += check_inspection_against_files(out, accel, x, y);
      // The table's first line says which walk it is.
      CHECK(run.out.find(std::string(accel) + ", pixel " + std::to_string(x) + ", " + std::to_string(y) + ": ") !=
            std::string::npos);
    }
    CHECK(hits >= 3);
    CHECK(hits < int(pixels.size()));
  }
  fs::remove_all(dir);
}

TEST_CASE("raycast --inspect: the linear list's walk is every shape once, in scene order", "[e2e][inspect]") {
  const fs::path dir = fresh_temp_dir("raycast_inspect", "linear");
  const fs::path out = dir / "out";
  const RunResult run = run_raycast(
      quoted_path(inspect_scene(dir)) + " --accel linear --inspect 20,15 --quiet --write " + quoted_path(out), dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  const nlohmann::json inspection = inspect_json_in(out);
  const std::size_t shapes = nlohmann::json::parse(read_text(out / "render.json")).at("shapes");
  REQUIRE(inspection.at("steps").size() == shapes);
  for (std::size_t i = 0; i < shapes; ++i) {
    CHECK(inspection.at("steps")[i].at("kind") == "shape");
    CHECK(inspection.at("steps")[i].at("shape") == i);
  }
  CHECK(inspection.at("box_tests") == 0);
  fs::remove_all(dir);
}

TEST_CASE("raycast --inspect: the default scene at a small --size, with its mesh", "[e2e][inspect]") {
  const fs::path dir = fresh_temp_dir("raycast_inspect", "testscene");
  for (const char* accel : {"kdbvh", "bvh"}) {
    INFO(accel);
    const fs::path out = dir / accel;
    const RunResult run = run_raycast(
        "--size 48x36 --quiet --accel " + std::string(accel) + " --inspect 21,17 --write " + quoted_path(out), dir);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK(check_inspection_against_files(out, accel, 21, 17));
  }
  fs::remove_all(dir);
}

#ifdef RAYCAST_HAVE_EMBREE
TEST_CASE("raycast --inspect: Embree tells no steps and no counts, only its hit", "[e2e][inspect][embree]") {
  const fs::path dir = fresh_temp_dir("raycast_inspect", "embree");
  const fs::path out = dir / "out";
  const RunResult run =
      run_raycast(quoted_path(inspect_scene(dir)) + " --accel embree --inspect 20,15 --write " + quoted_path(out), dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  const nlohmann::json inspection = inspect_json_in(out);
  CHECK(inspection.at("accel") == "embree");
  CHECK(inspection.at("steps_known") == false);
  CHECK(inspection.at("steps") == nlohmann::json::array());
  CHECK(inspection.at("box_tests").is_null());
  CHECK(inspection.at("shape_tests").is_null());
  const FloatImage id = read_pfm((out / "id.pfm").string());
  REQUIRE(inspection.at("hit").is_object());
  CHECK(inspection.at("hit").at("shape").get<double>() == pfm_value(id, 20, 15, 0));
  CHECK(run.out.find("embree cannot tell its steps") != std::string::npos);
  fs::remove_all(dir);
}
#endif

TEST_CASE("raycast --headless --inspect: the walk of the view and structure the keys left",
          "[e2e][inspect][headless]") {
  const fs::path dir = fresh_temp_dir("raycast_inspect", "headless");
  const fs::path out = dir / "out";
  // b: from the default kdbvh to the next structure of the table, the bvh.
  const RunResult run = run_raycast(
      quoted_path(inspect_scene(dir)) + " --headless --keys b --inspect 3,2 --write " + quoted_path(out), dir);
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(nlohmann::json::parse(read_text(out / "window.json")).at("accel") == "bvh");
  CHECK(check_inspection_against_files(out, "bvh", 3, 2));
  CHECK(fs::exists(out / "window-diffuse.png"));
  CHECK(run.out.find("bvh, pixel 3, 2: ") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("raycast --headless --inspect: window-*.png show the walk over the picture dimmed to 40%",
          "[e2e][inspect][headless]") {
  const fs::path dir = fresh_temp_dir("raycast_inspect", "headless_drawn");
  const fs::path scene = inspect_scene(dir);
  const RunResult plain =
      run_raycast(quoted_path(scene) + " --headless --accel bvh --write " + quoted_path(dir / "plain"), dir);
  const RunResult drawn = run_raycast(
      quoted_path(scene) + " --headless --accel bvh --inspect 20,15 --write " + quoted_path(dir / "drawn"), dir);
  INFO(plain.err << drawn.err);
  REQUIRE(plain.status == 0);
  REQUIRE(drawn.status == 0);
  for (const char* mode : {"diffuse", "depth"}) {
    INFO(mode);
    const ByteImage before = read_png((dir / "plain" / ("window-" + std::string(mode) + ".png")).string());
    const ByteImage after = read_png((dir / "drawn" / ("window-" + std::string(mode) + ".png")).string());
    REQUIRE(before.width == after.width);
    REQUIRE(before.height == after.height);
    REQUIRE(before.channels == after.channels);
    // Away from the walk's lines each lit channel is 0.4 of the plain window's (within a
    // rounding); the lines are where it is not. (Black stays black either way: not counted.)
    std::size_t lit = 0, dimmed = 0, drawn_over = 0;
    for (std::size_t i = 0; i < before.values.size(); ++i) {
      if (before.values[i] < 10) continue;
      ++lit;
      (std::abs(after.values[i] - 0.4 * before.values[i]) <= 1.0 ? dimmed : drawn_over) += 1;
    }
    CHECK(lit > before.values.size() / 4);
    CHECK(dimmed > lit * 7 / 10);
    CHECK(drawn_over > 0);
  }
  fs::remove_all(dir);
}

TEST_CASE("raycast --inspect: --quiet prints no table, and inspect.json is still written", "[e2e][inspect]") {
  const fs::path dir = fresh_temp_dir("raycast_inspect", "quiet");
  const fs::path scene = inspect_scene(dir);
  const RunResult loud =
      run_raycast(quoted_path(scene) + " --accel bvh --inspect 20,15 --write " + quoted_path(dir / "loud"), dir);
  REQUIRE(loud.status == 0);
  CHECK(loud.out.find("bvh, pixel 20, 15: ") != std::string::npos);
  CHECK(loud.out.find("outcome") != std::string::npos);  // the table's heading
  const RunResult quiet = run_raycast(
      quoted_path(scene) + " --accel bvh --inspect 20,15 --quiet --write " + quoted_path(dir / "quiet"), dir);
  REQUIRE(quiet.status == 0);
  CHECK(quiet.out.empty());
  CHECK(fs::exists(dir / "quiet" / "inspect.json"));
  fs::remove_all(dir);
}

TEST_CASE("raycast --inspect: inspect.json joins the folder's set, and a file raycast did not write stays",
          "[e2e][inspect][output]") {
  const fs::path dir = fresh_temp_dir("raycast_inspect", "folder");
  const fs::path scene = inspect_scene(dir);
  const fs::path out = dir / "out";
  fs::create_directories(out / "mine");
  write_text(out / "notes.txt", "a student's notes");
  const std::string write = quoted_path(scene) + " --quiet --write " + quoted_path(out);
  REQUIRE(run_raycast(write + " --inspect 3,2", dir).status == 0);
  CHECK(visible_names_in(out).count("inspect.json") == 1);
  CHECK(read_text(out / "notes.txt") == "a student's notes");
  CHECK(fs::is_directory(out / "mine"));

  // A render without --inspect replaces the whole set: no inspect.json of another render stays.
  REQUIRE(run_raycast(write, dir).status == 0);
  CHECK(visible_names_in(out).count("inspect.json") == 0);
  CHECK(fs::exists(out / "render.json"));
  CHECK(read_text(out / "notes.txt") == "a student's notes");

  // An inspect.json of the user's own is kept, and the write fails naming it.
  write_text(out / "inspect.json", "my own");
  const std::set<std::string> before = visible_names_in(out);
  const RunResult refused = run_raycast(write + " --inspect 3,2", dir);
  CHECK(refused.status == 1);
  CHECK(refused.err.find("inspect.json") != std::string::npos);
  CHECK(read_text(out / "inspect.json") == "my own");
  CHECK(visible_names_in(out) == before);
  fs::remove_all(dir);
}

TEST_CASE("raycast --inspect: a bad pixel or a missing companion exits 2 before anything is written",
          "[e2e][inspect][errors]") {
  const fs::path dir = fresh_temp_dir("raycast_inspect", "errors");
  const std::string scene = quoted_path(inspect_scene(dir));
  const std::string out = quoted_path(dir / "out");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {" --inspect 3,2", "--inspect: only goes with --write DIR or --headless"},
      {" --inspect 3,2 --time 1 --write " + out,
       "--inspect: only goes with --write DIR or --headless, not with --time P"},
      {" --inspect 3 --write " + out, "--inspect: expected the pixel as X,Y"},
      {" --inspect 40,0 --write " + out,
       "--inspect: pixel 40,0 is outside the 40x30 image (x from 0 to 39, y from 0 to 29); the size is the scene's "
       "screen line"},
      {" --inspect 0,30 --headless --write " + out, "--inspect: pixel 0,30 is outside the 40x30 image"},
      {" --size 20x10 --inspect 25,5 --write " + out,
       "--inspect: pixel 25,5 is outside the 20x10 image (x from 0 to 19, y from 0 to 9); the size is --size's"},
  };
  for (const auto& [arguments, message] : cases) {
    INFO(arguments);
    const RunResult run = run_raycast(scene + arguments, dir);
    CHECK(run.status == 2);
    CHECK(run.err.find("raycast: " + message) == 0);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  // Inside a --size larger than the scene's screen is inside.
  const RunResult larger = run_raycast(scene + " --size 80x60 --quiet --inspect 70,50 --write " + out, dir);
  CHECK(larger.status == 0);
  CHECK(inspect_json_in(dir / "out").at("pixel") == nlohmann::json::array({70, 50}));
  fs::remove_all(dir);
}
