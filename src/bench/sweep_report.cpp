#include "bench/sweep_report.h"

#include <cstdio>
#include <optional>

#include "shapes/sphere.h"
#include "shapes/triangle.h"

namespace raycast {
namespace {

std::vector<double> as_list(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// nlohmann-json 3.11.2 knows no std::optional: nothing is null.
template <typename Value>
Json or_null(const std::optional<Value>& value) { return value ? Json(*value) : Json(nullptr); }

Json point_json(const SweepPoint& p) {
  Json json;
  json["n"] = p.n;
  json["size"] = p.size;
  json["validated"] = true;  // measure_sweep_point throws rather than return a point that disagrees
  json["rays"] = p.rays;
  json["hit_pixels"] = p.hit_pixels;
  json["build_ms"] = p.build_ms;
  json["nodes"] = p.tree.nodes;
  json["depth"] = p.tree.depth;
  json["linear_timed"] = p.linear_ms.has_value();
  json["linear_frames_per_pass"] = p.linear_frames;
  json["kdbvh_frames_per_pass"] = p.kdbvh_frames;
  json["linear_pass_ms"] = p.linear_pass_ms;
  json["kdbvh_pass_ms"] = p.kdbvh_pass_ms;
  json["linear_ms"] = or_null(p.linear_ms);
  json["kdbvh_ms"] = p.kdbvh_ms;
  json["speedup"] = p.linear_ms ? Json(*p.linear_ms / p.kdbvh_ms) : Json(nullptr);
  return json;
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

Json sweep_settings_json(const SweepSettings& s, std::size_t max_n, int points_per_decade) {
  Json json;
  json["width"] = s.width;
  json["height"] = s.height;
  json["rays_per_frame"] = s.width * s.height;
  json["threads"] = 1;
  json["passes"] = s.passes;
  json["statistic"] = "median of the passes, ms per frame";
  json["min_pass_ms"] = s.min_pass_ms;
  json["max_n"] = max_n;
  json["points_per_decade"] = points_per_decade;
  json["linear_max_n"] = or_null(s.linear_max_n);
  json["seed"] = s.seed;
  return json;
}

Json sweep_json(SweepKind kind, const std::vector<SweepPoint>& points, const Crossover& c, std::uint64_t seed) {
  const SweepScene probe = make_sweep_scene(kind, 1, seed);  // the scene at N = 1 shows the layout
  Json crossover;
  crossover["status"] = c.status;
  crossover["n"] = or_null(c.n);
  crossover["below_n"] = or_null(c.below_n);
  crossover["above_n"] = or_null(c.above_n);
  crossover["method"] =
      "smallest N from which kdbvh is faster at every larger N timed; log(linear/kdbvh) "
      "interpolated linearly in log N between the two sweep points around it";
  Json scene;
  scene["camera_eye"] = as_list(probe.camera.eye);
  scene["camera_ry"] = probe.camera.ry;
  scene["camera_looks_along"] = as_list(-(probe.camera.orientation * Vec3::UnitZ()));
  scene["region_min"] = as_list(probe.region.min());
  scene["region_max"] = as_list(probe.region.max());
  scene["size_at_n1"] = probe.size;
  scene["size_law"] = "size(N) = size_at_n1 * N^(-1/3)";
  // What one shape object occupies, not counting the heap's own overhead per allocation: the
  // linear list reads all of them for every ray.
  const std::size_t shape_bytes = kind == SweepKind::kSpheres ? sizeof(Sphere) : sizeof(Triangle);
  Json json;
  json["kind"] = sweep_kind_name(kind);
  json["shape_bytes"] = shape_bytes;
  json["scene"] = scene;
  json["points"] = Json::array();
  for (const SweepPoint& p : points) json["points"].push_back(point_json(p));
  json["crossover"] = crossover;
  return json;
}

}  // namespace raycast
