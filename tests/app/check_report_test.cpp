// --check's words: the report's lines for a result made by hand, and the grouped counts.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "app/check_report.h"

using namespace raycast;

namespace {

ShapeDifferences sphere_line(std::size_t line, long long missed, long long depth, double depth_off) {
  ShapeDifferences shape;
  shape.name = "sphere line " + std::to_string(line);
  shape.command = "sphere";
  shape.line = line;
  shape.missed = missed;
  shape.depth = depth;
  shape.depth_off_max = depth_off;
  return shape;
}

}  // namespace

TEST_CASE("Check report: counts are grouped in threes", "[app][check]") {
  CHECK(grouped_count(0) == "0");
  CHECK(grouped_count(999) == "999");
  CHECK(grouped_count(1204) == "1,204");
  CHECK(grouped_count(1234567) == "1,234,567");
}

TEST_CASE("Check report: one line per kind and shape, the misses of yours last", "[app][check]") {
  CheckResult result;
  result.width = 400;
  result.height = 300;
  result.compared = {"depth.pfm"};
  result.missed = 1204;
  result.depth = 310;
  result.extra = 1;
  result.depth_image.assign(400 * 300 * 3, 0);
  result.shapes = {sphere_line(12, 1204, 0, 0), sphere_line(7, 0, 310, 0.42)};
  CHECK(check_report_lines(result) ==
        std::vector<std::string>{"1,204 pixels: yours hit nothing where sphere line 12 is hit",
                                 "310 pixels: depth off by up to 0.42 on sphere line 7",
                                 "1 pixel: yours hit something where this program hits nothing"});
  const nlohmann::json json = nlohmann::json::parse(check_json(result, "a.scn", "mine", CheckTolerance{}));
  CHECK(json.at("depth_unit") == "t");
  CHECK(json.at("normal_pixels").is_null());  // no normal image was compared
  CHECK(json.at("shapes").size() == 2);
  CHECK(json.at("shapes")[1].at("line") == 7);
}

TEST_CASE("Check report: past the line limit, one line says how many more shapes check.json names", "[app][check]") {
  CheckResult result;
  result.depth_in_grey = true;
  for (std::size_t line = 1; line <= 5; ++line) result.shapes.push_back(sphere_line(line, 0, 2, 9));
  result.depth = 10;
  const std::vector<std::string> lines = check_report_lines(result, 3);
  REQUIRE(lines.size() == 4);
  CHECK(lines[0] == "2 pixels: depth off by up to 9 grey levels on sphere line 1");
  CHECK(lines[3] == "... and 2 more shapes with differences (check.json lists them all)");
  CheckResult agreeing;
  agreeing.width = 40;
  agreeing.height = 30;
  CHECK(check_report_lines(agreeing) == std::vector<std::string>{"everything agrees: 1,200 pixels"});
}
