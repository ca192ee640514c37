// render.json and `--time --json` from hand-made records: every key, in order, with the values
// worked out by hand; numbers that read back exactly; null where JSON has no number.
#include <catch2/catch.hpp>

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/frame_files.h"
#include "render/timing.h"

using namespace raycast;
using nlohmann::ordered_json;

namespace {

std::vector<std::string> keys_of(const ordered_json& object) {
  std::vector<std::string> keys;
  for (const auto& item : object.items()) keys.push_back(item.key());
  return keys;
}

RenderRecord seven_shapes() {
  RenderRecord record;
  record.scene = "scenes/a \"quoted\" \\ name.scn";  // a quote and a backslash must be escaped
  record.shapes = 7;
  record.triangles = 4;
  record.accel = AccelKind::kKdBvh;
  record.camera.eye = Vec3(0.5, -6.6, 2.6);
  record.camera.ry = 0.32;
  record.camera.orientation = Quat(0.9, 0.1, 0, -0.25);
  record.build_ms = 1.25;
  record.stats.render_ms = 250;
  record.stats.rays = 80 * 60;
  record.stats.threads = 3;
  record.stats.threads_requested = 5;  // an image of 3 rows, say: one thread per row
  return record;
}

TimingResult two_passes() {
  TimingResult result;
  result.scene = "two.scn";
  result.width = 32;
  result.height = 24;
  result.threads = 2;
  result.columns = {TimedAccel{AccelKind::kLinear, {10, 14}, 0.5}, TimedAccel{AccelKind::kKdBvh, {2, 3}, 1.5}};
  return result;
}

}  // namespace

TEST_CASE("render.json: every key in order, with the record's values", "[json][render]") {
  const std::string text = render_json(seven_shapes(), 80, 60);
  CHECK(text.front() == '{');
  CHECK(text.back() == '}');  // the file adds its own newline
  const ordered_json json = ordered_json::parse(text);
  CHECK(keys_of(json) == std::vector<std::string>{"scene", "width", "height", "camera", "screen", "accel", "threads",
                                                  "threads_requested", "shapes", "triangles", "build_ms", "render_ms",
                                                  "rays_per_s", "hit_t_min", "hit_t_max", "depth_png_near",
                                                  "depth_png_far", "depth_range_auto"});
  // As scene file lines: the quaternion is written as q W X Y Z, the screen is the image's.
  CHECK(json.at("camera") == "camera 0.5 -6.6 2.6 0.32 q 0.9 0.1 0 -0.25");
  CHECK(json.at("screen") == "screen 80 60");
  CHECK(json.at("scene") == "scenes/a \"quoted\" \\\\ name.scn");  // the backslash doubled (file_name_text)
  CHECK(json.at("accel") == "kdbvh");
  for (const char* key : {"width", "height", "threads", "threads_requested", "shapes", "triangles"}) {
    INFO(key);
    CHECK(json.at(key).is_number_integer());
  }
  CHECK(json.at("width") == 80);
  CHECK(json.at("height") == 60);
  CHECK(json.at("threads") == 3);
  CHECK(json.at("threads_requested") == 5);
  CHECK(json.at("shapes") == 7);
  CHECK(json.at("triangles") == 4);
  CHECK(json.at("build_ms") == 1.25);
  CHECK(json.at("render_ms") == 250.0);
  CHECK(json.at("rays_per_s") == 19200.0);  // 4800 rays in a quarter of a second
}

TEST_CASE("render.json: a cost pass adds its time, the mean and largest tests and ns per ray, null counts for Embree",
          "[json][render][cost]") {
  RenderRecord record = seven_shapes();
  CostSummary cost;
  cost.box_tests_mean = 12.5;
  cost.shape_tests_mean = 1.25;
  cost.box_tests_max = 40;
  cost.shape_tests_max = 8;
  cost.ns_mean = 150;
  cost.ns_max = 900;
  record.cost = cost;
  record.cost_counted = true;
  record.cost_pass_ms = 750;
  const ordered_json json = ordered_json::parse(render_json(record, 80, 60));
  const std::vector<std::string> keys = keys_of(json);
  const std::vector<std::string> cost_keys(keys.end() - 7, keys.end());
  CHECK(cost_keys == std::vector<std::string>{"cost_pass_ms", "box_tests_per_ray", "shape_tests_per_ray",
                                              "box_tests_per_ray_max", "shape_tests_per_ray_max", "ns_per_ray",
                                              "ns_per_ray_max"});
  CHECK(json.at("cost_pass_ms") == 750.0);
  CHECK(json.at("box_tests_per_ray") == 12.5);
  CHECK(json.at("shape_tests_per_ray") == 1.25);
  CHECK(json.at("box_tests_per_ray_max") == 40);
  CHECK(json.at("box_tests_per_ray_max").is_number_integer());
  CHECK(json.at("shape_tests_per_ray_max") == 8);
  CHECK(json.at("ns_per_ray") == 150.0);
  CHECK(json.at("ns_per_ray_max") == 900.0);
  record.cost_counted = false;  // Embree: timed, not counted
  const ordered_json embree = ordered_json::parse(render_json(record, 80, 60));
  CHECK(embree.at("box_tests_per_ray").is_null());
  CHECK(embree.at("shape_tests_per_ray_max").is_null());
  CHECK(embree.at("ns_per_ray") == 150.0);
}

