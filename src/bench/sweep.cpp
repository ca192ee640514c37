#include "bench/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/frame_trace.h"
#include "bench/measured_build.h"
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

std::string describe(const std::optional<SceneHit>& answer) {
  if (!answer) return "no hit";
  char text[80];
  std::snprintf(text, sizeof text, "shape %zu at t = %.17g", answer->shape_index, answer->hit.t);
  return text;
}

std::size_t validation_stride(std::size_t n, const SweepSettings& settings) {
  if (!settings.linear_max_n || n <= *settings.linear_max_n) return 1;
  return (n + *settings.linear_max_n - 1) / *settings.linear_max_n;
}

struct BuiltKind {
  const AccelInfo* info;
  std::unique_ptr<Accelerator> structure;
  double estimate_ms = 0;  // one untimed frame (the validation trace), ms
};

void check_agreement(const std::string& where, const AccelInfo& info, const FrameAnswers& expected,
                     const FrameAnswers& answers, const SweepPoint& point, SweepAccel& entry, int width) {
  const Agreement agreement = count_disagreements(expected, answers, info.exact);
  entry.other_shape_pixels = agreement.other_shape_pixels;
  if (agrees_closely_enough(agreement, info.exact, point.validation.hit_pixels)) return;
  const std::size_t sample = *agreement.first_pixel, pixel = sample * point.validation.stride;
  throw ValidationError(where + ": " + info.name + " disagrees with the linear list on " +
                        std::to_string(agreement.other_shape_pixels) + " of " + std::to_string(point.validation.rays) +
                        " rays; first at pixel (" + std::to_string(pixel % width) + ", " +
                        std::to_string(pixel / width) + "): linear finds " + describe(expected[sample]) + ", " +
                        info.name + " finds " + describe(answers[sample]));
}

// Every kind of accel_table(), each built and measured on its own.
std::vector<BuiltKind> build_every_kind(const SweepScene& scene, const std::string& where, SweepPoint& point) {
  std::vector<BuiltKind> built;
  for (const AccelInfo& info : accel_table()) {
    MeasuredBuild measured = build_measured(info.kind, scene.shapes);
    SweepAccel entry;
    entry.kind = info.kind;
    entry.build_ms = measured.build_ms;
    entry.memory = measured.memory;
    if (info.kind == AccelKind::kKdBvh) {
      point.tree = bvh_shape(static_cast<const KdBvh&>(*measured.structure).tree());
      if (point.tree.objects != point.n)
        throw ValidationError(where + ": the KdBVH reaches " + std::to_string(point.tree.objects) + " shapes");
    }
    point.accels.push_back(entry);
    built.push_back({&info, std::move(measured.structure)});
  }
  return built;
}

// Each kind against the linear list (the first row of the table). The traces double as the
// warm-up and as the estimate of how many frames a pass needs. The linear list answers every
// stride-th ray only.
void validate_every_kind(std::vector<BuiltKind>& built, const std::vector<Ray>& rays, const std::string& where,
                         int width, SweepPoint& point) {
  const std::vector<Ray> checked_rays = every_kth(rays, point.validation.stride);
  point.validation.rays = checked_rays.size();
  FrameAnswers expected;
  for (std::size_t k = 0; k < built.size(); ++k) {
    const bool is_linear = built[k].info->kind == AccelKind::kLinear;
    const Stopwatch trace;
    const FrameAnswers answers = trace_frame(*built[k].structure, is_linear ? checked_rays : rays);
    built[k].estimate_ms = trace.elapsed_ms();
    if (is_linear) {
      expected = answers;
      point.validation.hit_pixels = count_hits(expected);
      point.accels[k].tests = tests_per_ray(*built[k].structure, checked_rays);
      continue;
    }
    point.accels[k].tests = tests_per_ray(*built[k].structure, checked_rays);
    if (built[k].info->kind == AccelKind::kKdBvh) point.hit_pixels = count_hits(answers);
    check_agreement(where, *built[k].info, expected, every_kth(answers, point.validation.stride), point,
                    point.accels[k], width);
  }
}

// Passes take turns between the kinds, as raycast --time does, so that a slow spell of the
// machine lands on all of them. The linear list is timed only where it was checked on every ray.
void time_every_kind(const std::vector<BuiltKind>& built, const std::vector<Ray>& rays, const SweepSettings& settings,
                     SweepPoint& point) {
  const bool time_linear = point.validation.stride == 1;
  for (std::size_t k = 0; k < built.size(); ++k)
    if (time_linear || built[k].info->kind != AccelKind::kLinear)
      point.accels[k].frames_per_pass = frames_for(built[k].estimate_ms, settings.min_pass_ms);
  for (int pass = 0; pass < settings.passes; ++pass)
    for (std::size_t k = 0; k < built.size(); ++k) {
      SweepAccel& entry = point.accels[k];
      if (entry.frames_per_pass == 0) continue;
      const FrameTiming timing = time_frames(*built[k].structure, rays, entry.frames_per_pass);
      entry.pass_ms.push_back(timing.ms_per_frame);
      entry.pass_cpu_ms.push_back(timing.cpu_ms_per_frame);
    }
  for (SweepAccel& entry : point.accels)
    if (!entry.pass_ms.empty()) entry.ms = median(entry.pass_ms);
}

}  // namespace

const SweepAccel* find_accel(const SweepPoint& point, AccelKind kind) {
  for (const SweepAccel& entry : point.accels)
    if (entry.kind == kind) return &entry;
  return nullptr;
}

SweepPoint measure_sweep_point(SweepKind kind, std::size_t n, const SweepSettings& settings) {
  const std::string where = sweep_kind_name(kind) + " N=" + std::to_string(n);
  SweepPoint point;
  point.n = n;
  warm_up_every_kind();
  const MemoryMeter scene_meter;
  const SweepScene scene = make_sweep_scene(kind, n, settings.seed);
  point.scene_memory = scene_meter.used();
  point.size = scene.size;

  std::vector<BuiltKind> built = build_every_kind(scene, where, point);
  const std::vector<Ray> rays = frame_rays(scene.camera, settings.width, settings.height);
  point.rays = static_cast<long long>(rays.size());
  point.validation.stride = validation_stride(n, settings);
  validate_every_kind(built, rays, where, settings.width, point);
  time_every_kind(built, rays, settings, point);
  return point;
}

}  // namespace raycast
