// raycast_bench --compare: every kind validated against the linear list, then timed in
// interleaved passes (the linear list in the first only), and the JSON it writes.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "bench/accel_compare.h"
#include "temp_dir.h"

using namespace raycast;

TEST_CASE("Accelerator comparison: every kind is validated and timed, the linear list once", "[bench][compare]") {
  const std::filesystem::path dir = fresh_temp_dir("raycast_compare", "small");
  // Nothing lines up with the pixel grid: a ray through an exact edge is where float and double
  // may part, and on a small image one such pixel would be more than Embree's 0.1%.
  std::ofstream(dir / "small.scn")
      << "screen 24 18\ncamera 0.05 0.03 6.1 0.5 x 3\nsphere -1.07 0.02 0.1 0.93\n"
         "sphere 1.11 -0.04 -0.2 1.02\nbox -3.1 -2.9 -2.03 6.3 5.7 0.47\nmesh " RAYCAST_TEST_DATA_DIR
         "/cube.ply 0.13 1.37 0.21 0.53 z 17\n";
  const AccelComparison c = compare_accelerators((dir / "small.scn").string(), 3);
  CHECK(c.width == 24);
  CHECK(c.height == 18);
  CHECK(c.hit_pixels > 24 * 18 / 4);  // enough rays hit something for the validation to mean anything
  REQUIRE(c.kinds.size() == accel_table().size());
  for (std::size_t k = 0; k < c.kinds.size(); ++k) {
    INFO(accel_table()[k].name);
    CHECK(c.kinds[k].kind == accel_table()[k].kind);
    const std::size_t passes = c.kinds[k].kind == AccelKind::kLinear ? 1 : 3;
    CHECK(c.kinds[k].one_thread_ms.size() == passes);
    CHECK(c.kinds[k].one_thread_cpu_ms.size() == passes);
    CHECK(c.kinds[k].all_threads_ms.size() == passes);
    if (accel_table()[k].exact) CHECK(c.kinds[k].other_shape_pixels == 0);
    // Timed with and without counting, one ray at a time, in every pass: the kinds that count.
    const std::size_t counting_passes = c.kinds[k].kind == AccelKind::kEmbree ? 0 : passes;
    CHECK(c.kinds[k].uncounted_ns_per_ray.size() == counting_passes);
    CHECK(c.kinds[k].counted_ns_per_ray.size() == counting_passes);
    for (double ns : c.kinds[k].uncounted_ns_per_ray) CHECK(ns > 0);
    for (double ns : c.kinds[k].counted_ns_per_ray) CHECK(ns > 0);
    CHECK((c.kinds[k].counting_rays > 0) == (counting_passes > 0));
  }
  const Json json = comparison_json(c);
  CHECK(json.at("kinds").size() == accel_table().size());
  CHECK(json.at("kinds")[1].at("accel") == accel_table()[1].name);
  for (const Json& kind : json.at("kinds")) {
    INFO(kind.at("accel"));
    CHECK(kind.at("all_threads_cpu_ms").size() == kind.at("all_threads_ms").size());
    const Json& scaling = kind.at("scaling");
    REQUIRE(scaling.at("speedup").is_number());
    CHECK(std::isfinite(scaling.at("speedup").get<double>()));
    CHECK(scaling.at("speedup").get<double>() > 0);
    CHECK(scaling.at("threads") == c.threads);
    CHECK(scaling.at("all_threads_cpu_share").get<double>() > 0);
  }
  CHECK(json.at("load").at("too_loaded_to_tell").is_boolean());
  CHECK(comparison_table(c).find("bvh") != std::string::npos);
  CHECK(comparison_table(c).find("counted/uncounted") != std::string::npos);
  CHECK(json.at("kinds")[0].at("counted_ns_per_ray").size() == 1);  // the linear list, in its one pass
  std::filesystem::remove_all(dir);
}
