// run_timing itself: cancelled at a known point it keeps exactly the passes that finished
// before it, and its estimate is announced once, after every build and sample and before the
// first timed pass. No assertion depends on how fast the machine is.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <string>
#include <vector>

#include "render/timing.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

// The index in accel_table() of kind.
std::size_t table_index(AccelKind kind) {
  const std::vector<AccelInfo>& table = accel_table();
  return std::size_t(std::find_if(table.begin(), table.end(), [kind](const AccelInfo& i) { return i.kind == kind; }) -
                     table.begin());
}

// What a timing reported, in order: each new stage, and "estimate" where the estimate came.
struct Recorded {
  std::vector<std::string> events;
  std::vector<double> fractions;
  std::vector<TimingEstimate> estimates;
};

TimingOptions recording_options(int passes, Recorded& recorded) {
  TimingOptions options;
  options.passes = passes;
  options.threads = 1;
  options.progress = [&recorded](double fraction, const std::string& stage) {
    recorded.fractions.push_back(fraction);
    if (recorded.events.empty() || recorded.events.back() != stage) recorded.events.push_back(stage);
  };
  options.estimated = [&recorded](const TimingEstimate& estimate) {
    recorded.estimates.push_back(estimate);
    recorded.events.push_back("estimate");
  };
  return options;
}

std::size_t position(const std::vector<std::string>& events, const std::string& event) {
  return std::size_t(std::find(events.begin(), events.end(), event) - events.begin());
}

}  // namespace

TEST_CASE("Timing: cancelled at the start of a pass, it keeps exactly the passes before it",
          "[render][timing][cancel]") {
  const Scene scene = load_text("timing_cancel", kSmallScene);
  std::atomic<bool> cancel{false};
  TimingOptions options;
  options.passes = 3;
  options.threads = 1;
  options.cancel = &cancel;
  // The pass's first progress report comes before it traces a ray, so the pass stops at once.
  options.progress = [&cancel](double, const std::string& stage) {
    if (stage == "pass 2 bvh") cancel = true;
  };
  const TimingResult result = run_timing(scene, 16, 12, options);
  REQUIRE(result.cancelled);
  REQUIRE(result.columns.size() == accel_table().size());
  const std::size_t bvh = table_index(AccelKind::kBvh);
  for (std::size_t k = 0; k < result.columns.size(); ++k) {
    INFO(accel_name(result.columns[k].kind));
    CHECK(result.columns[k].pass_ms.size() == (k < bvh ? 2u : 1u));  // pass 2 of those before the BVH
    for (double ms : result.columns[k].pass_ms) CHECK(ms >= 0);
  }
  CHECK(result.passes_done() == int(accel_table().size() + bvh));
  CHECK(result.estimate);  // known before the first pass
  const std::string table = timing_table(result);
  INFO(table);
  CHECK(table.find("partial: cancelled after " + std::to_string(result.passes_done()) +
                   " passes, in pass 2 bvh; the passes that finished\n") != std::string::npos);
  // The estimate's figures of every structure, after the passes: each a number.
  for (const char* label : {"\nsample ", "\nest "}) {
    const std::size_t row = table.find(label);
    REQUIRE(row != std::string::npos);
    const std::string line = table.substr(row + 1, table.find('\n', row + 1) - row - 1);
    CHECK(line.find(" - ") == std::string::npos);
    CHECK(line.find("not timed") == std::string::npos);
  }
}

