#include "bench/sweep_report.h"

#include <cstdio>

#include "bench/json_fields.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

namespace raycast {
namespace {

std::vector<double> as_list(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

std::string point_json(const SweepPoint& p) {
  return JsonFields()
      .add("n", p.n)
      .add("size", p.size)
      .add("validated", true)  // measure_sweep_point throws rather than return a point that disagrees
      .add("rays", p.rays)
      .add("hit_pixels", p.hit_pixels)
      .add("build_ms", p.build_ms)
      .add("nodes", p.tree.nodes)
      .add("depth", p.tree.depth)
      .add("linear_timed", p.linear_ms.has_value())
      .add("linear_frames_per_pass", p.linear_frames)
      .add("kdbvh_frames_per_pass", p.kdbvh_frames)
      .add("linear_pass_ms", p.linear_pass_ms)
      .add("kdbvh_pass_ms", p.kdbvh_pass_ms)
      .add("linear_ms", p.linear_ms)
      .add("kdbvh_ms", p.kdbvh_ms)
      .add("speedup", p.linear_ms ? std::optional<double>(*p.linear_ms / p.kdbvh_ms) : std::nullopt)
      .str();
}

}  // namespace

std::string sweep_table_header(SweepKind kind, const SweepSettings& s) {
  char text[320];
  std::snprintf(text, sizeof text,
                "%s: %dx%d = %d rays per frame, 1 thread, median of %d passes, ms per frame\n"
                "%9s %12s %12s %9s %10s %7s %6s %7s\n",
                sweep_kind_name(kind).c_str(), s.width, s.height, s.width * s.height, s.passes, "N", "linear ms",
                "KdBVH ms", "speedup", "build ms", "boxes", "depth", "hit %");
  return text;
}

std::string sweep_table_row(const SweepPoint& p) {
  char linear[32] = "not timed", speedup[32] = "-";
  if (p.linear_ms) {
    std::snprintf(linear, sizeof linear, "%.4g", *p.linear_ms);
    std::snprintf(speedup, sizeof speedup, "%.3g", *p.linear_ms / p.kdbvh_ms);
  }
  char text[200];
  std::snprintf(text, sizeof text, "%9zu %12s %12.4g %9s %10.3g %7zu %6d %6.1f%%\n", p.n, linear, p.kdbvh_ms, speedup,
                p.build_ms, p.tree.nodes, p.tree.depth, 100.0 * double(p.hit_pixels) / double(p.rays));
  return text;
}

std::string crossover_line(SweepKind kind, const Crossover& c) {
  char text[240];
  if (c.status == "between")
    std::snprintf(text, sizeof text,
                  "%s crossover: KdBVH faster from N = %.1f on (slower at N = %zu, faster at N = %zu and above; "
                  "log-linear interpolation)\n",
                  sweep_kind_name(kind).c_str(), *c.n, *c.below_n, *c.above_n);
  else if (c.status == "at_first")
    std::snprintf(text, sizeof text, "%s crossover: KdBVH faster at every N measured, from N = %.0f\n",
                  sweep_kind_name(kind).c_str(), *c.n);
  else
    std::snprintf(text, sizeof text, "%s crossover: not reached (KdBVH not faster at the largest N timed)\n",
                  sweep_kind_name(kind).c_str());
  return text;
}

std::string sweep_settings_json(const SweepSettings& s, std::size_t max_n, int points_per_decade) {
  return JsonFields()
      .add("width", s.width)
      .add("height", s.height)
      .add("rays_per_frame", s.width * s.height)
      .add("threads", 1)
      .add("passes", s.passes)
      .add("statistic", "median of the passes, ms per frame")
      .add("min_pass_ms", s.min_pass_ms)
      .add("max_n", max_n)
      .add("points_per_decade", points_per_decade)
      .add_raw("linear_max_n", s.linear_max_n ? std::to_string(*s.linear_max_n) : "null")
      .add("seed", static_cast<long long>(s.seed))
      .str();
}

std::string sweep_json(SweepKind kind, const std::vector<SweepPoint>& points, const Crossover& c, std::uint64_t seed) {
  const SweepScene probe = make_sweep_scene(kind, 1, seed);  // the scene at N = 1 shows the layout
  std::vector<std::string> items;
  for (const SweepPoint& p : points) items.push_back(point_json(p));
  JsonFields crossover;
  crossover.add("status", c.status)
      .add("n", c.n)
      .add_raw("below_n", c.below_n ? std::to_string(*c.below_n) : "null")
      .add_raw("above_n", c.above_n ? std::to_string(*c.above_n) : "null")
      .add("method",
           "smallest N from which kdbvh is faster at every larger N timed; log(linear/kdbvh) "
           "interpolated linearly in log N between the two sweep points around it");
  JsonFields scene;
  scene.add("camera_eye", as_list(probe.camera.eye))
      .add("camera_ry", probe.camera.ry)
      .add("camera_looks_along", as_list(-(probe.camera.orientation * Vec3::UnitZ())))
      .add("region_min", as_list(probe.region.min()))
      .add("region_max", as_list(probe.region.max()))
      .add("size_at_n1", probe.size)
      .add("size_law", "size(N) = size_at_n1 * N^(-1/3)");
  // What one shape object occupies, not counting the heap's own overhead per allocation: the
  // linear list reads all of them for every ray.
  const std::size_t shape_bytes = kind == SweepKind::kSpheres ? sizeof(Sphere) : sizeof(Triangle);
  return JsonFields()
      .add("kind", sweep_kind_name(kind))
      .add("shape_bytes", shape_bytes)
      .add("scene", scene)
      .add_raw("points", json_array(items))
      .add("crossover", crossover)
      .str();
}

}  // namespace raycast
