#include "bench/accel_compare.h"

#include <cmath>
#include <cstdio>
#include <ctime>

#include "bench/frame_trace.h"
#include "bench/sweep.h"
#include "core/statistics.h"
#include "core/stopwatch.h"
#include "render/renderer.h"
#include "scene/scene_file.h"

namespace raycast {
namespace {

double thread_cpu_ms() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return double(now.tv_sec) * 1e3 + double(now.tv_nsec) / 1e6;
}

// Every ray of the frame through closest_hits, so that the linear list traces them in packets
// as it does for the renderer.
std::vector<std::optional<SceneHit>> trace(const Accelerator& accelerator, const std::vector<Ray>& rays) {
  std::vector<std::optional<SceneHit>> answers(rays.size());
  accelerator.closest_hits(rays.data(), rays.size(), Interval{}, answers.data());
  return answers;
}

// Pixels where answers differ from expected. An exact kind must find the same shape at the same
// t; Embree (float) differs where it finds another shape at another point (another shape at the
// same t, within 1e-4, is a neighbouring triangle across a shared edge: the same surface).
int disagreements(const std::vector<std::optional<SceneHit>>& expected,
                  const std::vector<std::optional<SceneHit>>& answers, bool exact) {
  int count = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const std::optional<SceneHit>& e = expected[i];
    const std::optional<SceneHit>& a = answers[i];
    if (e.has_value() != a.has_value()) {
      ++count;
    } else if (e && exact) {
      count += e->shape_index != a->shape_index || e->hit.t != a->hit.t;
    } else if (e) {
      count += e->shape_index != a->shape_index && std::abs(e->hit.t - a->hit.t) > 1e-4 * std::abs(e->hit.t);
    }
  }
  return count;
}

double mrays_per_s(int rays, double ms) { return ms > 0 ? rays / (ms * 1e3) : 0; }

}  // namespace

AccelComparison compare_accelerators(const std::string& scene_path, int passes) {
  std::vector<std::string> warnings;
  const Scene scene = load_scene(scene_path, warnings);
  AccelComparison result;
  result.scene = scene_path;
  result.width = scene.width;
  result.height = scene.height;
  const std::vector<Ray> rays = frame_rays(scene.camera, scene.width, scene.height);

  // Validate, then time: every kind against the linear list on every pixel.
  std::vector<std::unique_ptr<Accelerator>> structures;
  std::vector<std::optional<SceneHit>> expected;
  for (const AccelInfo& info : accel_table()) {
    BuiltAccelerator built = build_accelerator(info.kind, scene.shapes);
    ComparedAccel compared;
    compared.kind = info.kind;
    compared.build_ms = built.build_ms;
    const std::vector<std::optional<SceneHit>> answers = trace(*built.structure, rays);
    if (info.kind == AccelKind::kLinear) {
      expected = answers;
      for (const auto& answer : expected) result.hit_pixels += answer.has_value();
    } else {
      compared.other_shape_pixels = disagreements(expected, answers, info.exact);
      if ((info.exact && compared.other_shape_pixels > 0) || compared.other_shape_pixels * 1000 > result.hit_pixels)
        throw ValidationError(scene_path + ": " + info.name + " disagrees with the linear list on " +
                              std::to_string(compared.other_shape_pixels) + " pixels");
    }
    structures.push_back(std::move(built.structure));
    result.kinds.push_back(compared);
  }

  // Passes take turns between the kinds, so that a slow spell of the machine hits all of them.
  // The linear list, a hundred times slower than the trees, is timed in the first pass only.
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t k = 0; k < structures.size(); ++k) {
      if (pass > 0 && result.kinds[k].kind == AccelKind::kLinear) continue;
      const double cpu_start = thread_cpu_ms();
      const Stopwatch wall;
      trace(*structures[k], rays);
      result.kinds[k].one_thread_ms.push_back(wall.elapsed_ms());
      result.kinds[k].one_thread_cpu_ms.push_back(thread_cpu_ms() - cpu_start);
      Frame frame;
      const RenderStats stats = render(scene, scene.camera, *structures[k], scene.width, scene.height, frame);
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
  std::snprintf(line, sizeof line, "%-8s %10s %10s %10s %10s %10s %10s %9s\n", "", "build ms", "1 thr ms", "cpu ms",
                "Mrays/s", "all ms", "Mrays/s", "vs embree");
  text += line;
  double embree_ms = 0;
  for (const ComparedAccel& k : c.kinds)
    if (k.kind == AccelKind::kEmbree) embree_ms = median(k.one_thread_ms);
  for (const ComparedAccel& k : c.kinds) {
    const double one = median(k.one_thread_ms), all = median(k.all_threads_ms);
    char versus[16] = "-";
    if (embree_ms > 0) std::snprintf(versus, sizeof versus, "%.2fx", one / embree_ms);
    std::snprintf(line, sizeof line, "%-8s %10.1f %10.1f %10.1f %10.3f %10.1f %10.3f %9s\n", accel_name(k.kind).c_str(),
                  k.build_ms, one, median(k.one_thread_cpu_ms), mrays_per_s(rays, one), all, mrays_per_s(rays, all),
                  versus);
    text += line;
  }
  return text;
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
    entry["one_thread_ms"] = k.one_thread_ms;
    entry["one_thread_cpu_ms"] = k.one_thread_cpu_ms;
    entry["one_thread_median_ms"] = median(k.one_thread_ms);
    entry["one_thread_mrays_per_s"] = mrays_per_s(c.width * c.height, median(k.one_thread_ms));
    entry["all_threads_ms"] = k.all_threads_ms;
    entry["all_threads_median_ms"] = median(k.all_threads_ms);
    kinds.push_back(entry);
  }
  json["kinds"] = kinds;
  return json;
}

}  // namespace raycast
