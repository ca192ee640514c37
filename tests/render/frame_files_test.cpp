// render_record and add_frame_files: what --write and p put in a folder. Each file is read back
// by hand: the PFM header and its rows bottom row first, the PNG's size from its IHDR chunk and
// its pixels top row first, the cost channels, and render.json's size. render.json's keys are
// checked in json_output_test.cpp.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/image_io.h"
#include "core/output_folder.h"
#include "folder_names.h"
#include "render/frame_files.h"
#include "temp_dir.h"
#include "test_scenes.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A 3 x 2 frame whose pixels all hit, each with its own values: depth 10 y + x + 1, so that
// the file's order of rows can be told.
Frame numbered_frame(bool with_cost) {
  Frame frame;
  frame.resize(3, 2, with_cost);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      const std::size_t i = frame.index(x, y);
      frame.hit[i] = 1;
      frame.depth[i] = float(10 * y + x + 1);
      frame.diffuse[i] = Vec3f(0.1f * float(x), 0.5f, float(y));
      frame.normal[i] = Vec3f(0, 0, 1);
      if (with_cost) frame.cost[i] = RayCost{std::uint32_t(x), std::uint32_t(y + 1), float(100 * (x + 1))};
    }
  return frame;
}

RenderRecord record_for_frame() {
  RenderRecord record;
  record.scene = "frame.scn";
  record.shapes = 2;
  record.accel = AccelKind::kLinear;
  return record;
}

// The frame's files, committed into a fresh folder named after the test.
fs::path written(const std::string& name, const Frame& frame, const RenderRecord& record) {
  const fs::path dir = fresh_temp_dir("raycast_frame_files", name) / "out";
  OutputFolder folder(dir.string());
  add_frame_files(folder, frame, DepthRange{}, record);
  folder.commit();
  return dir;
}

// The floats of a little-endian PFM file after its three header lines.
std::vector<float> pfm_floats(const std::string& bytes, std::size_t header_size) {
  std::vector<float> values((bytes.size() - header_size) / sizeof(float));
  std::memcpy(values.data(), bytes.data() + header_size, values.size() * sizeof(float));
  return values;
}

// A PNG's width and height: the first two big-endian words of its IHDR chunk, at bytes 16 to 23.
std::pair<long, long> png_size(const std::string& bytes) {
  const auto word = [&](std::size_t at) {
    long value = 0;
    for (std::size_t i = 0; i < 4; ++i) value = value * 256 + static_cast<unsigned char>(bytes[at + i]);
    return value;
  };
  return {word(16), word(20)};
}

}  // namespace

TEST_CASE("Frame files: render_record takes the scene's path and counts, the view, the accelerator and the stats",
          "[render][frame_files]") {
  const Scene scene = load_text("frame_files_record", kSmallScene);
  Camera camera;
  camera.eye = Vec3(1, 2, 3);
  camera.ry = 0.25;
  RenderStats stats;
  stats.render_ms = 12.5;
  stats.rays = 64 * 48;
  stats.threads = 2;
  stats.threads_requested = 4;
  const RenderRecord record = render_record(scene, camera, AccelKind::kBvh, 3.5, stats);
  CHECK(record.scene == scene.path);
  CHECK(record.shapes == 3);  // kSmallScene: two spheres and a box
  CHECK(record.triangles == 0);
  CHECK(record.camera.eye == Vec3(1, 2, 3));
  CHECK(record.camera.ry == 0.25);
  CHECK(record.accel == AccelKind::kBvh);
  CHECK(record.build_ms == 3.5);
  CHECK(record.stats.render_ms == 12.5);
  CHECK(record.stats.rays == 64 * 48);
  CHECK(record.stats.threads == 2);
  CHECK(record.stats.threads_requested == 4);
  CHECK_FALSE(record.cost);  // a cost pass is added by whoever made one
  CHECK(record.cost_pass_ms == 0);
}

TEST_CASE("Frame files: a frame without a cost pass gives four PNG, four PFM and render.json, nothing else",
          "[render][frame_files]") {
  const fs::path dir = written("plain", numbered_frame(false), record_for_frame());
  CHECK(visible_names_in(dir) == std::set<std::string>{"diffuse.png", "depth.png", "normal.png", "id.png",
                                                       "diffuse.pfm", "depth.pfm", "normal.pfm", "id.pfm",
                                                       "render.json"});
  fs::remove_all(dir.parent_path());
}

TEST_CASE("Frame files: depth.pfm holds the depths bottom row first, diffuse.pfm RGB per pixel",
          "[render][frame_files]") {
  const Frame frame = numbered_frame(false);
  const fs::path dir = written("pfm", frame, record_for_frame());
  const std::string depth = bytes_of(dir / "depth.pfm");
  const std::string depth_header = "Pf\n3 2\n-1.0\n";  // grey, 3 x 2, little-endian
  REQUIRE(depth.compare(0, depth_header.size(), depth_header) == 0);
  REQUIRE(depth.size() == depth_header.size() + 6 * sizeof(float));
  // The bottom row (y = 0: 1 2 3) comes first, as the format stores it.
  CHECK(pfm_floats(depth, depth_header.size()) == std::vector<float>{1, 2, 3, 11, 12, 13});

  const std::string diffuse = bytes_of(dir / "diffuse.pfm");
  const std::string diffuse_header = "PF\n3 2\n-1.0\n";
  REQUIRE(diffuse.compare(0, diffuse_header.size(), diffuse_header) == 0);
  const std::vector<float> rgb = pfm_floats(diffuse, diffuse_header.size());
  REQUIRE(rgb.size() == 18);
  CHECK(std::vector<float>(rgb.begin() + 3, rgb.begin() + 6) == std::vector<float>{0.1f, 0.5f, 0.0f});  // (1, 0)
  CHECK(std::vector<float>(rgb.begin() + 15, rgb.end()) == std::vector<float>{0.2f, 0.5f, 1.0f});       // (2, 1)
  fs::remove_all(dir.parent_path());
}

