#include "bench/bench_options.h"

#include <functional>
#include <limits>

namespace raycast {
namespace {

struct OptionSpec {
  const char* name;        // "--max-n"
  const char* value_name;  // "N", or nullptr for a flag
  const char* help;
  std::function<void(BenchOptions&, const std::string&)> apply;  // value is "" for a flag
};

long long whole_number(const std::string& option, const std::string& text, long long low, long long high) {
  std::size_t used = 0;
  long long value = 0;
  try {
    value = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || value < low || value > high)
    throw BenchUsageError(option + " expects a whole number from " + std::to_string(low) + " to " +
                          std::to_string(high) + ", not '" + text + "'");
  return value;
}

double positive_number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(value > 0) || value > 1e9)
    throw BenchUsageError(option + " expects a positive number, not '" + text + "'");
  return value;
}

void parse_size(const std::string& text, SweepSettings& sweep) {
  const std::size_t x = text.find('x');
  if (x == std::string::npos) throw BenchUsageError("--size expects WxH, for example 64x48, not '" + text + "'");
  sweep.width = int(whole_number("--size", text.substr(0, x), 1, 16384));
  sweep.height = int(whole_number("--size", text.substr(x + 1), 1, 16384));
}

const std::vector<OptionSpec>& option_table() {
  static const std::vector<OptionSpec> table = {
      {"--sweep", "spheres|triangles|both|none", "which crossover sweeps to run (default both)",
       [](BenchOptions& o, const std::string& v) {
         if (v == "both")
           o.sweeps = {SweepKind::kSpheres, SweepKind::kTriangles};
         else if (v == "none")
           o.sweeps.clear();
         else if (std::optional<SweepKind> kind = parse_sweep_kind(v))
           o.sweeps = {*kind};
         else
           throw BenchUsageError("--sweep expects spheres, triangles, both or none, not '" + v + "'");
       }},
      {"--max-n", "N", "largest shape count of a sweep (default 100000)",
       [](BenchOptions& o, const std::string& v) { o.max_n = std::size_t(whole_number("--max-n", v, 1, 100000000)); }},
      {"--points-per-decade", "K", "sweep points per factor of ten in N, log-spaced (default 5)",
       [](BenchOptions& o, const std::string& v) {
         o.points_per_decade = int(whole_number("--points-per-decade", v, 1, 100));
       }},
      {"--size", "WxH", "pixels of each sweep frame, one ray each (default 64x48)",
       [](BenchOptions& o, const std::string& v) { parse_size(v, o.sweep); }},
      {"--passes", "P", "timed passes per structure and N; the median is reported (default 3)",
       [](BenchOptions& o, const std::string& v) { o.sweep.passes = int(whole_number("--passes", v, 1, 1000)); }},
      {"--min-pass-ms", "MS", "a pass repeats the frame until it lasts this long (default 20)",
       [](BenchOptions& o, const std::string& v) { o.sweep.min_pass_ms = positive_number("--min-pass-ms", v); }},
      {"--linear-max-n", "N", "time the linear list only up to N shapes (default: every N); it is still validated",
       [](BenchOptions& o, const std::string& v) {
         o.sweep.linear_max_n = std::size_t(whole_number("--linear-max-n", v, 1, 100000000));
       }},
      {"--seed", "S", "seed of the sweep scenes (default 1)",
       [](BenchOptions& o, const std::string& v) {
         o.sweep.seed = std::uint64_t(whole_number("--seed", v, 0, std::numeric_limits<long long>::max()));
       }},
      {"--bvh-stats", "SCENE", "also report the KdBVH of SCENE: boxes, depth, build time",
       [](BenchOptions& o, const std::string& v) { o.bvh_stats_scene = v; }},
      {"--builds", "B", "KdBVH builds timed for --bvh-stats; the median is reported (default 5)",
       [](BenchOptions& o, const std::string& v) { o.builds = int(whole_number("--builds", v, 1, 1000)); }},
      {"--json", "FILE", "write every number as one JSON object into FILE",
       [](BenchOptions& o, const std::string& v) { o.json_path = v; }},
      {"--help", nullptr, "list the options", [](BenchOptions& o, const std::string&) { o.help = true; }},
  };
  return table;
}

}  // namespace

BenchOptions parse_bench_options(int argc, char* argv[]) {
  BenchOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& candidate : option_table())
      if (arg == candidate.name) spec = &candidate;
    if (!spec) throw BenchUsageError("unknown option '" + arg + "' (see --help)");
    if (!spec->value_name) {
      spec->apply(options, "");
      continue;
    }
    if (i + 1 >= argc) throw BenchUsageError(arg + " expects " + spec->value_name);
    spec->apply(options, argv[++i]);
  }
  return options;
}

std::string bench_usage_text() {
  std::string text =
      "usage: raycast_bench [options]\n"
      "Sweeps scenes of N random spheres and N random triangles, checks that the linear list and\n"
      "the KdBVH agree on every pixel, times both (one thread), and prints the crossover N.\n\n";
  for (const OptionSpec& spec : option_table()) {
    std::string left = std::string("  ") + spec.name + (spec.value_name ? std::string(" ") + spec.value_name : "");
    if (left.size() < 38)
      left.resize(38, ' ');
    else
      left += "\n" + std::string(38, ' ');
    text += left + spec.help + "\n";
  }
  return text;
}

}  // namespace raycast
