// The sweep's table and JSON from hand-made points: each row's fields where the header puts
// them, the crossover's three sentences, the settings, and the speed-ups worked out by hand.
// sweep_test.cpp checks the JSON's keys on a measured point.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "bench/sweep_report.h"
#include "shapes/sphere.h"

using namespace raycast;

namespace {

std::string right(const std::string& text, std::size_t width) {
  return std::string(width > text.size() ? width - text.size() : 0, ' ') + text;
}

std::vector<std::size_t> bars_in(const std::string& line) {
  std::vector<std::size_t> at;
  for (std::size_t i = line.find('|'); i != std::string::npos; i = line.find('|', i + 1)) at.push_back(i);
  return at;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// One entry per kind of the table: the linear list 8 ms per frame, the KdBVH 2, the BVH not
// timed, Embree (where built in) 0.5; builds of 0, 1.5, 2 and 3.25 ms.
SweepPoint hand_made_point(bool linear_timed) {
  SweepPoint p;
  p.n = 1000;
  p.size = 0.25;
  p.tree.nodes = 999;
  p.tree.depth = 10;
  p.rays = 3072;
  p.hit_pixels = 768;
  p.validation = {1, 3072, 768};
  for (const AccelInfo& info : accel_table()) {
    SweepAccel a;
    a.kind = info.kind;
    switch (info.kind) {
      case AccelKind::kLinear:
        if (linear_timed) a.ms = 8;
        a.build_ms = 0;
        break;
      case AccelKind::kKdBvh:
        a.ms = 2;
        a.build_ms = 1.5;
        break;
      case AccelKind::kBvh: a.build_ms = 2; break;
      case AccelKind::kEmbree:
        a.ms = 0.5;
        a.build_ms = 3.25;
        break;
    }
    p.accels.push_back(a);
  }
  return p;
}

// What the row shows of each kind above: its ms, then its build ms.
std::string ms_text(AccelKind kind, bool linear_timed) {
  switch (kind) {
    case AccelKind::kLinear: return linear_timed ? "8" : "-";
    case AccelKind::kKdBvh: return "2";
    case AccelKind::kBvh: return "-";
    case AccelKind::kEmbree: return "0.5";
  }
  return "?";
}
std::string build_text(AccelKind kind) {
  switch (kind) {
    case AccelKind::kLinear: return "0";
    case AccelKind::kKdBvh: return "1.5";
    case AccelKind::kBvh: return "2";
    case AccelKind::kEmbree: return "3.25";
  }
  return "?";
}

}  // namespace

TEST_CASE("Sweep report: a row gives N, each kind's ms and build ms, the tree, the hits and the rays checked",
          "[bench][sweep_report]") {
  std::string ms, builds;
  for (const AccelInfo& info : accel_table()) {
    ms += " " + right(ms_text(info.kind, true), 9);
    builds += " " + right(build_text(info.kind), 8);
  }
  // 768 of 3072 rays hit: 25.0%.
  CHECK(sweep_table_row(hand_made_point(true)) ==
        right("1000", 9) + ms + " |" + builds + " |" + "     999    10  25.0% all 3072\n");

  SweepPoint strided = hand_made_point(false);
  strided.validation = {4, 768, 190};
  const std::string row = sweep_table_row(strided);
  CHECK_THAT(row, Catch::StartsWith(right("1000", 9) + " " + right("-", 9)));  // the linear list not timed
  CHECK_THAT(row, Catch::EndsWith(" 768, 1 in 4: linear not timed\n"));
}

TEST_CASE("Sweep report: the header says the frame and passes, and its columns line up with the rows",
          "[bench][sweep_report]") {
  SweepSettings settings;  // 64 x 48, 3 passes
  const std::vector<std::string> header = lines_of(sweep_table_header(SweepKind::kSpheres, settings));
  REQUIRE(header.size() == 3);
  CHECK(header[0] == "spheres: 64x48 = 3072 rays per frame, 1 thread, median of 3 interleaved passes");
  for (const AccelInfo& info : accel_table()) CHECK_THAT(header[2], Catch::Contains(info.name));
  const std::string row = sweep_table_row(hand_made_point(true));
  const std::vector<std::size_t> row_bars = bars_in(row);
  REQUIRE(row_bars.size() == 2);
  CHECK(bars_in(header[1]) == row_bars);
  CHECK(bars_in(header[2]) == row_bars);
  // Each kind's name stands right-aligned over its ms column, "N" over N's.
  CHECK(header[2].substr(0, 9) == right("N", 9));
  std::size_t end = 9;
  for (const AccelInfo& info : accel_table()) {
    end += 10;
    CHECK(header[2].substr(end - std::string(info.name).size(), std::string(info.name).size()) == info.name);
  }
}

TEST_CASE("Sweep report: the crossover line for each of its three outcomes", "[bench][sweep_report]") {
  Crossover between;
  between.tree = AccelKind::kKdBvh;
  between.status = "between";
  between.n = 31.62;
  between.below_n = 10;
  between.above_n = 100;
  CHECK(crossover_line(SweepKind::kSpheres, between) ==
        "spheres crossover, linear vs kdbvh: kdbvh faster from N = 31.6 on (slower at N = 10, faster at N = 100 and "
        "above; log-linear interpolation)\n");
  Crossover first;
  first.tree = AccelKind::kBvh;
  first.status = "at_first";
  first.n = 1;
  CHECK(crossover_line(SweepKind::kTriangles, first) ==
        "triangles crossover, linear vs bvh: bvh faster at every N measured, from N = 1\n");
  Crossover never;
  never.tree = AccelKind::kKdBvh;
  never.status = "not_reached";
  CHECK(crossover_line(SweepKind::kTriangles, never) ==
        "triangles crossover, linear vs kdbvh: not reached (kdbvh not faster at the largest N timed)\n");
}

TEST_CASE("Sweep report: the settings' JSON, with rays per frame and the linear list's limit or null",
          "[bench][sweep_report]") {
  SweepSettings settings;
  settings.width = 32;
  settings.height = 24;
  settings.passes = 5;
  settings.min_pass_ms = 10;
  settings.seed = 7;
  Json json = sweep_settings_json(settings, 100000, 4);
  CHECK(json.at("width") == 32);
  CHECK(json.at("height") == 24);
  CHECK(json.at("rays_per_frame") == 768);
  CHECK(json.at("threads") == 1);
  CHECK(json.at("passes") == 5);
  CHECK(json.at("min_pass_ms") == 10.0);
  CHECK(json.at("max_n") == 100000);
  CHECK(json.at("points_per_decade") == 4);
  CHECK(json.at("linear_max_n").is_null());
  CHECK(json.at("seed") == 7);
  REQUIRE(json.at("accels").size() == accel_table().size());
  for (std::size_t k = 0; k < accel_table().size(); ++k) CHECK(json.at("accels").at(k) == accel_table()[k].name);
  settings.linear_max_n = 5000;
  CHECK(sweep_settings_json(settings, 100000, 4).at("linear_max_n") == 5000);
}

TEST_CASE("Sweep report: the JSON's speed-ups are the linear list's ms over each kind's, null where either is untimed",
          "[bench][sweep_report]") {
  const std::vector<SweepPoint> points = {hand_made_point(true), hand_made_point(false)};
  Crossover kdbvh;
  kdbvh.tree = AccelKind::kKdBvh;
  kdbvh.status = "at_first";
  kdbvh.n = 1000;
  Crossover bvh;
  bvh.tree = AccelKind::kBvh;
  bvh.status = "not_reached";
  const Json json = sweep_json(SweepKind::kSpheres, points, {kdbvh, bvh}, 1);
  CHECK(json.at("kind") == "spheres");
  CHECK(json.at("shape_bytes") == sizeof(Sphere));

  const Json& timed = json.at("points").at(0);
  CHECK(timed.at("n") == 1000);
  CHECK(timed.at("linear_ms") == 8.0);
  CHECK(timed.at("kdbvh_ms") == 2.0);
  CHECK(timed.at("speedup") == 4.0);  // 8 / 2
  CHECK(timed.at("bvh_ms").is_null());
  CHECK(timed.at("bvh_speedup").is_null());
  CHECK(timed.at("linear_timed") == true);
  CHECK(timed.at("validation").at("stride") == 1);
  CHECK(timed.at("validation").at("rays") == 3072);
  for (std::size_t k = 0; k < accel_table().size(); ++k) {
    const Json& entry = timed.at("accels").at(k);
    INFO(accel_table()[k].name);
    CHECK(entry.at("accel") == accel_table()[k].name);
    CHECK(entry.at("exact") == accel_table()[k].exact);
    switch (accel_table()[k].kind) {
      case AccelKind::kLinear: CHECK(entry.at("speedup_vs_linear") == 1.0); break;
      case AccelKind::kKdBvh: CHECK(entry.at("speedup_vs_linear") == 4.0); break;
      case AccelKind::kBvh:
        CHECK(entry.at("timed") == false);
        CHECK(entry.at("speedup_vs_linear").is_null());
        break;
      case AccelKind::kEmbree: CHECK(entry.at("speedup_vs_linear") == 16.0); break;
    }
  }

  const Json& untimed = json.at("points").at(1);
  CHECK(untimed.at("linear_timed") == false);
  CHECK(untimed.at("linear_ms").is_null());
  CHECK(untimed.at("speedup").is_null());
  for (const Json& entry : untimed.at("accels")) CHECK(entry.at("speedup_vs_linear").is_null());

  CHECK(json.at("crossover").at("tree") == "kdbvh");
  CHECK(json.at("crossover").at("status") == "at_first");
  CHECK(json.at("crossover").at("n") == 1000.0);
  CHECK(json.at("crossover").at("below_n").is_null());
  CHECK(json.at("crossover_bvh").at("status") == "not_reached");
  CHECK(json.at("crossover_bvh").at("n").is_null());
}
