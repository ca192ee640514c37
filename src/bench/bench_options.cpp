#include "bench/bench_options.h"

#include <functional>
#include <limits>

#include <CLI/CLI.hpp>

#include "core/image_size.h"
#include "core/option_suggestion.h"
#include "core/parse_number.h"

namespace raycast {
namespace {

// One row per option: CLI11 counts its argument, apply reads it, bench_usage_text prints the row.
struct OptionSpec {
  const char* name;        // "--max-n"
  const char* value_name;  // "N", or nullptr for a flag
  const char* help;
  std::function<void(BenchOptions&, const std::string&)> apply;  // throws CLI::ValidationError; value "" for a flag
};

// Our messages travel through CLI11 as ValidationErrors; parse_bench_options turns them into BenchUsageErrors.
[[noreturn]] void fail(const std::string& message) { throw CLI::ValidationError(message); }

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
      {"--sweep", "spheres|triangles|both|none", "which crossover sweeps to run (default both)",
       [](BenchOptions& o, const std::string& v) {
         if (v == "both")
           o.sweeps = {SweepKind::kSpheres, SweepKind::kTriangles};
         else if (v == "none")
           o.sweeps.clear();
         else if (std::optional<SweepKind> kind = parse_sweep_kind(v))
           o.sweeps = {*kind};
         else
           fail("--sweep expects spheres, triangles, both or none, not '" + v + "'");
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

const std::vector<std::string>& option_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> list;
    for (const OptionSpec& spec : option_table()) list.push_back(spec.name);
    return list;
  }();
  return names;
}

void add_to_app(CLI::App& app, BenchOptions& options, const OptionSpec& spec) {
  const CLI::callback_t callback = [&options, &spec](const CLI::results_t& words) {
    // CLI11 would take "--help=VALUE" too; before CLI11 that whole word was an unknown option, and it still is.
    if (!spec.value_name && !words[0].empty())
      fail(unknown_option_message(std::string(spec.name) + "=" + words[0], option_names()));
    spec.apply(options, words[0]);
    return true;
  };
  app.add_option(spec.name, callback, spec.help)
      ->type_size(spec.value_name ? 1 : 0)  // CLI11 takes the value even when it starts with "--"
      ->trigger_on_parse();                 // apply in command-line order: the first mistake is the one reported
}

// Our own ValidationErrors carry our message. The one ArgumentMismatch CLI11 throws here, "NAME:
// N required TYPE missing", comes when the command line ends before an option's value; NAME is
// the name we registered.
std::string parse_error_message(const CLI::ParseError& error) {
  const std::string what = error.what();
  if (!dynamic_cast<const CLI::ArgumentMismatch*>(&error)) return what;
  const std::string name = what.substr(0, what.find(':'));
  for (const OptionSpec& spec : option_table())
    if (name == spec.name && spec.value_name) return name + " expects " + spec.value_name;
  return what;
}

// raycast_bench takes no positional word: whatever CLI11 could not place is an unknown option.
void reject_leftovers(const std::vector<std::string>& words) {
  if (!words.empty()) throw BenchUsageError(unknown_option_message(words.front(), option_names()));
}

}  // namespace

BenchOptions parse_bench_options(int argc, char* argv[]) {
  BenchOptions options;
  CLI::App app;
  app.set_help_flag();  // --help is a row of our table, and bench_usage_text is our help
  app.allow_extras();   // every word CLI11 cannot place is an unknown option, with our message
  for (const OptionSpec& spec : option_table()) add_to_app(app, options, spec);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // CLI11 reads left to right: a word it left over so far stood before this mistake, so that
    // unknown option is the first mistake and is reported instead.
    reject_leftovers(app.remaining());
    throw BenchUsageError(parse_error_message(error));
  }
  reject_leftovers(app.remaining());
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
