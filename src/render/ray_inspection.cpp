#include "render/ray_inspection.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/parse_number.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

namespace raycast {
namespace {

// 40121 as "40,121".
std::string grouped(std::size_t value) {
  std::string digits = std::to_string(value);
  for (int at = int(digits.size()) - 3; at > 0; at -= 3) digits.insert(std::size_t(at), ",");
  return digits;
}

// "1 box", "40,121 shapes".
std::string counted(std::size_t count, const char* one, const char* many) {
  return grouped(count) + " " + (count == 1 ? one : many);
}

std::string t_text(double t) {
  if (std::isnan(t)) return "-";
  if (std::isinf(t)) return "none";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", t);
  return text;
}

const char* kind_of(const Shape* shape) {
  if (!shape) return "shape";
  if (exactly<Triangle>(shape)) return "triangle";
  if (exactly<Sphere>(shape)) return "sphere";
  if (exactly<Box>(shape)) return "box";
  if (exactly<Cylinder>(shape)) return "cylinder";
  return "shape";
}

// The file of the mesh command source is, as the scene named it.
std::string mesh_file_of(const Scene& scene, const ShapeSource& source) {
  std::size_t mesh = 0;
  for (const ShapeSource& other : scene.sources) {
    if (&other == &source) break;
    mesh += other.command == "mesh";
  }
  if (mesh >= scene.mesh_files.size()) return "mesh";
  return std::filesystem::path(scene.mesh_files[mesh]).filename().string();
}

bool is_linear(const PixelInspection& inspection) { return inspection.accel == "linear"; }

// The ordinal of step among the walk's steps of its kind, from 1.
std::size_t ordinal_of_kind(const RayWalk& walk, std::size_t step) {
  std::size_t ordinal = 0;
  for (std::size_t i = 0; i <= step; ++i) ordinal += walk.steps[i].is_box == walk.steps[step].is_box;
  return ordinal;
}

std::string box_line(const PixelInspection& inspection, std::size_t index) {
  const WalkStep& step = inspection.walk.steps[index];
  std::string line = "box " + grouped(ordinal_of_kind(inspection.walk, index)) + " of " +
                     grouped(inspection.walk.box_steps()) + ", level " + std::to_string(step.level) + ": ";
  const bool queued = !std::isnan(step.bound);
  switch (step.outcome) {
    case WalkOutcome::kMissed: line += "missed"; break;
    case WalkOutcome::kOpened:
      line += "entered at t " + t_text(step.t);
      if (queued) line += ", queued with bound " + t_text(step.bound);
      line += ", best so far " + t_text(step.best) + ": opened";
      break;
    default:
      if (queued)
        line += "enters at t " + t_text(step.t) + ", its bound " + t_text(step.bound) + " not below the best " +
                t_text(step.best_when_skipped) + ": skipped";
      else
        line += "enters at t " + t_text(step.t) + ", beyond the best " + t_text(step.best_when_skipped) + ": skipped";
      break;
  }
  return line;
}

std::string shape_line(const Scene& scene, const WalkStep& step) {
  std::string line = shape_label(scene, step.shape) + ": ";
  switch (step.outcome) {
    case WalkOutcome::kHit:
      line += "hit at t " + t_text(step.t) +
              (std::isinf(step.best) ? ", the first hit" : ", the new best (was " + t_text(step.best) + ")");
      break;
    case WalkOutcome::kFarther:
      line += "hit at t " + t_text(step.t) + ", not nearer than the best " + t_text(step.best);
      break;
    default: line += "missed"; break;
  }
  return line;
}

const char* step_kind(const WalkStep& step) { return step.is_box ? "box" : "shape"; }

Json vector_json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }
Json t_json(double t) { return std::isfinite(t) ? Json(t) : Json(nullptr); }

}  // namespace

PixelInspection inspect_pixel(const Scene& scene, const Camera& camera, int width, int height,
                              const Accelerator& accelerator, const std::string& accel_name, int x, int y) {
  PixelInspection inspection;
  inspection.x = x;
  inspection.y = y;
  inspection.width = width;
  inspection.height = height;
  inspection.accel = accel_name;
  // The renderer counts rows from the bottom.
  inspection.ray = camera.image_rays(width, height).ray(x, height - 1 - y);
  inspection.hit = accelerator.closest_hit_walked(inspection.ray, Interval{}, inspection.walk);
  label_beyond_best(inspection.walk, scene.shapes, inspection.ray, Interval{});
  return inspection;
}

std::string shape_label(const Scene& scene, std::size_t shape_index) {
  const ShapeSource* source = scene.source_of(shape_index);
  const Shape* shape = shape_index < scene.shapes.size() ? scene.shapes[shape_index].get() : nullptr;
  const std::string name = std::string(kind_of(shape)) + " " + grouped(shape_index);
  if (!source) return name;
  if (source->command == "mesh")
    return name + " (" + mesh_file_of(scene, *source) + " triangle " + grouped(shape_index - source->first_shape) + ")";
  return name + " (line " + std::to_string(source->line) + ")";
}

std::string describe_step(const Scene& scene, const PixelInspection& inspection, std::size_t step) {
  if (step >= inspection.walk.steps.size()) return "";
  const WalkStep& s = inspection.walk.steps[step];
  return s.is_box ? box_line(inspection, step) : shape_line(scene, s);
}

