// The timing's arithmetic (averages, medians and speed-ups of hand-made columns) and run_timing's
// own bookkeeping on a tiny scene: every kind of the table, each with its passes, in the order
// they take turns. Its cancel, estimate and progress are in run_timing_test.cpp.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "render/renderer.h"
#include "render/timing.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

// Columns in accel_table() order whose averages and medians differ: the linear list has one slow
// pass, which moves its average but not its median.
TimingResult three_columns() {
  TimingResult result;
  result.columns = {TimedAccel{AccelKind::kLinear, {10, 10, 40}, 0},   // average 20, median 10
                    TimedAccel{AccelKind::kKdBvh, {2, 2, 2}, 1.5},     // average 2, median 2
                    TimedAccel{AccelKind::kBvh, {1, 0.5, 1.5}, 2.5}};  // average 1, median 1
  return result;
}

}  // namespace

TEST_CASE("Timing: a column's average and median of its passes, by hand", "[render][timing]") {
  const TimedAccel odd{AccelKind::kKdBvh, {1, 9, 2}, 0};
  CHECK(odd.average_ms() == 4);
  CHECK(odd.median_ms() == 2);
  const TimedAccel even{AccelKind::kKdBvh, {10, 1, 3, 2}, 0};
  CHECK(even.average_ms() == 4);
  CHECK(even.median_ms() == 2.5);  // the mean of the middle two
  const TimedAccel one{AccelKind::kBvh, {7}, 0};
  CHECK(one.average_ms() == 7);
  CHECK(one.median_ms() == 7);
}

TEST_CASE("Timing: speed-ups over the linear list by the averages and by the medians, and over the KdBVH",
          "[render][timing]") {
  const TimingResult result = three_columns();
  CHECK(result.speedup(AccelKind::kKdBvh) == 10);        // 20 / 2
  CHECK(result.median_speedup(AccelKind::kKdBvh) == 5);  // 10 / 2: the slow pass does not count
  CHECK(result.speedup(AccelKind::kBvh) == 20);
  CHECK(result.median_speedup(AccelKind::kBvh) == 10);
  CHECK(result.speedup_over_kdbvh(AccelKind::kBvh) == 2);
  CHECK(result.speedup_over_kdbvh(AccelKind::kKdBvh) == 1);
  CHECK(result.speedup(AccelKind::kLinear) == 1);
}

TEST_CASE("Timing: the kinds to time are those asked, each once, in the table's order, and none asked is all",
          "[render][timing]") {
  std::vector<AccelKind> all;
  for (const AccelInfo& info : accel_table()) all.push_back(info.kind);
  CHECK(timed_kinds({}) == all);
  CHECK(timed_kinds({AccelKind::kBvh, AccelKind::kLinear}) ==
        std::vector<AccelKind>{AccelKind::kLinear, AccelKind::kBvh});
  CHECK(timed_kinds({AccelKind::kKdBvh}) == std::vector<AccelKind>{AccelKind::kKdBvh});
}

TEST_CASE("Timing: find_column finds a kind wherever it stands, and passes_done counts every column's passes",
          "[render][timing]") {
  TimingResult result = three_columns();
  CHECK(result.find_column(AccelKind::kBvh)->build_ms == 2.5);
  CHECK(result.find_column(AccelKind::kKdBvh)->build_ms == 1.5);
  CHECK_FALSE(result.find_column(AccelKind::kEmbree));  // not in these columns
  CHECK(result.timed(AccelKind::kBvh));
  CHECK_FALSE(result.timed(AccelKind::kEmbree));
  CHECK(result.passes_done() == 9);
  result.columns[2].pass_ms.pop_back();  // cancelled during bvh's third pass
  CHECK(result.passes_done() == 8);
  TimingResult none;
  CHECK(none.passes_done() == 0);
}

TEST_CASE("Timing: run_timing times every kind of the table, in its order, the set number of passes",
          "[render][timing]") {
  const Scene scene = load_text("timing_run", kSmallScene);
  TimingOptions options;
  options.passes = 2;
  options.threads = 1;
  const TimingResult result = run_timing(scene, 12, 9, options);
  CHECK_FALSE(result.cancelled);
  CHECK(result.scene == scene.path);
  CHECK(result.width == 12);
  CHECK(result.height == 9);
  CHECK(result.threads == 1);
  REQUIRE(result.columns.size() == accel_table().size());
  double passes_ms = 0;
  for (std::size_t k = 0; k < result.columns.size(); ++k) {
    const TimedAccel& column = result.columns[k];
    INFO(accel_name(column.kind));
    CHECK(column.kind == accel_table()[k].kind);
    REQUIRE(column.pass_ms.size() == 2);
    CHECK(column.build_ms >= 0);
    for (double ms : column.pass_ms) {
      CHECK(ms >= 0);
      passes_ms += ms;
    }
  }
  CHECK(result.columns.front().kind == AccelKind::kLinear);  // the reference comes first
  CHECK(result.passes_done() == int(2 * accel_table().size()));
  CHECK(result.elapsed_ms >= passes_ms);  // the whole timing holds every pass
}

TEST_CASE("Timing: the passes take turns between the kinds, pass 1 of each before pass 2 of any", "[render][timing]") {
  const Scene scene = load_text("timing_turns", kSmallScene);
  std::vector<std::string> passes;
  TimingOptions options;
  options.passes = 2;
  options.threads = 1;
  options.progress = [&](double, const std::string& stage) {
    if (stage.rfind("pass ", 0) == 0 && (passes.empty() || passes.back() != stage)) passes.push_back(stage);
  };
  run_timing(scene, 8, 6, options);
  std::vector<std::string> expected;
  for (int pass = 1; pass <= 2; ++pass)
    for (const AccelInfo& info : accel_table()) expected.push_back("pass " + std::to_string(pass) + " " + info.name);
  CHECK(passes == expected);
}

TEST_CASE("Timing: threads 0 stands for every core, as for a render", "[render][timing][threads]") {
  const Scene scene = load_text("timing_threads", kSmallScene);
  TimingOptions options;
  options.passes = 1;
  options.threads = 0;
  const TimingResult result = run_timing(scene, 4, 3, options);
  CHECK(result.threads == resolve_thread_count(0));
  options.threads = 2;
  CHECK(run_timing(scene, 4, 3, options).threads == 2);
}
