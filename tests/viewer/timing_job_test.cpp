// The window's background timing job: every accelerator's passes, and a cancel that stops them.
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

}  // namespace

TEST_CASE("Timing job: runs every accelerator's passes in the background", "[viewer][job][timing]") {
  const Scene scene = load_text("timing", kSmallScene);
  TimingJob job;
  std::atomic<int> announced{0};
  job.start(scene, 32, 24, 2, 1, [&announced](const TimingEstimate&) { ++announced; });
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
  job.start(scene, kManyWidth, kManyHeight, 5, 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  job.cancel();
  REQUIRE_FALSE(job.running());
  const std::optional<TimingResult> result = job.take_finished();
  REQUIRE(result);
  REQUIRE(result->cancelled);
  REQUIRE(result->columns.front().pass_ms.size() < 5);
}
