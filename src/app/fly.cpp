#include "app/fly.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/interrupt.h"
#include "app/progress_bar.h"
#include "core/file_name_text.h"
#include "core/json_text.h"
#include "core/statistics.h"
#include "core/stopwatch.h"
#include "render/orbit.h"
#include "viewer/render_job.h"

namespace raycast {
namespace {

constexpr std::chrono::milliseconds kBarInterval{50};  // how often the bar moves within a frame

// The value below which fraction of the sorted values lie (nearest rank).
double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t rank = std::size_t(std::ceil(fraction * double(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

// The frames flown: each one's time, and the threads that rendered them.
struct Flight {
  std::vector<double> frame_ms;  // from start() to the finished frame, as the window waits for it
  int threads = 0;
};

// Waits for the job's frame (number frame of frames), moving the bar meanwhile; on Ctrl-C it
// cancels the frame, which then comes back with stats.cancelled set.
PassResult wait_for_frame(RenderJob& job, ProgressBar& bar, int frame, int frames,
                          const std::atomic<bool>& interrupted) {
  const std::string label = "frame " + std::to_string(frame + 1) + " of " + std::to_string(frames);
  for (;;) {
    // Asleep until the frame ends: a poll would wake this thread thousands of times a second,
    // taking turns on the cores the frame's workers need.
    if (std::optional<PassResult> pass = job.wait_finished(kBarInterval)) {
      bar.update(double(frame + 1) / frames, label);
      return *pass;
    }
    if (interrupted) {
      job.cancel();
      // A frame cancelled before it began never reports: it ended all the same.
      if (std::optional<PassResult> pass = job.take_finished()) return *pass;
      PassResult never_begun;
      never_begun.stats.cancelled = true;
      return never_begun;
    }
    const double rows = double(job.rows_done()) / std::max(1, job.rows_total());
    bar.update((frame + rows) / frames, label);
  }
}

// Renders the orbit's frames until all are done or Ctrl-C comes.
Flight fly(const Scene& scene, const Accelerator& structure, ImageSize size, int frames, const Options& options,
           const std::atomic<bool>& interrupted) {
  RenderJob job(options.threads);
  ProgressBar bar(!options.quiet);
  Flight flight;
  const Vec3 centre = scene_centre(scene);
  for (int frame = 0; frame < frames && !interrupted; ++frame) {
    const Stopwatch clock;
    job.start(scene, orbit_camera(scene.camera, centre, frame, frames), structure, size.width, size.height);
    const PassResult pass = wait_for_frame(job, bar, frame, frames, interrupted);
    if (pass.stats.cancelled) break;  // a frame cut short is no frame time
    flight.frame_ms.push_back(clock.elapsed_ms());
    flight.threads = pass.stats.threads;
  }
  return flight;
}

void print_flight(const Scene& scene, const Options& options, ImageSize size, double build_ms, const Flight& flight) {
  const std::vector<double>& frame_ms = flight.frame_ms;
  const double median_ms = median(frame_ms), p95_ms = percentile(frame_ms, 0.95);
  const double fps = median_ms > 0 ? 1000.0 / median_ms : 0;
  if (options.json) {
    Json json;
    json["scene"] = file_name_text(scene.path);
    json["accel"] = accel_name(options.accel);
    json["width"] = size.width;
    json["height"] = size.height;
    json["threads"] = flight.threads;
    json["frames"] = frame_ms.size();  // the frames done: fewer than asked after a Ctrl-C
    json["build_ms"] = build_ms;
    json["frame_ms"] = frame_ms;
    json["median_ms"] = median_ms;
    json["p95_ms"] = p95_ms;
    json["median_fps"] = fps;
    std::printf("%s\n", json_text(json).c_str());
  } else {
    std::printf(
        "%s: %d frames of %dx%d on an orbit, %s, %d thread%s (build %.1f ms)\n"
        "frame ms: median %.2f, 95th percentile %.2f; %.1f fps (median)\n",
        scene.path.c_str(), int(frame_ms.size()), size.width, size.height, accel_name(options.accel).c_str(),
        flight.threads, flight.threads == 1 ? "" : "s", build_ms, median_ms, p95_ms, fps);
  }
}

}  // namespace

int run_fly(const Scene& scene, const Options& options) {
  const ImageSize size = image_size(options, scene);
  const int frames = *options.fly_frames;
  const std::atomic<bool>& interrupted = interrupt_flag();
  const BuiltAccelerator built = build_accelerator(options.accel, scene.shapes);
  const Flight flight = fly(scene, *built.structure, size, frames, options, interrupted);
  if (interrupted && flight.frame_ms.empty()) {
    std::fprintf(stderr, "raycast --fly: interrupted before the first frame ended\n");
    return kExitInterrupted;
  }
  print_flight(scene, options, size, built.build_ms, flight);
  if (!interrupted) return 0;
  // What finished is still worth seeing: the statistics above are of the frames done.
  std::fprintf(stderr, "raycast --fly: interrupted after %zu of %d frames\n", flight.frame_ms.size(), frames);
  return kExitInterrupted;
}

}  // namespace raycast
