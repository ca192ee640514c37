#include "render/frame_files.h"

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
  return RenderRecord{scene.path, scene.shapes.size(), scene.triangle_count, camera, accel, build_ms, stats};
}

std::string render_json(const RenderRecord& record, int width, int height) {
  Json json;
  json["scene"] = record.scene;
  json["width"] = width;
  json["height"] = height;
  // As scene file lines, so that a view found in the window can be pasted back or given to --camera.
  json["camera"] = camera_line(record.camera);
  json["screen"] = screen_line(width, height);
  json["accel"] = accel_name(record.accel);
  json["threads"] = record.stats.threads;
  json["shapes"] = record.shapes;
  json["triangles"] = record.triangles;
  json["build_ms"] = record.build_ms;
  json["render_ms"] = record.stats.render_ms;
  json["rays_per_s"] = rays_per_second(record.stats);
  return json_text(json);
}

void add_frame_files(OutputFolder& folder, const Frame& frame, const DepthRange& depth_range,
                     const RenderRecord& record) {
  for (const ImageMode mode : kImageModes)
    folder.write(image_mode_name(mode) + ".png", png_bytes(frame.width, frame.height, to_rgb8(frame, mode, depth_range)));
  folder.write("diffuse.pfm", pfm_bytes(frame.width, frame.height, 3, flatten(frame.diffuse)));
  folder.write("depth.pfm", pfm_bytes(frame.width, frame.height, 1, frame.depth));
  folder.write("normal.pfm", pfm_bytes(frame.width, frame.height, 3, flatten(frame.normal)));
  folder.write("render.json", render_json(record, frame.width, frame.height) + "\n");
}

}  // namespace raycast
