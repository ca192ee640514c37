#include "bench/sweep_report.h"

#include <cstdio>
#include <optional>

#include "bench/memory_report.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

namespace raycast {
namespace {

std::vector<double> as_list(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// nlohmann-json 3.11.2 knows no std::optional: nothing is null.
template <typename Value>
Json or_null(const std::optional<Value>& value) {
  return value ? Json(*value) : Json(nullptr);
}

std::optional<double> ms_of(const SweepPoint& p, AccelKind kind) {
  const SweepAccel* entry = find_accel(p, kind);
  return entry ? entry->ms : std::nullopt;
}

std::optional<double> speedup(const SweepPoint& p, AccelKind kind) {
  const std::optional<double> linear = ms_of(p, AccelKind::kLinear), other = ms_of(p, kind);
  if (!linear || !other || *other <= 0) return std::nullopt;
  return *linear / *other;
}

Json accel_json(const SweepPoint& p, const SweepAccel& a) {
  Json json;
  json["accel"] = accel_name(a.kind);
  json["exact"] = accel_info(a.kind).exact;
  json["build_ms"] = a.build_ms;
  json["memory"] = memory_json(a.memory, p.n);
  json["validated"] = true;  // measure_sweep_point throws rather than return a point that disagrees
  json["other_shape_pixels"] = a.other_shape_pixels;
  json["tests_per_ray"] = tests_per_ray_json(a.tests);
  json["timed"] = a.ms.has_value();
  json["frames_per_pass"] = a.frames_per_pass;
  json["pass_ms"] = a.pass_ms;
  json["pass_cpu_ms"] = a.pass_cpu_ms;
  json["ms"] = or_null(a.ms);
  json["speedup_vs_linear"] = or_null(speedup(p, a.kind));
  return json;
}

// The keys before "accels" are the two-structure sweep's, kept for the report's scripts.
Json point_json(const SweepPoint& p) {
  const SweepAccel& linear = *find_accel(p, AccelKind::kLinear);
  const SweepAccel& kdbvh = *find_accel(p, AccelKind::kKdBvh);
  Json json;
  json["n"] = p.n;
  json["size"] = p.size;
  json["validated"] = true;
  json["rays"] = p.rays;
  json["hit_pixels"] = p.hit_pixels;
  json["build_ms"] = kdbvh.build_ms;
  json["nodes"] = p.tree.nodes;
  json["depth"] = p.tree.depth;
  json["linear_timed"] = linear.ms.has_value();
  json["linear_frames_per_pass"] = linear.frames_per_pass;
  json["kdbvh_frames_per_pass"] = kdbvh.frames_per_pass;
  json["linear_pass_ms"] = linear.pass_ms;
  json["kdbvh_pass_ms"] = kdbvh.pass_ms;
  json["linear_ms"] = or_null(linear.ms);
  json["kdbvh_ms"] = or_null(kdbvh.ms);
  json["speedup"] = or_null(speedup(p, AccelKind::kKdBvh));
  json["bvh_ms"] = or_null(ms_of(p, AccelKind::kBvh));
  json["bvh_speedup"] = or_null(speedup(p, AccelKind::kBvh));
  json["validation"] = {{"stride", p.validation.stride},
                        {"rays", p.validation.rays},
                        {"hit_pixels", p.validation.hit_pixels},
                        {"rule",
                         "exact kinds: same shape and t on every ray checked; embree: other shape on at "
                         "most 0.1% of the hit rays"}};
  json["scene_memory"] = memory_json(p.scene_memory, p.n);
  json["accels"] = Json::array();
  for (const SweepAccel& a : p.accels) json["accels"].push_back(accel_json(p, a));
  return json;
}

Json crossover_json(const Crossover& c) {
  const std::string tree = accel_name(c.tree);
  Json json;
  json["tree"] = tree;
  json["status"] = c.status;
  json["n"] = or_null(c.n);
  json["below_n"] = or_null(c.below_n);
  json["above_n"] = or_null(c.above_n);
  json["method"] = "smallest N from which " + tree + " is faster at every larger N timed; log(linear/" + tree +
                   ") interpolated linearly in log N between the two sweep points around it";
  return json;
}

Json scene_json(const SweepScene& probe) {
  Json scene;
  scene["camera_eye"] = as_list(probe.camera.eye);
  scene["camera_ry"] = probe.camera.ry;
  scene["camera_looks_along"] = as_list(-(probe.camera.orientation * Vec3::UnitZ()));
  scene["region_min"] = as_list(probe.region.min());
  scene["region_max"] = as_list(probe.region.max());
  scene["size_at_n1"] = probe.size;
  scene["size_law"] = "size(N) = size_at_n1 * N^(-1/3)";
  return scene;
}

}  // namespace

std::string sweep_table_header(SweepKind kind, const SweepSettings& s) {
  char text[320];
  std::snprintf(text, sizeof text, "%s: %dx%d = %d rays per frame, 1 thread, median of %d interleaved passes\n",
                sweep_kind_name(kind).c_str(), s.width, s.height, s.width * s.height, s.passes);
  std::string header = text;
  std::string names_ms, names_build;
  for (const AccelInfo& info : accel_table()) {
    std::snprintf(text, sizeof text, " %9s", info.name);
    names_ms += text;
    std::snprintf(text, sizeof text, " %8s", info.name);
    names_build += text;
  }
  std::snprintf(text, sizeof text, "%9s %-*s | %-*s | %7s %5s %6s %s\n", "", int(names_ms.size()) - 1, "ms per frame",
                int(names_build.size()) - 1, "build ms", "KdBVH", "", "", "validated on");
  header += text;
  std::snprintf(text, sizeof text, "%9s%s |%s | %7s %5s %6s %s\n", "N", names_ms.c_str(), names_build.c_str(), "boxes",
                "depth", "hit %", "(rays)");
  return header + text;
}

std::string sweep_table_row(const SweepPoint& p) {
  char text[64];
  std::snprintf(text, sizeof text, "%9zu", p.n);
  std::string row = text, builds;
  for (const SweepAccel& a : p.accels) {
    if (a.ms)
      std::snprintf(text, sizeof text, " %9.4g", *a.ms);
    else
      std::snprintf(text, sizeof text, " %9s", "-");
    row += text;
    std::snprintf(text, sizeof text, " %8.3g", a.build_ms);
    builds += text;
  }
  row += " |" + builds + " |";
  std::snprintf(text, sizeof text, " %7zu %5d %5.1f%% ", p.tree.nodes, p.tree.depth,
                100.0 * double(p.hit_pixels) / double(p.rays));
  row += text;
  if (p.validation.stride == 1)
    std::snprintf(text, sizeof text, "all %zu", p.validation.rays);
  else
    std::snprintf(text, sizeof text, "%zu, 1 in %zu: linear not timed", p.validation.rays, p.validation.stride);
  return row + text + "\n";
}

std::string crossover_line(SweepKind kind, const Crossover& c) {
  const std::string tree = accel_name(c.tree);
  char text[320];
  if (c.status == "between")
    std::snprintf(text, sizeof text,
                  "%s crossover, linear vs %s: %s faster from N = %.1f on (slower at N = %zu, faster at N = %zu and "
                  "above; log-linear interpolation)\n",
                  sweep_kind_name(kind).c_str(), tree.c_str(), tree.c_str(), *c.n, *c.below_n, *c.above_n);
  else if (c.status == "at_first")
    std::snprintf(text, sizeof text, "%s crossover, linear vs %s: %s faster at every N measured, from N = %.0f\n",
                  sweep_kind_name(kind).c_str(), tree.c_str(), tree.c_str(), *c.n);
  else
    std::snprintf(text, sizeof text, "%s crossover, linear vs %s: not reached (%s not faster at the largest N timed)\n",
                  sweep_kind_name(kind).c_str(), tree.c_str(), tree.c_str());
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
  json["accels"] = Json::array();
  for (const AccelInfo& info : accel_table()) json["accels"].push_back(info.name);
  return json;
}

Json sweep_json(SweepKind kind, const std::vector<SweepPoint>& points, const std::vector<Crossover>& crossovers,
                std::uint64_t seed) {
  // What one shape object occupies, not counting the heap's own overhead per allocation (the
  // points' scene_memory does): the course's linear list read all of them for every ray.
  const std::size_t shape_bytes = kind == SweepKind::kSpheres ? sizeof(Sphere) : sizeof(Triangle);
  Json json;
  json["kind"] = sweep_kind_name(kind);
  json["shape_bytes"] = shape_bytes;
  json["scene"] = scene_json(make_sweep_scene(kind, 1, seed));  // the scene at N = 1 shows the layout
  json["memory_note"] = kMemoryNote;
  json["points"] = Json::array();
  for (const SweepPoint& p : points) json["points"].push_back(point_json(p));
  for (const Crossover& c : crossovers)
    json[c.tree == AccelKind::kKdBvh ? std::string("crossover") : "crossover_" + accel_name(c.tree)] =
        crossover_json(c);
  return json;
}

}  // namespace raycast
