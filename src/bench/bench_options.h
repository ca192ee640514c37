// raycast_bench's command line: one table of options drives both the parser (CLI11) and --help.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/sweep.h"

namespace raycast {

class BenchUsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BenchOptions {
  std::vector<SweepKind> sweeps = {SweepKind::kSpheres, SweepKind::kTriangles};  // --sweep
  std::size_t max_n = 100000;                  // --max-n: the largest scene of a sweep
  int points_per_decade = 5;                   // --points-per-decade
  SweepSettings sweep;                         // --size, --passes, --min-pass-ms, --linear-max-n, --seed
  std::optional<std::string> bvh_stats_scene;  // --bvh-stats SCENE
  std::vector<std::string> compare_scenes;     // --compare SCENE|DIR (repeatable): every accelerator on it
  std::vector<std::string> yardstick_scenes;   // --yardstick SCENE|DIR (repeatable): our BVH against Embree
  int builds = 5;                              // --builds: KdBVH builds timed for --bvh-stats
  std::optional<std::string> json_path;        // --json FILE
  bool help = false;                           // --help
};

// Throws BenchUsageError naming the option and what it expects. A misspelt option's message
// suggests the nearest known one.
BenchOptions parse_bench_options(int argc, char* argv[]);

std::string bench_usage_text();

}  // namespace raycast
