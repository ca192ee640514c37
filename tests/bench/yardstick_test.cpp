// The yardstick: our BVH against Embree used as its users use it. Embree's packet frames answer
// as its one-ray frames do, every frame is validated before it is timed, and the ratios are the
// medians' quotients.
#include <catch2/catch.hpp>

#ifdef RAYCAST_HAVE_EMBREE

#include <fstream>

#include "bench/embree_frames.h"
#include "bench/yardstick.h"
#include "scene/scene_file.h"
#include "temp_dir.h"

using namespace raycast;

namespace {

// Nothing lines up with the pixel grid (see accel_compare_test.cpp), and every kind of shape is
// there: the box goes to Embree as triangles, the spheres and the cylinder as user geometry.
std::filesystem::path small_scene(const std::string& name, const std::string& screen) {
  const std::filesystem::path dir = fresh_temp_dir("raycast_yardstick", name);
  std::ofstream(dir / "small.scn") << screen
                                   << "\ncamera 0.05 0.03 6.1 0.5 x 3\nsphere -1.07 0.02 0.1 0.93\n"
                                      "sphere 1.11 -0.04 -0.2 1.02\nbox -3.1 -2.9 -2.03 6.3 5.7 0.47\n"
                                      "cylinder 0.31 -1.43 -1.5 0.2 0.1 1.9 0.27\nmesh " RAYCAST_TEST_DATA_DIR
                                      "/cube.ply 0.13 1.37 0.21 0.53 z 17\n";
  return dir;
}

}  // namespace

TEST_CASE("Embree frames: packets of 8 and 16 answer every pixel as one ray at a time does", "[bench][embree]") {
  // 37x23: neither side a multiple of a tile's, so the last tiles hang over the image's edges.
  const std::filesystem::path dir = small_scene("packets", "screen 37 23");
  std::vector<std::string> warnings;
  const Scene scene = load_scene((dir / "small.scn").string(), warnings);
  const EmbreeScene embree(scene.shapes, {RTC_BUILD_QUALITY_HIGH, nullptr});
  const ImageRays rays = scene.camera.image_rays(scene.width, scene.height);
  std::vector<EmbreeRawHit> single, packets;
  embree_frame(embree, rays, 1, single);
  REQUIRE(single.size() == 37u * 23u);
  int hits = 0;
  for (const EmbreeRawHit& hit : single) hits += hit.geom_id != RTC_INVALID_GEOMETRY_ID;
  CHECK(hits > 37 * 23 / 4);
  for (int packet : {8, 16}) {
    INFO("packets of " << packet);
    packets.assign(single.size(), EmbreeRawHit{-1, 12345, 0});  // every pixel must be written over
    embree_frame(embree, rays, packet, packets);
    int differ = 0;
    for (std::size_t i = 0; i < single.size(); ++i) {
      const bool hit = single[i].geom_id != RTC_INVALID_GEOMETRY_ID;
      // The same primitive at the same t; a miss's primitive is whatever Embree left there.
      differ += single[i].geom_id != packets[i].geom_id || single[i].t != packets[i].t ||
                (hit && single[i].prim_id != packets[i].prim_id);
    }
    CHECK(differ == 0);
  }
  CHECK_THROWS_AS(embree_frame(embree, rays, 4, packets), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

TEST_CASE("Yardstick: every frame is checked and timed in each pass, and the ratios are the medians'",
          "[bench][yardstick]") {
  const std::filesystem::path dir = small_scene("measure", "screen 24 18");
  const std::string path = (dir / "small.scn").string();
  const YardstickResult r = measure_yardstick(path, 3);
  CHECK(r.width == 24);
  CHECK(r.height == 18);
  CHECK(r.shapes == 4 + 12);          // and cube.ply's 12 triangles
  CHECK(r.linear_rays == 24u * 18u);  // a small scene: the linear list checks every ray
  CHECK(r.hit_pixels > 24 * 18 / 4);
  const std::vector<std::string> frames = {"bvh query",
                                           "bvh packets 4x2",
                                           "embree rtcIntersect1 high",
                                           "embree rtcIntersect1 medium",
                                           "embree rtcIntersect8 4x2 high",
                                           "embree rtcIntersect16 4x4 high",
                                           "bvh renderer",
                                           "embree renderer (--accel embree)"};
  REQUIRE(r.frames.size() == frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    INFO(frames[k]);
    CHECK(r.frames[k].name == frames[k]);
    CHECK(r.frames[k].wall_ms.size() == 3);
    CHECK(r.frames[k].cpu_ms.size() == 3);
    CHECK(r.frames[k].other_shape_pixels * 1000 <= r.hit_pixels);
  }
  REQUIRE(r.builds.size() == 3);
  for (const TimedKind& build : r.builds) CHECK(build.wall_ms.size() == 3);

  const Json ratios = yardstick_ratios(r);
  const auto median_of = [](const TimedKind& k) {
    std::vector<double> sorted = k.wall_ms;
    std::sort(sorted.begin(), sorted.end());
    return sorted[1];
  };
  CHECK(ratios.at("query_vs_embree_intersect1_high").get<double>() ==
        Approx(median_of(r.frames[0]) / median_of(r.frames[2])));
  CHECK(ratios.at("renderer_vs_query").get<double>() == Approx(median_of(r.frames[6]) / median_of(r.frames[0])));
  CHECK(ratios.at("renderer_vs_packets").get<double>() == Approx(median_of(r.frames[6]) / median_of(r.frames[1])));
  CHECK(ratios.at("packets_vs_embree_intersect8").get<double>() ==
        Approx(median_of(r.frames[1]) / median_of(r.frames[4])));
  CHECK(ratios.at("build_vs_embree_medium").get<double>() == Approx(median_of(r.builds[0]) / median_of(r.builds[1])));

  // The worst over two results is each ratio's larger value, with its scene.
  YardstickResult slower = r;
  slower.scene = "slower.scn";
  for (double& ms : slower.frames[0].wall_ms) ms *= 10;
  const Json worst = yardstick_worst_json({r, slower});
  REQUIRE(worst.size() == ratios.size());
  for (const Json& w : worst) {
    INFO(w.dump());
    const bool query_based = w.at("ratio").get<std::string>().rfind("query_vs", 0) == 0;
    CHECK(w.at("scene") == (query_based ? "slower.scn" : path));
  }
  CHECK(yardstick_table(r).find("rtcIntersect8") != std::string::npos);
  std::filesystem::remove_all(dir);
}

#endif
