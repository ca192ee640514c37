#include "render/frame_files.h"

#include "core/file_name_text.h"
#include "core/image_io.h"
#include "core/json_text.h"
#include "scene/camera_line.h"

namespace raycast {
namespace {

std::vector<float> flatten(const std::vector<Vec3f>& pixels) {
  std::vector<float> values;
  values.reserve(pixels.size() * 3);
  for (const Vec3f& p : pixels) values.insert(values.end(), {p.x(), p.y(), p.z()});
  return values;
}

}  // namespace

RenderRecord render_record(const Scene& scene, const Camera& camera, AccelKind accel, double build_ms,
                           const RenderStats& stats) {
  RenderRecord record;
  record.scene = scene.path;
  record.shapes = scene.shapes.size();
  record.triangles = scene.triangle_count;
  record.camera = camera;
  record.accel = accel;
  record.build_ms = build_ms;
  record.stats = stats;
  return record;
}

std::string render_json(const RenderRecord& record, int width, int height) {
  Json json;
  json["scene"] = file_name_text(record.scene);
  json["width"] = width;
  json["height"] = height;
  // As scene file lines, so that a view found in the window can be pasted back or given to --camera.
  json["camera"] = camera_line(record.camera);
  json["screen"] = screen_line(width, height);
  json["accel"] = accel_name(record.accel);
  json["threads"] = record.stats.threads;
  json["threads_requested"] = record.stats.threads_requested;
  json["shapes"] = record.shapes;
  json["triangles"] = record.triangles;
  json["build_ms"] = record.build_ms;
  json["render_ms"] = record.stats.render_ms;
  json["rays_per_s"] = rays_per_second(record.stats);
  json["hit_t_min"] = record.hit_t ? Json(record.hit_t->nearest) : Json(nullptr);
  json["hit_t_max"] = record.hit_t ? Json(record.hit_t->farthest) : Json(nullptr);
  json["depth_png_near"] = record.depth_png.near_t;
  json["depth_png_far"] = record.depth_png.far_t;
  json["depth_range_auto"] = record.depth_png.automatic;
  if (record.cost) {  // Embree cannot count: its counts are null, its time is there
    const CostSummary& cost = *record.cost;
    const auto counted = [&](auto value) { return record.cost_counted ? Json(value) : Json(nullptr); };
    json["cost_pass_ms"] = record.cost_pass_ms;
    json["box_tests_per_ray"] = counted(cost.box_tests_mean);
    json["shape_tests_per_ray"] = counted(cost.shape_tests_mean);
    json["box_tests_per_ray_max"] = counted(cost.box_tests_max);
    json["shape_tests_per_ray_max"] = counted(cost.shape_tests_max);
    json["ns_per_ray"] = cost.ns_mean;
    json["ns_per_ray_max"] = cost.ns_max;
  }
  return json_text(json);
}

void add_frame_files(OutputFolder& folder, const Frame& frame, const DepthRange& depth_range,
                     const RenderRecord& record) {
  for (const ImageMode mode : kImageModes)
    folder.write(image_mode_name(mode) + ".png",
                 png_bytes(frame.width, frame.height, to_rgb8(frame, mode, depth_range)));
  folder.write("diffuse.pfm", pfm_bytes(frame.width, frame.height, 3, flatten(frame.diffuse)));
  folder.write("depth.pfm", pfm_bytes(frame.width, frame.height, 1, frame.depth));
  folder.write("normal.pfm", pfm_bytes(frame.width, frame.height, 3, flatten(frame.normal)));
  // Floats hold every whole number below 2^24 exactly: scene indices beyond it would round.
  folder.write("id.pfm",
               pfm_bytes(frame.width, frame.height, 1, std::vector<float>(frame.shape.begin(), frame.shape.end())));
  if (frame.cost.size() == std::size_t(frame.width) * frame.height) {
    const CostView view = frame.cost_counted ? CostView::kTests : CostView::kTime;
    folder.write("cost.png", png_bytes(frame.width, frame.height, cost_rgb8(frame, view)));
    std::vector<float> channels;
    channels.reserve(frame.cost.size() * 3);
    for (const RayCost& cost : frame.cost)
      channels.insert(channels.end(), {float(cost.box_tests), float(cost.shape_tests), cost.ns});
    folder.write("cost.pfm", pfm_bytes(frame.width, frame.height, 3, channels));
  }
  RenderRecord described = record;
  described.hit_t = hit_depth_span(frame);
  described.depth_png = depth_range_in_use(depth_range, described.hit_t);
  folder.write("render.json", render_json(described, frame.width, frame.height) + "\n");
}

}  // namespace raycast
