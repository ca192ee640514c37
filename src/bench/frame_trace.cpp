#include "bench/frame_trace.h"

#include <algorithm>

#include "core/stopwatch.h"

namespace raycast {

std::vector<Ray> frame_rays(const Camera& camera, int width, int height) {
  std::vector<Ray> rays;
  rays.reserve(std::size_t(width) * std::size_t(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) rays.push_back(camera.primary_ray(x, y, width, height));
  return rays;
}

std::vector<PixelAnswer> trace_answers(const Accelerator& accelerator, const std::vector<Ray>& rays) {
  std::vector<PixelAnswer> answers;
  answers.reserve(rays.size());
  for (const Ray& ray : rays) {
    PixelAnswer answer;
    if (const std::optional<SceneHit> closest = accelerator.closest_hit(ray, Interval{})) {
      answer.hit = true;
      answer.shape_index = closest->shape_index;
      answer.t = closest->hit.t;
    }
    answers.push_back(answer);
  }
  return answers;
}

std::optional<std::size_t> first_disagreement(const std::vector<PixelAnswer>& a, const std::vector<PixelAnswer>& b) {
  if (a.size() != b.size()) return std::min(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i])) return i;
  return std::nullopt;
}

FrameTiming time_frames(const Accelerator& accelerator, const std::vector<Ray>& rays, int frames) {
  FrameTiming timing;
  const Stopwatch trace;
  for (int frame = 0; frame < frames; ++frame)
    for (const Ray& ray : rays) timing.hits += accelerator.closest_hit(ray, Interval{}).has_value();
  timing.ms_per_frame = trace.elapsed_ms() / frames;
  return timing;
}

}  // namespace raycast
