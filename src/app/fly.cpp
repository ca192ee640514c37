#include "app/fly.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "core/file_name_text.h"
#include "core/json_text.h"
#include "core/statistics.h"
#include "core/stopwatch.h"
#include "render/orbit.h"
#include "viewer/render_job.h"

namespace raycast {
namespace {

// The value below which fraction of the sorted values lie (nearest rank).
double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t rank = std::size_t(std::ceil(fraction * double(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

}  // namespace

int run_fly(const Scene& scene, const Options& options) {
  const ImageSize size = image_size(options, scene);
  const int frames = *options.fly_frames;
  const BuiltAccelerator built = build_accelerator(options.accel, scene.shapes);
  RenderJob job(options.threads);
  std::vector<double> frame_ms;  // from start() to the finished frame, as the window waits for it
  int threads = 0;
  const Vec3 centre = scene_centre(scene);
  for (int frame = 0; frame < frames; ++frame) {
    const Camera camera = orbit_camera(scene.camera, centre, frame, frames);
    const Stopwatch clock;
    job.start(scene, camera, *built.structure, size.width, size.height);
    std::optional<PassResult> pass;
    while (!(pass = job.take_finished())) std::this_thread::sleep_for(std::chrono::microseconds(100));
    frame_ms.push_back(clock.elapsed_ms());
    threads = pass->stats.threads;
  }
  const double median_ms = median(frame_ms), p95_ms = percentile(frame_ms, 0.95);
  const double fps = median_ms > 0 ? 1000.0 / median_ms : 0;
  if (options.json) {
    Json json;
    json["scene"] = file_name_text(scene.path);
    json["accel"] = accel_name(options.accel);
    json["width"] = size.width;
    json["height"] = size.height;
    json["threads"] = threads;
    json["frames"] = frames;
    json["build_ms"] = built.build_ms;
    json["frame_ms"] = frame_ms;
    json["median_ms"] = median_ms;
    json["p95_ms"] = p95_ms;
    json["median_fps"] = fps;
    std::printf("%s\n", json_text(json).c_str());
  } else {
    std::printf("%s: %d frames of %dx%d on an orbit, %s, %d thread%s (build %.1f ms)\n"
                "frame ms: median %.2f, 95th percentile %.2f; %.1f fps (median)\n",
                scene.path.c_str(), frames, size.width, size.height, accel_name(options.accel).c_str(), threads,
                threads == 1 ? "" : "s", built.build_ms, median_ms, p95_ms, fps);
  }
  return 0;
}

}  // namespace raycast