TEST_CASE("Frame files: each PNG is the frame's size and shows its top row first", "[render][frame_files]") {
  const Frame frame = numbered_frame(false);
  const fs::path dir = written("png", frame, record_for_frame());
  for (const char* name : {"diffuse.png", "depth.png", "normal.png"}) {
    INFO(name);
    CHECK(png_size(bytes_of(dir / name)) == std::pair<long, long>{3, 2});
  }
  const ByteImage diffuse = read_png((dir / "diffuse.png").string());
  REQUIRE(diffuse.channels == 3);
  // The first pixel is the top left, (0, 1): colour (0, 0.5, 1); the fourth the bottom left, (0, 0).
  CHECK(std::vector<int>(diffuse.values.begin(), diffuse.values.begin() + 3) == std::vector<int>{0, 128, 255});
  CHECK(std::vector<int>(diffuse.values.begin() + 9, diffuse.values.begin() + 12) == std::vector<int>{0, 128, 0});
  // Depth 11 at (0, 1) is past the default far end, 9: white; 1 at (0, 0) is nearer than 5: black.
  const ByteImage depth = read_png((dir / "depth.png").string());
  CHECK(int(depth.values[0]) == 255);
  CHECK(int(depth.values[9]) == 0);
  fs::remove_all(dir.parent_path());
}

TEST_CASE("Frame files: a cost pass adds cost.png and cost.pfm, whose channels are box tests, shape tests and ns",
          "[render][frame_files]") {
  Frame frame = numbered_frame(true);
  frame.cost_counted = true;
  const fs::path dir = written("cost", frame, record_for_frame());
  CHECK(visible_names_in(dir).count("cost.png") == 1);
  REQUIRE(visible_names_in(dir).count("cost.pfm") == 1);
  const std::string cost = bytes_of(dir / "cost.pfm");
  const std::string header = "PF\n3 2\n-1.0\n";
  REQUIRE(cost.compare(0, header.size(), header) == 0);
  const std::vector<float> channels = pfm_floats(cost, header.size());
  REQUIRE(channels.size() == 18);
  // Pixel (0, 0): 0 box tests, 1 shape test, 100 ns; pixel (2, 1): 2, 2, 300.
  CHECK(std::vector<float>(channels.begin(), channels.begin() + 3) == std::vector<float>{0, 1, 100});
  CHECK(std::vector<float>(channels.begin() + 15, channels.end()) == std::vector<float>{2, 2, 300});
  CHECK(png_size(bytes_of(dir / "cost.png")) == std::pair<long, long>{3, 2});
  // Counted: the image shows tests. Pixel (0, 0) made 1 test, the scale's start: Turbo's first entry.
  const ByteImage image = read_png((dir / "cost.png").string());
  const std::size_t bottom_left = 3 * 3;
  CHECK(std::vector<int>(image.values.begin() + bottom_left, image.values.begin() + bottom_left + 3) ==
        std::vector<int>{kTurbo[0][0], kTurbo[0][1], kTurbo[0][2]});
  fs::remove_all(dir.parent_path());
}

TEST_CASE("Frame files: a cost that is not one per pixel writes no cost files", "[render][frame_files]") {
  Frame frame = numbered_frame(false);
  frame.cost.resize(2);  // a pass that stopped early, say: not an image
  const fs::path dir = written("partial_cost", frame, record_for_frame());
  CHECK(visible_names_in(dir).count("cost.png") == 0);
  CHECK(visible_names_in(dir).count("cost.pfm") == 0);
  fs::remove_all(dir.parent_path());
}

TEST_CASE("Frame files: render.json is one line of JSON with the frame's size, ended by a newline",
          "[render][frame_files]") {
  RenderRecord record = record_for_frame();
  record.stats.render_ms = 4;
  record.stats.rays = 6;
  const fs::path dir = written("json", numbered_frame(false), record);
  const std::string text = bytes_of(dir / "render.json");
  REQUIRE_FALSE(text.empty());
  CHECK(text.back() == '\n');
  CHECK(text.find('\n') == text.size() - 1);  // one line
  const nlohmann::json json = nlohmann::json::parse(text);
  CHECK(json.at("width") == 3);
  CHECK(json.at("height") == 2);
  CHECK(json.at("accel") == "linear");
  CHECK(json.at("rays_per_s") == 1500.0);  // 6 rays in 4 ms
  record.hit_t = hit_depth_span(numbered_frame(false));
  record.depth_png = DepthRange{};
  CHECK(text == render_json(record, 3, 2) + "\n");
  fs::remove_all(dir.parent_path());
}
