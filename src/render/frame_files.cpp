#include "render/frame_files.h"

#include <filesystem>
#include <system_error>

#include "core/atomic_file.h"
#include "core/image_io.h"
#include "core/json_text.h"

namespace raycast {
namespace {

std::vector<float> flatten(const std::vector<Vec3f>& pixels) {
  std::vector<float> values;
  values.reserve(pixels.size() * 3);
  for (const Vec3f& p : pixels) values.insert(values.end(), {p.x(), p.y(), p.z()});
  return values;
}

}  // namespace

RenderRecord render_record(const Scene& scene, AccelKind accel, double build_ms, const RenderStats& stats) {
  return RenderRecord{scene.path, scene.shapes.size(), scene.triangle_count, accel, build_ms, stats};
}

std::string render_json(const RenderRecord& record, int width, int height) {
  Json json;
  json["scene"] = record.scene;
  json["width"] = width;
  json["height"] = height;
  json["accel"] = accel_name(record.accel);
  json["threads"] = record.stats.threads;
  json["shapes"] = record.shapes;
  json["triangles"] = record.triangles;
  json["build_ms"] = record.build_ms;
  json["render_ms"] = record.stats.render_ms;
  json["rays_per_s"] = rays_per_second(record.stats);
  return json_text(json);
}

std::vector<std::string> write_frame_files(const std::string& dir, const Frame& frame, const DepthRange& depth_range,
                                           const RenderRecord& record) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir))
    throw FileError(dir + ": cannot create the output folder: " + error.message());

  std::vector<std::string> written;
  auto path_of = [&](const std::string& name) { return (std::filesystem::path(dir) / name).string(); };
  for (const ImageMode mode : kImageModes) {
    const std::string path = path_of(image_mode_name(mode) + ".png");
    write_png(path, frame.width, frame.height, to_rgb8(frame, mode, depth_range));
    written.push_back(path);
  }
  write_pfm(path_of("diffuse.pfm"), frame.width, frame.height, 3, flatten(frame.diffuse));
  write_pfm(path_of("depth.pfm"), frame.width, frame.height, 1, frame.depth);
  write_pfm(path_of("normal.pfm"), frame.width, frame.height, 3, flatten(frame.normal));
  write_file_atomically(path_of("render.json"), render_json(record, frame.width, frame.height) + "\n");
  for (const char* name : {"diffuse.pfm", "depth.pfm", "normal.pfm", "render.json"}) written.push_back(path_of(name));
  return written;
}

}  // namespace raycast
