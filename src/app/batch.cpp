#include "app/batch.h"

#include <cstdio>

#include "app/progress_bar.h"
#include "app/render_once.h"
#include "core/atomic_file.h"
#include "render/frame_files.h"
#include "render/timing.h"

namespace raycast {

int write_images(const Scene& scene, const Options& options) {
  const ImageSize size = image_size(options, scene);
  const RenderedFrame result =
      render_once(scene, scene.camera, options.accel, size.width, size.height, options.threads, options.quiet);
  try {
    write_frame_files(*options.write_dir, result.frame, options.depth_range, result.record);
  } catch (const FileError& error) {
    std::fprintf(stderr, "raycast: %s\n", error.what());
    return 1;
  }
  const RenderStats& stats = result.record.stats;
  if (!options.quiet)
    std::printf("%s: %dx%d, %zu shapes, %s, build %.1f ms, render %.1f ms on %d threads (%.2f Mrays/s) -> %s\n",
                scene.path.c_str(), size.width, size.height, scene.shapes.size(), accel_name(options.accel).c_str(),
                result.record.build_ms, stats.render_ms, stats.threads, rays_per_second(stats) / 1e6,
                options.write_dir->c_str());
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
    const ImageSize size = image_size(options, scene);
    result = run_timing(scene, size.width, size.height, timing_options);
  }
  std::fputs((options.json ? timing_json(result) + "\n" : timing_table(result)).c_str(), stdout);
  return 0;
}

}  // namespace raycast
