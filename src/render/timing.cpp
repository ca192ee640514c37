#include "render/timing.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>

#include "accel/accelerator.h"
#include "core/json_writer.h"
#include "render/renderer.h"

namespace raycast {
namespace {

double average(const std::vector<double>& values) {
  if (values.empty()) return 0;
  return std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
}

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : (values[mid - 1] + values[mid]) / 2;
}

}  // namespace

double TimingResult::linear_avg_ms() const { return average(linear_ms); }
double TimingResult::kdbvh_avg_ms() const { return average(kdbvh_ms); }
double TimingResult::linear_median_ms() const { return median(linear_ms); }
double TimingResult::kdbvh_median_ms() const { return median(kdbvh_ms); }

TimingResult run_timing(const Scene& scene, int width, int height, const TimingOptions& options) {
  TimingResult result;
  result.scene = scene.path;
  result.width = width;
  result.height = height;
  result.threads = resolve_thread_count(options.threads);

  const auto build_start = std::chrono::steady_clock::now();
  const std::unique_ptr<Accelerator> kdbvh = make_accelerator(AccelKind::kKdBvh, scene.shapes);
  result.kdbvh_build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - build_start).count();
  const std::unique_ptr<Accelerator> linear = make_accelerator(AccelKind::kLinear, scene.shapes);

  // Passes alternate linear, kdbvh, linear, ... so that a slow spell on a shared machine
  // hits both columns rather than one.
  Frame frame;
  const int total = 2 * options.passes;
  for (int pass = 0; pass < options.passes; ++pass) {
    for (const Accelerator* accel : {linear.get(), kdbvh.get()}) {
      const int done = 2 * pass + (accel == kdbvh.get());
      RenderOptions render_options;
      render_options.threads = options.threads;
      render_options.cancel = options.cancel;
      if (options.progress) {
        const std::string stage = "pass " + std::to_string(pass + 1) + " " + accel->name();
        render_options.progress = [&, stage, done](int rows_done, int rows_total) {
          options.progress((done + double(rows_done) / rows_total) / total, stage);
        };
      }
      const RenderStats stats = render(scene, scene.camera, *accel, width, height, frame, render_options);
      if (stats.cancelled) {
        result.cancelled = true;
        return result;
      }
      (accel == linear.get() ? result.linear_ms : result.kdbvh_ms).push_back(stats.render_ms);
    }
  }
  return result;
}

std::string timing_table(const TimingResult& r) {
  std::string text;
  char line[160];
  std::snprintf(line, sizeof line, "%s, %dx%d, %d thread%s\n", r.scene.c_str(), r.width, r.height, r.threads,
                r.threads == 1 ? "" : "s");
  text += line;
  text += "pass   linear ms    KdBVH ms\n";
  for (std::size_t i = 0; i < r.linear_ms.size() && i < r.kdbvh_ms.size(); ++i) {
    std::snprintf(line, sizeof line, "%4zu %11.1f %11.1f\n", i + 1, r.linear_ms[i], r.kdbvh_ms[i]);
    text += line;
  }
  std::snprintf(line, sizeof line,
                "avg  %11.1f %11.1f\nmed  %11.1f %11.1f\nspeedup factor %.1f (of the averages; %.1f of the medians)\n"
                "KdBVH build %.1f ms\n",
                r.linear_avg_ms(), r.kdbvh_avg_ms(), r.linear_median_ms(), r.kdbvh_median_ms(), r.speedup(),
                r.linear_median_ms() / r.kdbvh_median_ms(), r.kdbvh_build_ms);
  text += line;
  return text;
}

std::string timing_json(const TimingResult& r) {
  return JsonObject()
      .add("scene", r.scene)
      .add("width", r.width)
      .add("height", r.height)
      .add("threads", r.threads)
      .add("passes", r.linear_ms.size())
      .add("linear_ms", r.linear_ms)
      .add("kdbvh_ms", r.kdbvh_ms)
      .add("linear_avg_ms", r.linear_avg_ms())
      .add("kdbvh_avg_ms", r.kdbvh_avg_ms())
      .add("speedup", r.speedup())
      .add("linear_median_ms", r.linear_median_ms())
      .add("kdbvh_median_ms", r.kdbvh_median_ms())
      .add("kdbvh_build_ms", r.kdbvh_build_ms)
      .str();
}

}  // namespace raycast
