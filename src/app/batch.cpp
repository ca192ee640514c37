#include "app/batch.h"

#include <cstdio>
#include <optional>

#include "app/inspect_file.h"
#include "app/interrupt.h"
#include "app/progress_bar.h"
#include "app/render_once.h"
#include "core/atomic_file.h"
#include "core/output_folder.h"
#include "render/frame_files.h"
#include "render/timing.h"

namespace raycast {
namespace {

void report_written(const Scene& scene, const Options& options, const ImageSize& size, const RenderedFrame& result) {
  const RenderStats& stats = result.record.stats;
  if (!options.quiet)
    std::printf(
        "%s: %dx%d, %zu shapes, %s, build %.1f ms, render %.1f ms on %d thread%s (%.2f Mrays/s), "
        "cost pass %.1f ms -> %s\n",
        scene.path.c_str(), size.width, size.height, scene.shapes.size(), accel_name(options.accel).c_str(),
        result.record.build_ms, stats.render_ms, stats.threads, stats.threads == 1 ? "" : "s",
        rays_per_second(stats) / 1e6, result.record.cost_pass_ms, options.write_dir->c_str());
}

std::string timing_text(const TimingResult& result, const Options& options) {
  if (options.json) return timing_json(result) + "\n";
  return options.markdown ? timing_markdown(result) : timing_table(result);
}

}  // namespace

int write_images(const Scene& scene, const Options& options) {
  const ImageSize size = image_size(options, scene);
  try {
    OutputFolder folder(*options.write_dir);  // before the render: a folder we cannot use is said at once
    const RenderedFrame result =
        render_once(scene, scene.camera, options.accel, size.width, size.height, options.threads, options.quiet);
    add_frame_files(folder, result.frame, options.depth_range, result.record);
    std::optional<PixelInspection> inspection;
    if (options.inspect)
      inspection =
          add_inspect_file(folder, scene, scene.camera, size, *result.built.structure, options.accel, *options.inspect);
    folder.commit();
    report_written(scene, options, size, result);
    if (inspection) print_walk(scene, *inspection, options.quiet);
  } catch (const FileError& error) {
    std::fprintf(stderr, "raycast: %s\n", error.what());
    return 1;
  }
  return 0;
}

int print_timing(const Scene& scene, const Options& options) {
  TimingOptions timing_options;
  timing_options.passes = *options.time_passes;
  timing_options.threads = options.threads > 0 ? options.threads : 1;  // the course's table is single-threaded
  timing_options.kinds = options.accel_list;                           // empty: every structure
  timing_options.cancel = &interrupt_flag();
  TimingResult result;
  {
    ProgressBar bar(!options.quiet);
    timing_options.progress = [&](double fraction, const std::string& stage) { bar.update(fraction, stage); };
    if (!options.quiet)
      timing_options.estimated = [&](const TimingEstimate& estimate) {
        bar.finish();  // the line goes above the bar, which the next update draws again
        std::fprintf(stderr, "raycast --time: %s\n", estimate_line(estimate).c_str());
      };
    const ImageSize size = image_size(options, scene);
    result = run_timing(scene, size.width, size.height, timing_options);
  }
  if (!result.measured_anything()) {
    std::fprintf(stderr, "raycast --time: interrupted while %s: nothing was measured yet\n", result.stopped_in.c_str());
    return kExitInterrupted;
  }
  // Interrupted, what was measured is still worth seeing: the builds, the estimate's samples and
  // the passes that finished, as after the window's `t` cancel.
  std::fputs(timing_text(result, options).c_str(), stdout);
  if (!result.cancelled) return 0;
  std::fprintf(stderr, "raycast --time: interrupted after %d pass%s\n", result.passes_done(),
               result.passes_done() == 1 ? "" : "es");
  return kExitInterrupted;
}

}  // namespace raycast