TEST_CASE("Timing: cancelled while estimating, it keeps the builds and the samples that ended",
          "[render][timing][cancel]") {
  const Scene scene = load_text("timing_cancel_estimate", kSmallScene);
  std::atomic<bool> cancel{false};
  TimingOptions options;
  options.passes = 3;
  options.cancel = &cancel;
  options.progress = [&cancel](double, const std::string& stage) {
    if (stage == "estimating with kdbvh") cancel = true;
  };
  bool announced = false;
  options.estimated = [&announced](const TimingEstimate&) { announced = true; };
  const TimingResult result = run_timing(scene, 20, 12, options);
  CHECK(result.cancelled);
  CHECK(result.stopped_in == "estimating with kdbvh");
  CHECK_FALSE(announced);
  CHECK(result.passes_done() == 0);
  CHECK(result.columns.size() == accel_table().size());  // the builds had finished
  REQUIRE(result.estimate);
  REQUIRE(result.estimate->accels.size() == 1);  // the linear list's sample, before the KdBVH's
  CHECK(result.estimate->accels.front().kind == AccelKind::kLinear);
  CHECK_FALSE(result.estimate_complete());

  const std::string table = timing_table(result);
  INFO(table);
  CHECK(table.find("partial: cancelled after 0 passes, while estimating with kdbvh; builds and samples that ended\n") !=
        std::string::npos);
  CHECK(table.find("\nbuild ") != std::string::npos);
  CHECK(table.find("(3x2 of 20x12 pixels)") != std::string::npos);  // every 8th: columns 0, 8, 16; rows 0, 8
}

TEST_CASE("Timing: cancelled once the estimate is known, before a pass ends, it shows the whole estimate",
          "[render][timing][cancel][estimate]") {
  const Scene scene = load_text("timing_cancel_first_pass", kSmallScene);
  std::atomic<bool> cancel{false};
  TimingOptions options;
  options.passes = 3;
  options.cancel = &cancel;
  options.estimated = [&cancel](const TimingEstimate&) { cancel = true; };  // just before pass 1
  const TimingResult result = run_timing(scene, 20, 12, options);
  CHECK(result.cancelled);
  CHECK(result.passes_done() == 0);
  CHECK(result.stopped_in == "pass 1 linear");
  CHECK(result.estimate_complete());
  const std::string table = timing_table(result);
  INFO(table);
  CHECK(table.find("partial: cancelled after 0 passes, in pass 1 linear; the passes that finished\n") !=
        std::string::npos);
  CHECK(table.find("\navg ") != std::string::npos);
  CHECK(table.find("not timed") != std::string::npos);
  for (const TimedAccel& column : result.columns) {
    const AccelEstimate* accel = result.estimate->find(column.kind);
    REQUIRE(accel);
    CHECK(accel->frame_ms == Approx(accel->sample_ms * (20 * 12) / 6.0));  // 3x2 sample pixels, one thread
  }
  const std::string markdown = timing_markdown(result);
  CHECK(markdown.find("\npartial: cancelled after 0 passes") != std::string::npos);
  CHECK(markdown.find("\n| est | ") != std::string::npos);
}

TEST_CASE("Timing: cancelled during the builds, it keeps the structures built", "[render][timing][cancel]") {
  const Scene scene = load_text("timing_cancel_build", kSmallScene);
  std::atomic<bool> cancel{false};
  TimingOptions options;
  options.passes = 3;
  options.cancel = &cancel;
  // A build cannot stop half-way: the KdBVH's ends, and the next one is not begun.
  options.progress = [&cancel](double, const std::string& stage) {
    if (stage == "building kdbvh") cancel = true;
  };
  const TimingResult result = run_timing(scene, 16, 12, options);
  CHECK(result.cancelled);
  CHECK(result.measured_anything());
  REQUIRE(result.columns.size() == 2);
  CHECK(result.columns[1].kind == AccelKind::kKdBvh);
  CHECK_FALSE(result.estimate);
  const std::string table = timing_table(result);
  INFO(table);
  CHECK(table.find("partial: cancelled after 0 passes, while building ") != std::string::npos);
  CHECK(table.find("\nbuild ") != std::string::npos);
  CHECK(table.find("\nsample") == std::string::npos);  // no sample was traced
}

TEST_CASE("Timing: cancelled before anything ended, it says nothing was measured", "[render][timing][cancel]") {
  const Scene scene = load_text("timing_cancel_nothing", kSmallScene);
  const std::atomic<bool> cancel{true};
  TimingOptions options;
  options.cancel = &cancel;
  const TimingResult result = run_timing(scene, 16, 12, options);
  CHECK(result.cancelled);
  CHECK_FALSE(result.measured_anything());
  CHECK(result.stopped_in == "building linear");
  CHECK(timing_table(result) == result.scene +
                                    ", 16x12, 1 thread\ncancelled while building linear: nothing was "
                                    "measured yet\n");
}