TEST_CASE("render.json: a non-finite time is written as null", "[json][render]") {
  RenderRecord record = seven_shapes();
  record.build_ms = std::numeric_limits<double>::quiet_NaN();
  record.stats.render_ms = std::numeric_limits<double>::infinity();
  const std::string text = render_json(record, 80, 60);
  CHECK(text.find("nan") == std::string::npos);
  CHECK(text.find("inf") == std::string::npos);
  const ordered_json json = ordered_json::parse(text);
  CHECK(json.at("build_ms").is_null());
  CHECK(json.at("render_ms").is_null());
  CHECK(json.at("rays_per_s") == 0.0);  // 4800 rays in an infinite time
}

TEST_CASE("render.json: doubles are the shortest text that reads back exactly", "[json][render]") {
  RenderRecord record = seven_shapes();
  record.build_ms = 0.1 + 0.2;  // 0.30000000000000004: 17 digits are needed
  record.stats.render_ms = 1.0 / 3.0;
  const std::string text = render_json(record, 80, 60);
  CHECK(text.find("\"build_ms\":0.30000000000000004,") != std::string::npos);
  const ordered_json json = ordered_json::parse(text);
  CHECK(json.at("build_ms").get<double>() == 0.1 + 0.2);
  CHECK(json.at("render_ms").get<double>() == 1.0 / 3.0);

  record.build_ms = 1.25;
  CHECK(render_json(record, 80, 60).find("\"build_ms\":1.25,") != std::string::npos);
}

TEST_CASE("render.json: a scene path that is not UTF-8 keeps every byte, the bad ones as hex escapes",
          "[json][render]") {
  RenderRecord record = seven_shapes();
  // 0xff never starts a UTF-8 sequence; "\xc3\xa9" is a well-formed e acute, kept as it is; the
  // backslash is doubled so that a name holding "\x41" itself cannot be mistaken for an escape.
  record.scene = "bad\xff \xc3\xa9 \\x41.scn";
  std::string text;
  REQUIRE_NOTHROW(text = render_json(record, 80, 60));
  CHECK(ordered_json::parse(text).at("scene") == "bad\\xff \xc3\xa9 \\\\x41.scn");
}

TEST_CASE("timing JSON: every key in order, with averages, medians and the speed-up by hand", "[json][timing]") {
  const ordered_json json = ordered_json::parse(timing_json(two_passes()));
  CHECK(keys_of(json) == std::vector<std::string>{"scene", "width", "height", "threads", "passes", "linear_ms",
                                                  "linear_avg_ms", "linear_median_ms", "linear_build_ms", "kdbvh_ms",
                                                  "kdbvh_avg_ms", "kdbvh_median_ms", "kdbvh_build_ms",
                                                  "kdbvh_speedup"});
  CHECK(json.at("scene") == "two.scn");
  for (const char* key : {"width", "height", "threads", "passes"}) {
    INFO(key);
    CHECK(json.at(key).is_number_integer());
  }
  CHECK(json.at("width") == 32);
  CHECK(json.at("height") == 24);
  CHECK(json.at("threads") == 2);
  CHECK(json.at("passes") == 2);
  CHECK(json.at("linear_ms") == ordered_json::array({10.0, 14.0}));
  CHECK(json.at("linear_avg_ms") == 12.0);
  CHECK(json.at("linear_median_ms") == 12.0);
  CHECK(json.at("linear_build_ms") == 0.5);
  CHECK(json.at("kdbvh_ms") == ordered_json::array({2.0, 3.0}));
  CHECK(json.at("kdbvh_avg_ms") == 2.5);
  CHECK(json.at("kdbvh_median_ms") == 2.5);
  CHECK(json.at("kdbvh_build_ms") == 1.5);
  CHECK(json.at("kdbvh_speedup") == 4.8);  // 12 / 2.5
}

TEST_CASE("timing JSON: a speed-up over passes that took no time is null", "[json][timing]") {
  TimingResult result = two_passes();
  result.columns[1].pass_ms = {0, 0};
  const ordered_json json = ordered_json::parse(timing_json(result));
  CHECK(json.at("kdbvh_avg_ms") == 0.0);
  CHECK(json.at("kdbvh_speedup").is_null());  // 12 / 0 is infinite
}
