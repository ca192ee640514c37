// raycast_bench's command line: what each option sets and the exact message of each kind of
// mistake, written out by hand.
#include <catch2/catch.hpp>

#include <sstream>

#include "bench/bench_options.h"
#include "fake_argv.h"

using namespace raycast;

namespace {

BenchOptions parse(const std::vector<std::string>& words) {
  FakeArgv command_line("raycast_bench", words);
  return parse_bench_options(command_line.argc(), command_line.argv());
}

// The BenchUsageError's message, or "(accepted)" when the words parse.
std::string usage_error(const std::vector<std::string>& words) {
  try {
    parse(words);
  } catch (const BenchUsageError& error) {
    return error.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("Bench options: no arguments sweep both kinds with the report's defaults", "[bench][options]") {
  const BenchOptions options = parse({});
  CHECK(options.sweeps == std::vector<SweepKind>{SweepKind::kSpheres, SweepKind::kTriangles});
  CHECK(options.max_n == 100000);
  CHECK(options.points_per_decade == 5);
  CHECK((options.sweep.width == 64 && options.sweep.height == 48));
  CHECK(options.sweep.passes == 3);
  CHECK(options.sweep.min_pass_ms == 20.0);
  CHECK_FALSE(options.sweep.linear_max_n);
  CHECK(options.sweep.seed == 1);
  CHECK_FALSE(options.bvh_stats_scene);
  CHECK(options.compare_scenes.empty());
  CHECK(options.builds == 5);
  CHECK_FALSE(options.json_path);
  CHECK_FALSE(options.help);
}

TEST_CASE("Bench options: every option sets its own field", "[bench][options]") {
  const BenchOptions options =
      parse({"--sweep",     "triangles", "--max-n",       "1000",  "--points-per-decade", "2",     "--size",   "32x24",
             "--passes",    "7",         "--min-pass-ms", "2.5",   "--linear-max-n",      "300",   "--seed",   "42",
             "--bvh-stats", "my.scn",    "--compare",     "a.scn", "--compare",           "b.scn", "--builds", "9",
             "--json",      "out.json",  "--help"});
  CHECK(options.sweeps == std::vector<SweepKind>{SweepKind::kTriangles});
  CHECK(options.max_n == 1000);
  CHECK(options.points_per_decade == 2);
  CHECK((options.sweep.width == 32 && options.sweep.height == 24));
  CHECK(options.sweep.passes == 7);
  CHECK(options.sweep.min_pass_ms == 2.5);
  CHECK(options.sweep.linear_max_n == std::size_t(300));
  CHECK(options.sweep.seed == 42);
  CHECK(options.bvh_stats_scene == std::string("my.scn"));
  CHECK(options.compare_scenes == std::vector<std::string>{"a.scn", "b.scn"});  // repeatable, in order
  CHECK(options.builds == 9);
  CHECK(options.json_path == std::string("out.json"));
  CHECK(options.help);
  CHECK(parse({"--sweep", "spheres"}).sweeps == std::vector<SweepKind>{SweepKind::kSpheres});
  CHECK(parse({"--sweep", "none"}).sweeps.empty());
  CHECK(parse({"--sweep", "none", "--sweep", "both"}).sweeps.size() == 2);  // the last one wins
}

TEST_CASE("Bench options: a bad number names the option, the range and the word", "[bench][options][errors]") {
  CHECK(usage_error({"--max-n", "x"}) == "--max-n expects a whole number from 1 to 100000000, not 'x'");
  CHECK(usage_error({"--max-n", "0"}) == "--max-n expects a whole number from 1 to 100000000, not '0'");
  CHECK(usage_error({"--passes", "2.5"}) == "--passes expects a whole number from 1 to 1000, not '2.5'");
  CHECK(usage_error({"--seed", "-1"}) == "--seed expects a whole number from 0 to 9223372036854775807, not '-1'");
  CHECK(usage_error({"--min-pass-ms", "0"}) == "--min-pass-ms expects a positive number, not '0'");
  CHECK(usage_error({"--min-pass-ms", "fast"}) == "--min-pass-ms expects a positive number, not 'fast'");
  CHECK(usage_error({"--sweep", "cubes"}) == "--sweep expects spheres, triangles, both or none, not 'cubes'");
  CHECK(usage_error({"--size", "64"}) == "--size expects WxH, for example 64x48, not '64'");
  CHECK(usage_error({"--size", "64x0"}) == "--size expects a whole number from 1 to 16384, not '0'");
}

TEST_CASE("Bench options: an option at the end without its value says what it expects", "[bench][options][errors]") {
  CHECK(usage_error({"--passes"}) == "--passes expects P");
  CHECK(usage_error({"--seed", "3", "--json"}) == "--json expects FILE");
}

TEST_CASE("Bench options: a misspelt option is answered with the nearest one", "[bench][options][errors]") {
  CHECK(usage_error({"--max-m", "5"}) == "unknown option '--max-m' (did you mean --max-n? see --help)");
  CHECK(usage_error({"--pases", "5"}) == "unknown option '--pases' (did you mean --passes? see --help)");
  CHECK(usage_error({"--help=yes"}) == "unknown option '--help=yes' (did you mean --help? see --help)");
  CHECK(usage_error({"--frobnicate"}) == "unknown option '--frobnicate' (see --help)");
  CHECK(usage_error({"scene.scn"}) == "unknown option 'scene.scn' (see --help)");  // it takes no positional word
  CHECK(usage_error({"--"}) == "unknown option '--' (see --help)");
}

TEST_CASE("Bench options: of several mistakes, the first on the command line is reported", "[bench][options][errors]") {
  CHECK(usage_error({"--foo", "--passes", "x"}) == "unknown option '--foo' (see --help)");
  CHECK(usage_error({"--passes", "x", "--foo"}) == "--passes expects a whole number from 1 to 1000, not 'x'");
  CHECK(usage_error({"--foo", "--passes"}) == "unknown option '--foo' (see --help)");
}

TEST_CASE("Bench options: bench_usage_text lists every option of the table, one per line", "[bench][options][help]") {
  const std::string text = bench_usage_text();
  CHECK(text.rfind("usage: raycast_bench [options]\n", 0) == 0);
  const std::vector<std::string> expected = {"--sweep spheres|triangles|both|none",
                                             "--max-n N",
                                             "--points-per-decade K",
                                             "--size WxH",
                                             "--passes P",
                                             "--min-pass-ms MS",
                                             "--linear-max-n N",
                                             "--seed S",
                                             "--bvh-stats SCENE",
                                             "--compare SCENE|DIR",
                                             "--yardstick SCENE|DIR",
                                             "--builds B",
                                             "--json FILE",
                                             "--help"};
  std::vector<std::string> listed;  // each option line's option and value name, in order
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  --", 0) != 0) continue;
    std::string left = line.substr(2, 36);
    left.erase(left.find_last_not_of(' ') + 1);
    listed.push_back(left);
  }
  CHECK(listed == expected);
  CHECK(text.find("  --max-n N                           largest shape count of a sweep (default 100000)\n") !=
        std::string::npos);
}
