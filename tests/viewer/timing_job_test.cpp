// The window's background timing job: every accelerator's passes, and a cancel that stops them;
// and t's rule for a linear list too slow to wait for.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "test_scenes.h"
#include "viewer/timing_job.h"

using namespace raycast;

namespace {

void wait_until_idle(const TimingJob& job) {
  while (job.running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

TimingOptions job_options(int passes) {
  TimingOptions options;
  options.passes = passes;
  options.threads = 1;
  return options;
}

}  // namespace

TEST_CASE("Timing job: runs every accelerator's passes in the background", "[viewer][job][timing]") {
  const Scene scene = load_text("timing", kSmallScene);
  TimingJob job;
  std::atomic<int> announced{0};
  TimingOptions options = job_options(2);
  options.estimated = [&announced](const TimingEstimate&) { ++announced; };
  job.start(scene, 32, 24, options);
  wait_until_idle(job);
  CHECK(announced == 1);
  REQUIRE(job.estimate());
  CHECK(job.estimate()->passes == 2);
  const std::optional<TimingResult> result = job.take_finished();
  REQUIRE(result);
  REQUIRE_FALSE(result->cancelled);
  REQUIRE(result->columns.size() == accel_table().size());
  for (std::size_t k = 0; k < accel_table().size(); ++k) {
    REQUIRE(result->columns[k].kind == accel_table()[k].kind);
    REQUIRE(result->columns[k].pass_ms.size() == 2);
  }
  REQUIRE(result->width == 32);
  REQUIRE(job.fraction() == Approx(1.0));
  REQUIRE_FALSE(job.take_finished());
}

TEST_CASE("Timing job: cancel stops it and reports it cancelled", "[viewer][job][timing][cancel]") {
  const Scene scene = load_text("timing_many", many_spheres_scene());
  TimingJob job;
  job.start(scene, kManyWidth, kManyHeight, job_options(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  job.cancel();
  REQUIRE_FALSE(job.running());
  const std::optional<TimingResult> result = job.take_finished();
  REQUIRE(result);
  REQUIRE(result->cancelled);
  REQUIRE(result->columns.front().pass_ms.size() < 5);
}

TEST_CASE("Timing job: t's rule skips only a linear list whose build, sample and passes pass the limit",
          "[viewer][job][timing]") {
  TimingEstimate estimate;
  estimate.passes = 5;
  // 1 + 2 + 5 * 23,000 ms: 115.003 s, under two minutes; 5 * 25,000 ms would be over.
  const AccelEstimate linear{AccelKind::kLinear, 1, 2, 23000, false};
  const AccelEstimate slow_linear{AccelKind::kLinear, 1, 2, 25000, false};
  const AccelEstimate slow_tree{AccelKind::kKdBvh, 1, 2, 25000, false};
  CHECK_FALSE(skip_slow_linear(linear, estimate, 120));
  CHECK(skip_slow_linear(slow_linear, estimate, 120));
  CHECK_FALSE(skip_slow_linear(slow_tree, estimate, 120));  // a tree is what the timing is for
  CHECK(skip_slow_linear(linear, estimate, 115));
  CHECK(skipped_text(slow_linear, estimate) == "linear skipped: expected about 2 min; T times every structure");
}

TEST_CASE("Timing job: a structure the skip rule leaves out is built and sampled but has no passes",
          "[viewer][job][timing]") {
  const Scene scene = load_text("timing_skip", kSmallScene);
  TimingJob job;
  TimingOptions options = job_options(2);
  options.skip = [](const AccelEstimate& accel, const TimingEstimate&) { return accel.kind == AccelKind::kLinear; };
  job.start(scene, 16, 12, options);
  wait_until_idle(job);
  const std::optional<TimingResult> result = job.take_finished();
  REQUIRE(result);
  CHECK_FALSE(result->cancelled);
  REQUIRE(result->columns.size() == accel_table().size());
  for (const TimedAccel& column : result->columns) {
    INFO(accel_name(column.kind));
    CHECK(column.skipped == (column.kind == AccelKind::kLinear));
    CHECK(column.pass_ms.size() == (column.skipped ? 0u : 2u));
  }
  REQUIRE(result->estimate);
  CHECK(result->estimate->accels.front().skipped);
  CHECK(job.fraction() == Approx(1.0));  // the skipped passes are not waited for
}
