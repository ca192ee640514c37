// bvh_shape counted on trees whose shape is known: Eigen's KdBVH over n shapes is a binary tree
// of n - 1 boxes whose leaves hold one or two shapes, balanced by median splits. Then
// bvh_report on a scene file, and its table and JSON from a hand-made report.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bench/bvh_stats.h"
#include "scene/scene_file.h"
#include "temp_dir.h"
#include "test_scenes.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

// n unit spheres 3 apart along x, in a scene file's text.
std::string row_of_spheres(int n) {
  std::ostringstream text;
  text << "camera 0 0 50 0.5\n";
  for (int i = 0; i < n; ++i) text << "sphere " << 3 * i << " 0 0 1\n";
  return text.str();
}

BvhShape shape_of(int n) {
  const Scene scene = load_text("bvh_stats_" + std::to_string(n), row_of_spheres(n));
  const KdBvh tree(scene.shapes);
  return bvh_shape(tree.tree());
}

}  // namespace

TEST_CASE("BVH stats: one shape needs no box, two need one that holds both", "[bench][bvh_stats]") {
  const BvhShape one = shape_of(1);
  CHECK(one.nodes == 0);
  CHECK(one.leaf_nodes == 0);
  CHECK(one.objects == 1);  // reached all the same: Eigen lists it under the root index -1
  CHECK(one.depth == 0);
  CHECK(one.mean_depth == 0);
  const BvhShape two = shape_of(2);
  CHECK(two.nodes == 1);
  CHECK(two.leaf_nodes == 1);
  CHECK(two.objects == 2);
  CHECK(two.depth == 1);
  CHECK(two.mean_depth == 1);
}

TEST_CASE("BVH stats: three shapes are a box of two under the root beside the third", "[bench][bvh_stats]") {
  const BvhShape three = shape_of(3);
  CHECK(three.nodes == 2);
  CHECK(three.leaf_nodes == 2);  // both boxes hold a shape
  CHECK(three.objects == 3);
  CHECK(three.depth == 2);
  CHECK(three.mean_depth == Approx(5.0 / 3.0));  // depths 2, 2 and 1
}

TEST_CASE("BVH stats: eight shapes make a balanced tree of seven boxes, three deep", "[bench][bvh_stats]") {
  const BvhShape eight = shape_of(8);
  CHECK(eight.nodes == 7);
  CHECK(eight.leaf_nodes == 4);  // the four boxes of two shapes each
  CHECK(eight.objects == 8);
  CHECK(eight.depth == 3);
  CHECK(eight.mean_depth == 3);
  // Five: halves of 2 and 3, so depths 2, 2 and 2, 3, 3.
  const BvhShape five = shape_of(5);
  CHECK(five.nodes == 4);
  CHECK(five.leaf_nodes == 3);
  CHECK(five.depth == 3);
  CHECK(five.mean_depth == Approx(12.0 / 5.0));
}

TEST_CASE("BVH stats: any count of shapes gives n - 1 boxes reaching all n, depth ceil(log2 n)", "[bench][bvh_stats]") {
  for (int n : {4, 7, 16, 33, 100}) {
    INFO(n << " shapes");
    const BvhShape shape = shape_of(n);
    CHECK(shape.nodes == std::size_t(n - 1));
    CHECK(shape.objects == std::size_t(n));
    CHECK(shape.depth == int(std::ceil(std::log2(double(n)))));
    CHECK(shape.mean_depth <= shape.depth);
    CHECK(shape.mean_depth >= std::floor(std::log2(double(n))));
  }
}

TEST_CASE("BVH stats: the report reads the scene, builds the tree the times asked (once at least)",
          "[bench][bvh_stats]") {
  const fs::path dir = fresh_temp_dir("raycast_bvh_stats", "report");
  const fs::path path = dir / "row.scn";
  std::ofstream(path) << row_of_spheres(8);
  const BvhReport report = bvh_report(path.string(), 3);
  CHECK(report.scene == path.string());
  CHECK(report.shapes == 8);
  CHECK(report.triangles == 0);
  CHECK(report.shape.nodes == 7);
  CHECK(report.shape.objects == 8);
  REQUIRE(report.build_ms.size() == 3);
  std::vector<double> sorted = report.build_ms;
  std::sort(sorted.begin(), sorted.end());
  CHECK(report.build_median_ms == sorted[1]);
  CHECK(bvh_report(path.string(), 0).build_ms.size() == 1);
  CHECK_THROWS_AS(bvh_report((dir / "missing.scn").string(), 1), SceneError);
  fs::remove_all(dir);
}

TEST_CASE("BVH stats: the table and the JSON of a hand-made report", "[bench][bvh_stats]") {
  BvhReport report;
  report.scene = "scenes/a.scn";
  report.shapes = 12;
  report.triangles = 10;
  report.shape = BvhShape{11, 6, 12, 4, 3.5};
  report.build_ms = {2.0, 1.0, 4.0};
  report.build_median_ms = 2.0;
  CHECK(bvh_report_table(report) ==
        "KdBVH of scenes/a.scn: 12 shapes (10 triangles)\n"
        "  11 boxes, 6 of them holding shapes, depth 4 (mean shape depth 3.5)\n"
        "  build 2.0 ms (median of 3 builds)\n");
  report.build_ms = {2.0};
  CHECK_THAT(bvh_report_table(report), Catch::EndsWith("(median of 1 build)\n"));

  const Json json = bvh_report_json(report);
  CHECK(json.at("scene") == "scenes/a.scn");
  CHECK(json.at("shapes") == 12);
  CHECK(json.at("triangles") == 10);
  CHECK(json.at("nodes") == 11);
  CHECK(json.at("leaf_nodes") == 6);
  CHECK(json.at("objects") == 12);
  CHECK(json.at("depth") == 4);
  CHECK(json.at("mean_depth") == 3.5);
  CHECK(json.at("builds") == 1);
  CHECK(json.at("build_ms") == std::vector<double>{2.0});
  CHECK(json.at("build_median_ms") == 2.0);
}
