#include "bench/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "accel/accel_kinds.h"
#include "bench/frame_trace.h"
#include "core/statistics.h"
#include "core/stopwatch.h"

namespace raycast {
namespace {

// Enough frames for a pass to last min_pass_ms, from one frame's time: short frames are
// repeated so the clock's resolution and the loop's start-up do not dominate them.
int frames_for(double frame_ms, double min_pass_ms) {
  if (frame_ms <= 0) return 1000;
  return int(std::clamp(std::ceil(min_pass_ms / frame_ms), 1.0, 1e6));
}

std::string describe(const PixelAnswer& answer) {
  if (!answer.hit) return "no hit";
  char text[80];
  std::snprintf(text, sizeof text, "shape %zu at t = %.17g", answer.shape_index, answer.t);
  return text;
}

}  // namespace

SweepPoint measure_sweep_point(SweepKind kind, std::size_t n, const SweepSettings& settings) {
  const SweepScene scene = make_sweep_scene(kind, n, settings.seed);
  SweepPoint point;
  point.n = n;
  point.size = scene.size;

  BuiltAccelerator built = build_accelerator(AccelKind::kKdBvh, scene.shapes);
  const std::unique_ptr<Accelerator> kdbvh = std::move(built.structure);
  point.build_ms = built.build_ms;
  point.tree = bvh_shape(static_cast<const KdBvh&>(*kdbvh).tree());
  if (point.tree.objects != n)
    throw ValidationError(sweep_kind_name(kind) + " N=" + std::to_string(n) + ": the KdBVH reaches " +
                          std::to_string(point.tree.objects) + " shapes");
  const std::unique_ptr<Accelerator> linear = make_accelerator(AccelKind::kLinear, scene.shapes);

  // Validate, then time. The validation frames double as the warm-up and as the estimate of
  // how many frames a pass needs.
  const std::vector<Ray> rays = frame_rays(scene.camera, settings.width, settings.height);
  const Stopwatch linear_trace;
  const std::vector<PixelAnswer> expected = trace_answers(*linear, rays);
  const double linear_estimate_ms = linear_trace.elapsed_ms();
  const Stopwatch kdbvh_trace;
  const std::vector<PixelAnswer> answers = trace_answers(*kdbvh, rays);
  const double kdbvh_estimate_ms = kdbvh_trace.elapsed_ms();
  if (const std::optional<std::size_t> pixel = first_disagreement(expected, answers)) {
    const int x = int(*pixel % settings.width), y = int(*pixel / settings.width);
    throw ValidationError(sweep_kind_name(kind) + " N=" + std::to_string(n) + ": pixel (" + std::to_string(x) + ", " +
                          std::to_string(y) + "): linear finds " + describe(expected[*pixel]) + ", kdbvh finds " +
                          describe(answers[*pixel]));
  }
  point.rays = static_cast<long long>(rays.size());
  point.hit_pixels = std::count_if(expected.begin(), expected.end(), [](const PixelAnswer& a) { return a.hit; });

  const bool time_linear = !settings.linear_max_n || n <= *settings.linear_max_n;
  point.linear_frames = time_linear ? frames_for(linear_estimate_ms, settings.min_pass_ms) : 0;
  point.kdbvh_frames = frames_for(kdbvh_estimate_ms, settings.min_pass_ms);
  // Alternating passes, as raycast --time does, so a slow spell of the machine lands on both.
  for (int pass = 0; pass < settings.passes; ++pass) {
    if (time_linear) point.linear_pass_ms.push_back(time_frames(*linear, rays, point.linear_frames).ms_per_frame);
    point.kdbvh_pass_ms.push_back(time_frames(*kdbvh, rays, point.kdbvh_frames).ms_per_frame);
  }
  if (time_linear) point.linear_ms = median(point.linear_pass_ms);
  point.kdbvh_ms = median(point.kdbvh_pass_ms);
  return point;
}

}  // namespace raycast