std::string walk_summary(const Scene& scene, const PixelInspection& inspection) {
  const RayWalk& walk = inspection.walk;
  std::string line = inspection.accel + ", pixel " + std::to_string(inspection.x) + ", " + std::to_string(inspection.y);
  const std::string hit =
      inspection.hit ? shape_label(scene, inspection.hit->shape_index) + " at t " + t_text(inspection.hit->hit.t)
                     : "nothing";
  if (!walk.steps_known) return line + ": " + inspection.accel + " cannot tell its steps, only the hit: " + hit;
  if (is_linear(inspection)) {
    std::size_t hits = 0;
    for (const WalkStep& step : walk.steps) hits += !step.is_box && step.outcome != WalkOutcome::kMiss;
    return line + ": " + counted(walk.shape_steps(), "shape", "shapes") + " tested, " + grouped(hits) + " hit" +
           (inspection.hit ? ", the nearest is " + hit : "");
  }
  return line + ": " + counted(walk.box_steps(), "box", "boxes") + " and " +
         counted(walk.shape_steps(), "shape", "shapes") + " tested, " + (inspection.hit ? "hit " + hit : "hit nothing");
}

std::vector<std::size_t> steps_to_show(const PixelInspection& inspection) {
  std::vector<std::size_t> steps;
  const bool linear = is_linear(inspection);
  for (std::size_t i = 0; i < inspection.walk.steps.size(); ++i) {
    const WalkStep& step = inspection.walk.steps[i];
    if (!linear || (!step.is_box && step.outcome != WalkOutcome::kMiss)) steps.push_back(i);
  }
  return steps;
}

std::string walk_table(const Scene& scene, const PixelInspection& inspection, std::size_t max_rows) {
  std::string table = walk_summary(scene, inspection) + "\n";
  if (!inspection.walk.steps_known) return table;
  char row[160];
  std::snprintf(row, sizeof row, "%8s  %-5s  %9s  %5s  %10s  %-8s  %10s\n", "step", "kind", "id", "level", "t",
                "outcome", "best");
  table += row;
  const std::vector<std::size_t> shown = steps_to_show(inspection);
  std::size_t rows = 0, boxes_before = 0, counted_to = 0;  // box steps before shown's current one
  for (const std::size_t index : shown) {
    for (; counted_to < index; ++counted_to) boxes_before += inspection.walk.steps[counted_to].is_box;
    if (rows++ == max_rows) {
      table += "... " + grouped(shown.size() - max_rows) + " more steps (inspect.json of --inspect holds them all)\n";
      break;
    }
    const WalkStep& step = inspection.walk.steps[index];
    const std::string id = step.is_box ? grouped(boxes_before + 1) : grouped(step.shape);
    const std::string level = step.is_box ? std::to_string(step.level) : "";
    const double best = step.outcome == WalkOutcome::kSkipped ? step.best_when_skipped : step.best;
    std::snprintf(row, sizeof row, "%8zu  %-5s  %9s  %5s  %10s  %-8s  %10s\n", index + 1, step_kind(step), id.c_str(),
                  level.c_str(), t_text(step.t).c_str(), outcome_name(step.outcome), t_text(best).c_str());
    table += row;
  }
  return table;
}

Json inspection_json(const PixelInspection& inspection) {
  Json json;
  json["pixel"] = Json::array({inspection.x, inspection.y});
  json["accel"] = inspection.accel;
  json["ray"] =
      Json{{"origin", vector_json(inspection.ray.origin)}, {"direction", vector_json(inspection.ray.direction)}};
  json["steps_known"] = inspection.walk.steps_known;
  Json steps = Json::array();
  for (const WalkStep& step : inspection.walk.steps) {
    Json entry;
    entry["kind"] = step_kind(step);
    if (step.is_box) {
      entry["box"] = Json::array({vector_json(step.box.min()), vector_json(step.box.max())});
      entry["level"] = step.level;
      entry["t_enter"] = t_json(step.t);
      if (!std::isnan(step.bound)) entry["bound"] = step.bound;
    } else {
      entry["shape"] = step.shape;
      entry["t"] = t_json(step.t);
    }
    entry["outcome"] = outcome_name(step.outcome);
    entry["best"] = t_json(step.outcome == WalkOutcome::kSkipped ? step.best_when_skipped : step.best);
    steps.push_back(std::move(entry));
  }
  json["steps"] = std::move(steps);
  if (inspection.hit)
    json["hit"] = Json{{"shape", inspection.hit->shape_index},
                       {"t", inspection.hit->hit.t},
                       {"normal", vector_json(inspection.hit->hit.normal)}};
  else
    json["hit"] = nullptr;
  const bool counted = inspection.walk.steps_known;
  json["box_tests"] = counted ? Json(inspection.walk.counts.box_tests) : Json(nullptr);
  json["shape_tests"] = counted ? Json(inspection.walk.counts.shape_tests) : Json(nullptr);
  return json;
}

std::optional<PixelChoice> parse_pixel(const std::string& text, std::string& error) {
  const std::size_t comma = text.find(',');
  const auto number = [](const std::string& part) { return parse_whole_number(part, 0, 1'000'000'000); };
  const std::optional<long long> x = comma == std::string::npos ? std::nullopt : number(text.substr(0, comma));
  const std::optional<long long> y = comma == std::string::npos ? std::nullopt : number(text.substr(comma + 1));
  if (!x || !y) {
    error =
        "expected the pixel as X,Y, two whole numbers counted from the top left (such as 200,150), not '" + text + "'";
    return std::nullopt;
  }
  return PixelChoice{int(*x), int(*y)};
}

bool pixel_inside(const PixelChoice& pixel, int width, int height, std::string& error) {
  if (pixel.x < width && pixel.y < height) return true;
  error = "pixel " + std::to_string(pixel.x) + "," + std::to_string(pixel.y) + " is outside the " +
          std::to_string(width) + "x" + std::to_string(height) + " image (x from 0 to " + std::to_string(width - 1) +
          ", y from 0 to " + std::to_string(height - 1) + ")";
  return false;
}

}  // namespace raycast