TEST_CASE("Timing: only the structures asked for are built and timed, in the accelerator table's order",
          "[render][timing]") {
  const Scene scene = load_text("timing_kinds", kSmallScene);
  TimingOptions options;
  options.passes = 2;
  options.kinds = {AccelKind::kBvh, AccelKind::kKdBvh};  // as typed, not in table order
  const TimingResult result = run_timing(scene, 16, 12, options);
  REQUIRE(result.columns.size() == 2);
  CHECK(result.columns[0].kind == AccelKind::kKdBvh);
  CHECK(result.columns[1].kind == AccelKind::kBvh);
  for (const TimedAccel& column : result.columns) CHECK(column.pass_ms.size() == 2);
  REQUIRE(result.estimate);
  CHECK(result.estimate->accels.size() == 2);
  CHECK_FALSE(result.find_column(AccelKind::kLinear));
  const std::string table = timing_table(result);
  INFO(table);
  CHECK(table.find("linear") == std::string::npos);
  CHECK(table.find("speedup factor") == std::string::npos);  // no linear list to compare with
  CHECK(table.find("bvh: ") != std::string::npos);           // but the factor over the KdBVH
}

TEST_CASE("Timing: the estimate is announced once, after every build and sample, before the first pass",
          "[render][timing][estimate]") {
  const Scene scene = load_text("timing_estimate", kSmallScene);
  Recorded recorded;
  const TimingResult result = run_timing(scene, 20, 12, recording_options(2, recorded));
  REQUIRE_FALSE(result.cancelled);
  REQUIRE(recorded.estimates.size() == 1);
  const std::size_t announced = position(recorded.events, "estimate");
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    CHECK(position(recorded.events, "building " + accel_name(info.kind)) < announced);
    CHECK(position(recorded.events, "estimating with " + accel_name(info.kind)) < announced);
  }
  CHECK(announced + 1 == position(recorded.events, "pass 1 linear"));  // the very next thing is the first pass

  const TimingEstimate& estimate = recorded.estimates.front();
  CHECK(estimate.passes == 2);
  CHECK(estimate.sample_width == 3);   // columns 0, 8, 16 of 20
  CHECK(estimate.sample_height == 2);  // rows 0, 8 of 12
  CHECK(estimate.sample_pixels() == 6);
  REQUIRE(estimate.accels.size() == accel_table().size());
  double total_ms = 0;
  for (std::size_t k = 0; k < estimate.accels.size(); ++k) {
    const AccelEstimate& accel = estimate.accels[k];
    CHECK(accel.kind == accel_table()[k].kind);
    CHECK(accel.build_ms == result.columns[k].build_ms);  // the builds are measured, not estimated
    CHECK(accel.sample_ms > 0);
    CHECK(accel.frame_ms == Approx(accel.sample_ms * (20 * 12) / 6.0));  // one thread
    total_ms += accel.build_ms + accel.sample_ms + 2 * accel.frame_ms;
  }
  CHECK(estimate.total_ms() == Approx(total_ms));
  CHECK(result.estimate);
  CHECK(result.elapsed_ms > 0);
  for (const TimedAccel& column : result.columns) CHECK(column.pass_ms.size() == 2);  // the samples are not passes
}

TEST_CASE("Timing: the progress fraction is 0 until the estimate, then rises to 1", "[render][timing][estimate]") {
  const Scene scene = load_text("timing_progress", kSmallScene);
  Recorded recorded;
  run_timing(scene, 20, 12, recording_options(2, recorded));
  REQUIRE_FALSE(recorded.fractions.empty());
  CHECK(recorded.fractions.front() == 0);  // building: nothing to weigh the work by yet
  CHECK(std::is_sorted(recorded.fractions.begin(), recorded.fractions.end()));
  CHECK(recorded.fractions.back() == Approx(1.0));
  CHECK(*std::max_element(recorded.fractions.begin(), recorded.fractions.end()) <= 1.0 + 1e-9);
}
