#include "bench/accel_compare.h"

#include <algorithm>
#include <cstdio>

#include "bench/agreement.h"
#include "bench/frame_trace.h"
#include "core/cpu_clock.h"
#include "core/statistics.h"
#include "core/stopwatch.h"
#include "render/renderer.h"
#include "scene/scene_file.h"

namespace raycast {
namespace {

// The work counts are averaged over every 16th pixel's ray: a sample of thousands of rays spread
// over the whole frame, where counting all of the linear list's would cost another minute-long pass.
constexpr std::size_t kCountedRayStride = 16;
// The linear list's one-ray-at-a-time timing takes every 16th ray of that sample: a frame's
// worth would cost it minutes more, and a few hundred rays tell its ratio as well.
constexpr std::size_t kLinearTimingStride = 16;

double mrays_per_s(int rays, double ms) { return ms > 0 ? rays / (ms * 1e3) : 0; }

Json scaling_json(const ThreadScaling& s) {
  Json json;
  json["speedup"] = s.speedup;
  json["threads"] = s.threads;
  json["one_thread_cpu_share"] = s.one_thread_cpu_share;
  json["all_threads_cpu_share"] = s.all_threads_cpu_share;
  json["too_loaded_to_tell"] = too_loaded_to_tell(s);
  json["statistic"] =
      "median one-thread wall ms / median all-threads wall ms; cpu shares: median CPU ms / "
      "(median wall ms x threads)";
  return json;
}

bool machine_too_loaded(const AccelComparison& c) {
  for (const ComparedAccel& k : c.kinds)
    if (too_loaded_to_tell(thread_scaling(k, c.threads))) return true;
  return false;
}

// One line under the table: whether the speed-ups from one thread to all can be believed.
std::string machine_load_note(const AccelComparison& c) {
  double lowest_share = 1;
  for (const ComparedAccel& k : c.kinds) {
    const ThreadScaling s = thread_scaling(k, c.threads);
    lowest_share = std::min({lowest_share, s.one_thread_cpu_share, s.all_threads_cpu_share});
  }
  char text[300];
  if (machine_too_loaded(c))
    std::snprintf(text, sizeof text,
                  "the machine was too loaded to tell the thread scaling: some passes got only %.0f%% of the CPU "
                  "time their threads could have had (below %.0f%%)",
                  100 * lowest_share, 100 * kIdleCpuShare);
  else
    std::snprintf(text, sizeof text,
                  "scaling = 1-thread ms / %d-thread ms; every pass got at least %.0f%% of its threads' CPU time, "
                  "so the machine was idle enough to tell",
                  c.threads, 100 * lowest_share);
  return text;
}

// The uncounted and the counted query over the same rays. The other structures' passes in
// between leave the cache cold, and whichever ran first would pay for it (in a trial, 20% for
// the BVH): an untimed warm-up trace goes before both, and the order alternates from pass to pass.
void time_counting(const Accelerator& structure, const std::vector<Ray>& sample, int pass, ComparedAccel& compared) {
  compared.counting_rays = int(sample.size());
  single_ray_ns(structure, sample, false);
  const bool counted_first = pass % 2 == 1;
  for (bool counted : {counted_first, !counted_first})
    (counted ? compared.counted_ns_per_ray : compared.uncounted_ns_per_ray)
        .push_back(single_ray_ns(structure, sample, counted));
}

// What counting costs, one ray at a time: the second table under the comparison.
std::string counting_table(const AccelComparison& c) {
  std::string text;
  char line[256];
  text +=
      "counting, one ray at a time on one thread, CPU ns per ray, medians of the passes (the linear list: 1), "
      "the rays spread over the frame:\n";
  std::snprintf(line, sizeof line, "%-8s %8s %12s %12s %18s\n", "", "rays", "uncounted", "counted",
                "counted/uncounted");
  text += line;
  for (const ComparedAccel& k : c.kinds) {
    if (k.uncounted_ns_per_ray.empty()) continue;
    const double uncounted = median(k.uncounted_ns_per_ray), counted = median(k.counted_ns_per_ray);
    std::snprintf(line, sizeof line, "%-8s %8d %12.1f %12.1f %17.2fx\n", accel_name(k.kind).c_str(), k.counting_rays,
                  uncounted, counted, uncounted > 0 ? counted / uncounted : 0.0);
    text += line;
  }
  return text;
}

}  // namespace

ThreadScaling thread_scaling(const ComparedAccel& compared, int threads) {
  return thread_scaling(compared.one_thread_ms, compared.one_thread_cpu_ms, compared.all_threads_ms,
                        compared.all_threads_cpu_ms, threads);
}

AccelComparison compare_accelerators(const std::string& scene_path, int passes) {
  std::vector<std::string> warnings;
  const Scene scene = load_scene(scene_path, warnings);
  AccelComparison result;
  result.scene = scene_path;
  result.width = scene.width;
  result.height = scene.height;
  const std::vector<Ray> rays = frame_rays(scene.camera, scene.width, scene.height);
  const std::vector<Ray> counted_sample = every_kth(rays, kCountedRayStride);
  const std::vector<Ray> linear_timing_sample = every_kth(counted_sample, kLinearTimingStride);

  // Validate, then time: every kind against the linear list on every pixel.
  std::vector<std::unique_ptr<Accelerator>> structures;
  FrameAnswers expected;
  for (const AccelInfo& info : accel_table()) {
    BuiltAccelerator built = build_accelerator(info.kind, scene.shapes);
    ComparedAccel compared;
    compared.kind = info.kind;
    compared.build_ms = built.build_ms;
    const double cpu_start = thread_cpu_ms();
    const Stopwatch wall;
    const FrameAnswers answers = trace_frame(*built.structure, rays);
    if (info.kind == AccelKind::kLinear) {
      // The list's one timed pass on one thread is this trace: a hundred times slower than the
      // trees, it would otherwise cost minutes more on a large frame for nothing new.
      compared.one_thread_ms.push_back(wall.elapsed_ms());
      compared.one_thread_cpu_ms.push_back(thread_cpu_ms() - cpu_start);
      expected = answers;
      result.hit_pixels = count_hits(expected);
    } else {
      const Agreement agreement = count_disagreements(expected, answers, info.exact);
      compared.other_shape_pixels = agreement.other_shape_pixels;
      if (!agrees_closely_enough(agreement, info.exact, result.hit_pixels))
        throw ValidationError(scene_path + ": " + info.name + " disagrees with the linear list on " +
                              std::to_string(compared.other_shape_pixels) + " pixels");
    }
    compared.tests = tests_per_ray(*built.structure, counted_sample);
    structures.push_back(std::move(built.structure));
    result.kinds.push_back(compared);
  }

  // Passes take turns between the kinds, so that a slow spell of the machine hits all of them.
  // The linear list is timed once on one thread (its validation trace, above) and once on all.
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t k = 0; k < structures.size(); ++k) {
      const bool linear = result.kinds[k].kind == AccelKind::kLinear;
      if (pass > 0 && linear) continue;
      if (!linear) {
        const double cpu_start = thread_cpu_ms();
        const Stopwatch wall;
        trace_frame(*structures[k], rays);
        result.kinds[k].one_thread_ms.push_back(wall.elapsed_ms());
        result.kinds[k].one_thread_cpu_ms.push_back(thread_cpu_ms() - cpu_start);
      }
      if (structures[k]->counts_tests())
        time_counting(*structures[k], linear ? linear_timing_sample : counted_sample, pass, result.kinds[k]);
      Frame frame;
      const double process_cpu_start = process_cpu_ms();
      const RenderStats stats = render(scene, scene.camera, *structures[k], scene.width, scene.height, frame);
      result.kinds[k].all_threads_cpu_ms.push_back(process_cpu_ms() - process_cpu_start);
      result.kinds[k].all_threads_ms.push_back(stats.render_ms);
      result.threads = stats.threads;
    }
  }
  return result;
}

