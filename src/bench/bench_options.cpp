#include "bench/bench_options.h"

#include <functional>
#include <limits>

#include "core/command_line.h"
#include "core/image_size.h"
#include "core/parse_number.h"

namespace raycast {
namespace {

using OptionSpec = OptionRow<BenchOptions>;

// An option of one value: the row's apply reads it (the table below reads better without the list).
OptionSpec::Function value_option(std::function<void(BenchOptions&, const std::string&)> apply) {
  return [apply](BenchOptions& o, const OptionWords& words) { apply(o, words[0]); };
}

// Every option's message is an OptionFailure; parse_bench_options rethrows it as a BenchUsageError.
[[noreturn]] void fail(const std::string& message) { fail_option(message); }

std::string whole_number_message(const std::string& option, const std::string& text, long long low, long long high) {
  return option + " expects a whole number from " + std::to_string(low) + " to " + std::to_string(high) + ", not '" +
         text + "'";
}

long long whole_number(const std::string& option, const std::string& text, long long low, long long high) {
  const std::optional<long long> value = parse_whole_number(text, low, high);
  if (!value) fail(whole_number_message(option, text, low, high));
  return *value;
}

double positive_number(const std::string& option, const std::string& text) {
  const std::optional<double> value = parse_finite_number(text);
  if (!value || !(*value > 0) || *value > 1e9) fail(option + " expects a positive number, not '" + text + "'");
  return *value;
}

void parse_size(const std::string& text, SweepSettings& sweep) {
  const ImageSizeText parsed = parse_image_size(text);
  if (!parsed.has_x) fail("--size expects WxH, for example 64x48, not '" + text + "'");
  if (!parsed.size) fail(whole_number_message("--size", parsed.bad_side, 1, kMaxImageSide));
  sweep.width = parsed.size->width;
  sweep.height = parsed.size->height;
}

const std::vector<OptionSpec>& option_table() {
  static const std::vector<OptionSpec> table = {
      {"--sweep", "spheres|triangles|both|none", "which crossover sweeps to run (default both)", 1,
       value_option([](BenchOptions& o, const std::string& v) {
         if (v == "both")
           o.sweeps = {SweepKind::kSpheres, SweepKind::kTriangles};
         else if (v == "none")
           o.sweeps.clear();
         else if (std::optional<SweepKind> kind = parse_sweep_kind(v))
           o.sweeps = {*kind};
         else
           fail("--sweep expects spheres, triangles, both or none, not '" + v + "'");
       })},
      {"--max-n", "N", "largest shape count of a sweep (default 100000)", 1,
       value_option([](BenchOptions& o, const std::string& v) {
         o.max_n = std::size_t(whole_number("--max-n", v, 1, 100000000));
       })},
      {"--points-per-decade", "K", "sweep points per factor of ten in N, log-spaced (default 5)", 1,
       value_option([](BenchOptions& o, const std::string& v) {
         o.points_per_decade = int(whole_number("--points-per-decade", v, 1, 100));
       })},
      {"--size", "WxH", "pixels of each sweep frame, one ray each (default 64x48)", 1,
       value_option([](BenchOptions& o, const std::string& v) { parse_size(v, o.sweep); })},
      {"--passes", "P", "timed passes per structure and N; the median is reported (default 3)", 1,
       value_option(
           [](BenchOptions& o, const std::string& v) { o.sweep.passes = int(whole_number("--passes", v, 1, 1000)); })},
      {"--min-pass-ms", "MS", "a pass repeats the frame until it lasts this long (default 20)", 1,
       value_option(
           [](BenchOptions& o, const std::string& v) { o.sweep.min_pass_ms = positive_number("--min-pass-ms", v); })},
      {"--linear-max-n", "N",
       "time the linear list only up to N shapes (default: every N); above it, the others are checked on every "
       "ceil(n/N)-th ray only",
       1, value_option([](BenchOptions& o, const std::string& v) {
         o.sweep.linear_max_n = std::size_t(whole_number("--linear-max-n", v, 1, 100000000));
       })},
      {"--seed", "S", "seed of the sweep scenes (default 1)", 1,
       value_option([](BenchOptions& o, const std::string& v) {
         o.sweep.seed = std::uint64_t(whole_number("--seed", v, 0, std::numeric_limits<long long>::max()));
       })},
      {"--bvh-stats", "SCENE", "also report the KdBVH of SCENE: boxes, depth, build time", 1,
       value_option([](BenchOptions& o, const std::string& v) { o.bvh_stats_scene = v; })},
      {"--compare", "SCENE|DIR",
       "time every accelerator on SCENE (or each .scn of DIR) at its own size, validated first; repeatable", 1,
       value_option([](BenchOptions& o, const std::string& v) { o.compare_scenes.push_back(v); })},
      {"--yardstick", "SCENE|DIR",
       "our BVH against Embree used as its users use it, on SCENE (or each .scn of DIR), one thread; repeatable", 1,
       value_option([](BenchOptions& o, const std::string& v) { o.yardstick_scenes.push_back(v); })},
      {"--builds", "B", "KdBVH builds timed for --bvh-stats; the median is reported (default 5)", 1,
       value_option(
           [](BenchOptions& o, const std::string& v) { o.builds = int(whole_number("--builds", v, 1, 1000)); })},
      {"--json", "FILE", "write every number as one JSON object into FILE", 1,
       value_option([](BenchOptions& o, const std::string& v) { o.json_path = v; })},
      {"--help", "", "list the options", 0, [](BenchOptions& o, const OptionWords&) { o.help = true; }},
  };
  return table;
}

// raycast_bench takes no positional word: whatever CLI11 could not place is an unknown option.
void reject_leftovers(const std::vector<std::string>& words) {
  if (!words.empty()) throw BenchUsageError(unknown_option_message(words.front(), option_names(option_table())));
}

}  // namespace

BenchOptions parse_bench_options(int argc, char* argv[]) {
  BenchOptions options;
  parse_command_line<BenchUsageError>(
      argc, argv, option_table(), options,
      [](const OptionSpec& spec) { return std::string(spec.name) + " expects " + spec.arguments; }, reject_leftovers);
  return options;
}

std::string bench_usage_text() {
  std::string text =
      "usage: raycast_bench [options]\n"
      "Sweeps scenes of N random spheres and N random triangles, builds every accelerator (time and\n"
      "memory), checks each against the linear list, times them all in interleaved passes (one\n"
      "thread), and prints the crossover N of the linear list with the KdBVH and with the BVH.\n\n";
  text += option_help_lines(option_table(), 38, /*wrap_long=*/true);
  return text;
}

}  // namespace raycast
