#include "bench/frame_trace.h"

#include "core/cpu_clock.h"
#include "core/stopwatch.h"

namespace raycast {

std::vector<Ray> frame_rays(const Camera& camera, int width, int height) {
  std::vector<Ray> rays;
  rays.reserve(std::size_t(width) * std::size_t(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) rays.push_back(camera.primary_ray(x, y, width, height));
  return rays;
}

FrameAnswers trace_frame(const Accelerator& accelerator, const std::vector<Ray>& rays) {
  FrameAnswers answers(rays.size());
  accelerator.closest_hits(rays.data(), rays.size(), Interval{}, answers.data());
  return answers;
}

std::optional<TestsPerRay> tests_per_ray(const Accelerator& accelerator, const std::vector<Ray>& rays) {
  if (!accelerator.counts_tests() || rays.empty()) return std::nullopt;
  TraversalCounts counts;
  for (const Ray& ray : rays) accelerator.closest_hit_counted(ray, Interval{}, counts);
  const double n = double(rays.size());
  return TestsPerRay{double(counts.box_tests) / n, double(counts.shape_tests) / n};
}

Json tests_per_ray_json(const std::optional<TestsPerRay>& tests) {
  if (!tests) return nullptr;
  Json json;
  json["box_tests"] = tests->box_tests;
  json["shape_tests"] = tests->shape_tests;
  return json;
}

double single_ray_ns(const Accelerator& accelerator, const std::vector<Ray>& rays, bool counted) {
  if (rays.empty()) return 0;
  TraversalCounts counts;
  const double cpu_start = thread_cpu_ms();
  if (counted) {
    for (const Ray& ray : rays) accelerator.closest_hit_counted(ray, Interval{}, counts);
  } else {
    for (const Ray& ray : rays) accelerator.closest_hit(ray, Interval{});
  }
  return (thread_cpu_ms() - cpu_start) * 1e6 / double(rays.size());
}

FrameTiming time_frames(const Accelerator& accelerator, const std::vector<Ray>& rays, int frames) {
  FrameTiming timing;
  FrameAnswers answers(rays.size());  // allocated once: the passes time the queries, not the buffer
  const double cpu_start = thread_cpu_ms();
  const Stopwatch trace;
  for (int frame = 0; frame < frames; ++frame) {
    accelerator.closest_hits(rays.data(), rays.size(), Interval{}, answers.data());
    timing.hits += count_hits(answers);
  }
  timing.ms_per_frame = trace.elapsed_ms() / frames;
  timing.cpu_ms_per_frame = (thread_cpu_ms() - cpu_start) / frames;
  return timing;
}

}  // namespace raycast