std::string comparison_table(const AccelComparison& c) {
  std::string text;
  char line[256];
  const int rays = c.width * c.height;
  std::snprintf(line, sizeof line,
                "accelerators on %s, %dx%d (%d of the pixels hit), medians of %zu passes (the linear list: 1), "
                "all = %d threads\n",
                c.scene.c_str(), c.width, c.height, c.hit_pixels,
                c.kinds.empty() ? std::size_t(0) : c.kinds.back().one_thread_ms.size(), c.threads);
  text += line;
  std::snprintf(line, sizeof line, "%-8s %10s %10s %10s %10s %10s %10s %10s %9s %8s %11s %17s\n", "", "build ms",
                "1 thr ms", "cpu ms", "Mrays/s", "all ms", "cpu ms", "Mrays/s", "vs embree", "scaling", "cpu 1 / all",
                "tests/ray box+shape");
  text += line;
  double embree_ms = 0;
  for (const ComparedAccel& k : c.kinds)
    if (k.kind == AccelKind::kEmbree) embree_ms = median(k.one_thread_ms);
  for (const ComparedAccel& k : c.kinds) {
    const double one = median(k.one_thread_ms), all = median(k.all_threads_ms);
    char versus[16] = "-";
    if (embree_ms > 0) std::snprintf(versus, sizeof versus, "%.2fx", one / embree_ms);
    const ThreadScaling scaling = thread_scaling(k, c.threads);
    char tests[48] = "  (not counted)";
    if (k.tests) std::snprintf(tests, sizeof tests, "%8.1f+%.1f", k.tests->box_tests, k.tests->shape_tests);
    std::snprintf(line, sizeof line,
                  "%-8s %10.1f %10.1f %10.1f %10.3f %10.1f %10.1f %10.3f %9s %7.2fx %4.0f%% /%3.0f%% %-6s %s\n",
                  accel_name(k.kind).c_str(), k.build_ms, one, median(k.one_thread_cpu_ms), mrays_per_s(rays, one), all,
                  median(k.all_threads_cpu_ms), mrays_per_s(rays, all), versus, scaling.speedup,
                  100 * scaling.one_thread_cpu_share, 100 * scaling.all_threads_cpu_share,
                  too_loaded_to_tell(scaling) ? "loaded" : "", tests);
    text += line;
  }
  return text + machine_load_note(c) + "\n" + counting_table(c);
}

