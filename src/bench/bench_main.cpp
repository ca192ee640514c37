// raycast_bench: the crossover sweeps, the KdBVH statistics and the accelerator comparisons the
// report is made from. Validate, then time: every accelerator is checked against the linear
// list first.
#include <cstdio>
#include <exception>

#include "bench/accel_compare.h"
#include "bench/bench_options.h"
#include "bench/bvh_stats.h"
#include "bench/crossover.h"
#include "bench/memory_report.h"
#include "bench/scene_folder.h"
#include "bench/sweep_report.h"
#ifdef RAYCAST_HAVE_EMBREE
#include "bench/yardstick.h"
#endif
#include "core/atomic_file.h"
#include "scene/scene_file.h"

namespace {

constexpr int kExitWriteFailed = 1;
constexpr int kExitBadInput = 2;      // usage errors and unusable scene files
constexpr int kExitDisagreement = 3;  // an accelerator gave other answers than the linear list

// Runs one scene's measurement: 0, or for a bad scene or a disagreement the message on stderr and
// the exit status.
template <typename Measure>
int measure_scene(const Measure& measure) {
  using namespace raycast;
  try {
    measure();
    return 0;
  } catch (const SceneError& error) {
    std::fputs(error_lines(error, "raycast_bench: ").c_str(), stderr);
    return kExitBadInput;
  } catch (const ValidationError& error) {
    std::fprintf(stderr, "raycast_bench: %s\n", error.what());
    return kExitDisagreement;
  }
}

}  // namespace

int main(int argc, char* argv[]) {
  using namespace raycast;
  BenchOptions options;
  try {
    options = parse_bench_options(argc, argv);
  } catch (const BenchUsageError& error) {
    std::fprintf(stderr, "raycast_bench: %s\n", error.what());
    return kExitBadInput;
  }
  if (options.help) {
    std::fputs(bench_usage_text().c_str(), stdout);
    return 0;
  }

  // Sweeps: each row is printed as soon as it is measured, since a full sweep takes minutes.
  Json sweeps_json = Json::array();
  try {
    for (SweepKind kind : options.sweeps) {
      std::fputs(sweep_table_header(kind, options.sweep).c_str(), stdout);
      std::vector<SweepPoint> points;
      for (std::size_t n : sweep_counts(options.max_n, options.points_per_decade)) {
        points.push_back(measure_sweep_point(kind, n, options.sweep));
        std::fputs(sweep_table_row(points.back()).c_str(), stdout);
        std::fflush(stdout);
      }
      std::fputs(memory_table(kind, points).c_str(), stdout);
      // Linear vs kdbvh is the course's question; linear vs our own bvh is the answer today.
      const std::vector<Crossover> crossovers = {find_crossover(points, AccelKind::kKdBvh),
                                                 find_crossover(points, AccelKind::kBvh)};
      for (const Crossover& crossover : crossovers) std::fputs(crossover_line(kind, crossover).c_str(), stdout);
      std::fputs("\n", stdout);
      sweeps_json.push_back(sweep_json(kind, points, crossovers, options.sweep.seed));
    }
  } catch (const ValidationError& error) {
    std::fprintf(stderr, "raycast_bench: %s\n", error.what());
    return kExitDisagreement;
  }

  Json bvh_json = nullptr;  // no --bvh-stats
  if (options.bvh_stats_scene) {
    try {
      const BvhReport report = bvh_report(*options.bvh_stats_scene, options.builds);
      std::fputs(bvh_report_table(report).c_str(), stdout);
      bvh_json = bvh_report_json(report);
    } catch (const SceneError& error) {
      std::fputs(error_lines(error, "raycast_bench: ").c_str(), stderr);
      return kExitBadInput;
    } catch (const std::runtime_error& error) {
      std::fprintf(stderr, "raycast_bench: %s\n", error.what());
      return kExitDisagreement;
    }
  }

  // A folder stands for each of its scene files.
  std::vector<std::string> compare_scenes, yardstick_scenes;
  try {
    for (const std::string& path : options.compare_scenes)
      for (const std::string& file : scene_files(path)) compare_scenes.push_back(file);
    for (const std::string& path : options.yardstick_scenes)
      for (const std::string& file : scene_files(path)) yardstick_scenes.push_back(file);
  } catch (const std::runtime_error& error) {
    std::fprintf(stderr, "raycast_bench: %s\n", error.what());
    return kExitBadInput;
  }

  Json comparisons_json = Json::array();
  for (const std::string& scene : compare_scenes) {
    const int status = measure_scene([&] {
      const AccelComparison comparison = compare_accelerators(scene, options.sweep.passes);
      std::fputs(comparison_table(comparison).c_str(), stdout);
      comparisons_json.push_back(comparison_json(comparison));
    });
    if (status != 0) return status;
  }

  Json yardstick_json_all = nullptr;  // no --yardstick
  if (!yardstick_scenes.empty()) {
#ifdef RAYCAST_HAVE_EMBREE
    std::vector<YardstickResult> results;
    Json scenes = Json::array();
    for (const std::string& scene : yardstick_scenes) {
      const int status = measure_scene([&] { results.push_back(measure_yardstick(scene, options.sweep.passes)); });
      if (status != 0) return status;
      std::fputs(yardstick_table(results.back()).c_str(), stdout);
      std::fflush(stdout);
      scenes.push_back(yardstick_json(results.back()));
    }
    yardstick_json_all = {{"scenes", scenes}, {"worst", yardstick_worst_json(results)}};
#else
    std::fputs("raycast_bench: --yardstick measures Embree, which this build lacks (install libembree-dev)\n", stderr);
    return kExitBadInput;
#endif
  }

  if (options.json_path) {
    Json json;
    json["program"] = "raycast_bench";
    json["settings"] = sweep_settings_json(options.sweep, options.max_n, options.points_per_decade);
    json["sweeps"] = sweeps_json;
    json["bvh_stats"] = bvh_json;
    json["accelerators"] = comparisons_json;
    json["yardstick"] = yardstick_json_all;
    try {
      write_file_atomically(*options.json_path, json_text(json) + "\n");
    } catch (const FileError& error) {
      std::fprintf(stderr, "raycast_bench: %s\n", error.what());
      return kExitWriteFailed;
    }
  }
  return 0;
}
