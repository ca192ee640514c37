// The crossover sweep: every kind of accel_table() at each N, validated against the linear
// list, built and timed; which rays are checked above --linear-max-n; the crossover's
// interpolation; the JSON the report reads.
#include <catch2/catch.hpp>

#include <cmath>

#include "bench/crossover.h"
#include "bench/frame_trace.h"
#include "bench/sweep.h"
#include "bench/sweep_report.h"

using namespace raycast;

namespace {

SweepSettings tiny_settings() {
  SweepSettings settings;
  settings.width = 16;
  settings.height = 12;
  settings.passes = 2;
  settings.min_pass_ms = 0.5;
  return settings;
}

// Rays of the sweep's frame that hit, by the linear list one ray at a time: the truth the
// point's counts are checked against.
long long hits_by_linear_list(SweepKind kind, std::size_t n, const SweepSettings& settings) {
  const SweepScene scene = make_sweep_scene(kind, n, settings.seed);
  const std::unique_ptr<Accelerator> linear = make_accelerator(AccelKind::kLinear, scene.shapes);
  long long hits = 0;
  for (const Ray& ray : frame_rays(scene.camera, settings.width, settings.height))
    hits += linear->closest_hit(ray, Interval{}).has_value();
  return hits;
}

// A sweep point with only the median times a crossover reads.
SweepPoint timed_point(std::size_t n, double linear_ms, double kdbvh_ms, double bvh_ms) {
  SweepPoint point;
  point.n = n;
  for (auto [kind, ms] :
       {std::pair{AccelKind::kLinear, linear_ms}, {AccelKind::kKdBvh, kdbvh_ms}, {AccelKind::kBvh, bvh_ms}}) {
    SweepAccel entry;
    entry.kind = kind;
    entry.ms = ms;
    point.accels.push_back(entry);
  }
  return point;
}

}  // namespace

TEST_CASE("Sweep: a point has one entry per accelerator of the table, each built, validated and timed",
          "[bench][sweep]") {
  const SweepSettings settings = tiny_settings();
  const SweepPoint point = measure_sweep_point(SweepKind::kTriangles, 40, settings);
  CHECK(point.n == 40);
  CHECK(point.rays == 16 * 12);
  CHECK(point.validation.stride == 1);
  CHECK(point.validation.rays == std::size_t(16 * 12));
  const long long hits = hits_by_linear_list(SweepKind::kTriangles, 40, settings);
  CHECK(hits > 0);  // the validation means something only if rays hit
  CHECK(point.hit_pixels == hits);
  CHECK(point.validation.hit_pixels == hits);
  CHECK(point.tree.objects == 40);
  REQUIRE(point.accels.size() == accel_table().size());
  for (std::size_t k = 0; k < point.accels.size(); ++k) {
    const SweepAccel& entry = point.accels[k];
    INFO(accel_table()[k].name);
    CHECK(entry.kind == accel_table()[k].kind);
    CHECK(entry.build_ms > 0);
    if (accel_table()[k].exact) CHECK(entry.other_shape_pixels == 0);
    CHECK(entry.frames_per_pass >= 1);
    CHECK(entry.pass_ms.size() == 2);
    CHECK(entry.pass_cpu_ms.size() == 2);
    REQUIRE(entry.ms.has_value());
    CHECK(*entry.ms > 0);
  }
}

TEST_CASE("Sweep: above the linear list's limit it is not timed and checks every k-th ray", "[bench][sweep]") {
  SweepSettings settings = tiny_settings();
  settings.linear_max_n = 20;
  const SweepPoint point = measure_sweep_point(SweepKind::kSpheres, 50, settings);
  CHECK(point.validation.stride == 3);              // ceil(50 / 20)
  CHECK(point.validation.rays == std::size_t(64));  // rays 0, 3, ..., 189 of 192
  for (const SweepAccel& entry : point.accels) {
    INFO(accel_name(entry.kind));
    CHECK(entry.ms.has_value() == (entry.kind != AccelKind::kLinear));
  }
}

TEST_CASE("Sweep: the crossover N is interpolated in log N between the points around it", "[bench][sweep][crossover]") {
  // linear / kdbvh: 1/2 at N = 10, 4 at N = 100: log ratio 0 a third of the way, N = 10^(4/3).
  // bvh is faster everywhere.
  const std::vector<SweepPoint> points = {timed_point(10, 1.0, 2.0, 0.5), timed_point(100, 4.0, 1.0, 0.5),
                                          timed_point(1000, 40.0, 2.0, 1.0)};
  const Crossover kdbvh = find_crossover(points, AccelKind::kKdBvh);
  CHECK(kdbvh.status == "between");
  CHECK(*kdbvh.n == Approx(std::pow(10.0, 4.0 / 3.0)));
  CHECK(*kdbvh.below_n == 10);
  CHECK(*kdbvh.above_n == 100);
  const Crossover bvh = find_crossover(points, AccelKind::kBvh);
  CHECK(bvh.status == "at_first");
  CHECK(*bvh.n == 10.0);
  // A point where the linear list was not timed does not count.
  std::vector<SweepPoint> slower = {timed_point(10, 1.0, 2.0, 2.0), timed_point(100, 2.0, 3.0, 3.0)};
  slower.push_back(timed_point(1000, 0, 1.0, 1.0));
  slower.back().accels[0].ms.reset();
  CHECK(find_crossover(slower, AccelKind::kKdBvh).status == "not_reached");
}

TEST_CASE("Sweep JSON: the report's keys beside an entry per kind and both crossovers", "[bench][sweep][json]") {
  const SweepSettings settings = tiny_settings();
  std::vector<SweepPoint> points = {measure_sweep_point(SweepKind::kTriangles, 3, settings)};
  const std::vector<Crossover> crossovers = {find_crossover(points, AccelKind::kKdBvh),
                                             find_crossover(points, AccelKind::kBvh)};
  const Json json = sweep_json(SweepKind::kTriangles, points, crossovers, settings.seed);
  CHECK(json.at("crossover").at("tree") == "kdbvh");
  CHECK(json.at("crossover_bvh").at("tree") == "bvh");
  const Json& point = json.at("points").at(0);
  for (const char* key : {"n", "rays", "hit_pixels", "depth", "linear_ms", "kdbvh_ms", "speedup", "bvh_ms"})
    CHECK(point.contains(key));
  REQUIRE(point.at("accels").size() == accel_table().size());
  for (std::size_t k = 0; k < accel_table().size(); ++k) {
    const Json& entry = point.at("accels").at(k);
    CHECK(entry.at("accel") == accel_table()[k].name);
    CHECK(entry.at("validated") == true);
    CHECK(entry.at("memory").contains("bytes_per_shape"));
  }
}