Json comparison_json(const AccelComparison& c) {
  Json json;
  json["scene"] = c.scene;
  json["width"] = c.width;
  json["height"] = c.height;
  json["hit_pixels"] = c.hit_pixels;
  json["threads"] = c.threads;
  Json kinds = Json::array();
  for (const ComparedAccel& k : c.kinds) {
    Json entry;
    entry["accel"] = accel_name(k.kind);
    entry["build_ms"] = k.build_ms;
    entry["other_shape_pixels"] = k.other_shape_pixels;
    entry["tests_per_ray"] = tests_per_ray_json(k.tests);
    entry["counting_rays"] = k.counting_rays;
    entry["uncounted_ns_per_ray"] = k.uncounted_ns_per_ray;
    entry["counted_ns_per_ray"] = k.counted_ns_per_ray;
    entry["one_thread_ms"] = k.one_thread_ms;
    entry["one_thread_cpu_ms"] = k.one_thread_cpu_ms;
    entry["one_thread_median_ms"] = median(k.one_thread_ms);
    entry["one_thread_mrays_per_s"] = mrays_per_s(c.width * c.height, median(k.one_thread_ms));
    entry["all_threads_ms"] = k.all_threads_ms;
    entry["all_threads_median_ms"] = median(k.all_threads_ms);
    entry["all_threads_cpu_ms"] = k.all_threads_cpu_ms;
    entry["scaling"] = scaling_json(thread_scaling(k, c.threads));
    kinds.push_back(entry);
  }
  json["kinds"] = kinds;
  json["load"] = {{"too_loaded_to_tell", machine_too_loaded(c)}, {"note", machine_load_note(c)}};
  return json;
}

}  // namespace raycast
