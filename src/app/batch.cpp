#include "app/batch.h"

#include <chrono>
#include <cstdio>

#include "app/progress_bar.h"
#include "core/atomic_file.h"
#include "core/json_writer.h"
#include "render/frame_files.h"
#include "render/renderer.h"
#include "render/timing.h"

namespace raycast {
namespace {

int image_width(const Scene& scene, const Options& options) { return options.width.value_or(scene.width); }
int image_height(const Scene& scene, const Options& options) { return options.height.value_or(scene.height); }

}  // namespace

std::string render_json(const Scene& scene, AccelKind accel, int width, int height, int threads, double build_ms,
                        double render_ms, long long rays) {
  return JsonObject()
      .add("scene", scene.path)
      .add("width", width)
      .add("height", height)
      .add("accel", accel_name(accel))
      .add("threads", threads)
      .add("shapes", scene.shapes.size())
      .add("triangles", scene.triangle_count)
      .add("build_ms", build_ms)
      .add("render_ms", render_ms)
      .add("rays_per_s", render_ms > 0 ? double(rays) / (render_ms / 1000.0) : 0.0)
      .str();
}

int write_images(const Scene& scene, const Options& options) {
  const int width = image_width(scene, options);
  const int height = image_height(scene, options);

  const auto build_start = std::chrono::steady_clock::now();
  const std::unique_ptr<Accelerator> accelerator = make_accelerator(options.accel, scene.shapes);
  const double build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - build_start).count();

  Frame frame;
  RenderStats stats;
  {
    ProgressBar bar(!options.quiet);
    RenderOptions render_options;
    render_options.threads = options.threads;
    render_options.progress = [&](int done, int total) { bar.update(double(done) / total, "rendering"); };
    stats = render(scene, scene.camera, *accelerator, width, height, frame, render_options);
  }

  try {
    write_frame_files(
        *options.write_dir, frame, options.depth_range,
        render_json(scene, options.accel, width, height, stats.threads, build_ms, stats.render_ms, stats.rays));
  } catch (const FileError& error) {
    std::fprintf(stderr, "raycast: %s\n", error.what());
    return 1;
  }
  if (!options.quiet)
    std::printf("%s: %dx%d, %zu shapes, %s, build %.1f ms, render %.1f ms on %d threads (%.2f Mrays/s) -> %s\n",
                scene.path.c_str(), width, height, scene.shapes.size(), accel_name(options.accel).c_str(), build_ms,
                stats.render_ms, stats.threads, stats.rays / (stats.render_ms * 1000.0), options.write_dir->c_str());
  return 0;
}

int print_timing(const Scene& scene, const Options& options) {
  TimingOptions timing_options;
  timing_options.passes = *options.time_passes;
  timing_options.threads = options.threads > 0 ? options.threads : 1;  // the course's table is single-threaded
  TimingResult result;
  {
    ProgressBar bar(!options.quiet);
    timing_options.progress = [&](double fraction, const std::string& stage) { bar.update(fraction, stage); };
    result = run_timing(scene, image_width(scene, options), image_height(scene, options), timing_options);
  }
  std::fputs((options.json ? timing_json(result) + "\n" : timing_table(result)).c_str(), stdout);
  return 0;
}

}  // namespace raycast
