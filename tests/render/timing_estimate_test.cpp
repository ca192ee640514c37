// The timing's estimate: the sample is every 8th pixel of every 8th row of the frame's own
// rays, a full frame is the sample scaled by the pixels it stands for, and the announced line
// adds each structure's build, sample and passes.
#include <catch2/catch.hpp>

#include <atomic>
#include <mutex>
#include <vector>

#include "render/timing_estimate.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

// Hits nothing, and remembers every ray it was asked about (and can raise a flag after some).
class RecordingAccelerator : public Accelerator {
 public:
  std::optional<SceneHit> closest_hit(const Ray& ray, const Interval&) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    rays_.push_back(ray);
    if (cancel_after_ && rays_.size() >= *cancel_after_) cancel_ = true;
    return std::nullopt;
  }
  std::vector<Ray> rays() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return rays_;
  }
  void cancel_after(std::size_t rays) { cancel_after_ = rays; }
  const std::atomic<bool>* cancel_flag() const { return &cancel_; }

 private:
  mutable std::mutex mutex_;
  mutable std::vector<Ray> rays_;
  std::optional<std::size_t> cancel_after_;
  mutable std::atomic<bool> cancel_{false};
};

}  // namespace

TEST_CASE("Timing estimate: the sample is every 8th column of every 8th row, rounded up",
          "[render][timing][estimate]") {
  CHECK(sample_extent(0) == 0);
  CHECK(sample_extent(1) == 1);
  CHECK(sample_extent(8) == 1);
  CHECK(sample_extent(9) == 2);
  CHECK(sample_extent(640) == 80);
}

TEST_CASE("Timing estimate: the sample traces the frame's own rays at columns and rows 0, 8, 16, ...",
          "[render][timing][estimate]") {
  const Scene scene = load_text("sample", kSmallScene);
  RecordingAccelerator accelerator;
  const std::optional<double> ms = trace_sample_ms(scene, accelerator, 20, 12, nullptr);
  REQUIRE(ms);
  CHECK(*ms >= 0);
  const ImageRays frame_rays = scene.camera.image_rays(20, 12);  // the full frame's, not a small image's
  std::vector<Ray> expected;
  for (int y : {0, 8})
    for (int x : {0, 8, 16}) expected.push_back(frame_rays.ray(x, y));
  const std::vector<Ray> traced = accelerator.rays();
  REQUIRE(traced.size() == expected.size());  // 3 columns x 2 rows
  for (std::size_t i = 0; i < traced.size(); ++i) {
    CHECK(traced[i].origin == expected[i].origin);
    CHECK(traced[i].direction == expected[i].direction);
  }
}

TEST_CASE("Timing estimate: a cancelled sample gives no time", "[render][timing][estimate][cancel]") {
  const Scene scene = load_text("sample_cancel", kSmallScene);
  RecordingAccelerator accelerator;
  accelerator.cancel_after(1);  // the flag rises during the first packet
  CHECK_FALSE(trace_sample_ms(scene, accelerator, 200, 200, accelerator.cancel_flag()));
  CHECK(accelerator.rays().size() == 8);  // one packet: the flag is read between packets
}

TEST_CASE("Timing estimate: a full frame is the sample's time per pixel times its pixels, shared by the threads",
          "[render][timing][estimate]") {
  CHECK(frame_ms_from_sample(2.0, 64, 48, 1) == Approx(2.0 * 64 * 48 / (8 * 6)));  // 128 ms
  CHECK(frame_ms_from_sample(2.0, 64, 48, 2) == Approx(64.0));
  CHECK(frame_ms_from_sample(2.0, 65, 48, 1) == Approx(2.0 * 65 * 48 / (9 * 6)));  // a ninth column sampled
  CHECK(frame_ms_from_sample(2.0, 0, 48, 1) == 0);
}

TEST_CASE("Timing estimate: the announced line adds each structure's build, sample and passes",
          "[render][timing][estimate]") {
  TimingEstimate estimate;
  estimate.passes = 5;
  estimate.accels = {AccelEstimate{AccelKind::kLinear, 0, 100, 7000}, AccelEstimate{AccelKind::kKdBvh, 200, 5, 300}};
  CHECK(estimate.accel_ms(estimate.accels[0]) == Approx(35100));  // 0 + 100 + 5 * 7000
  CHECK(estimate.accel_ms(estimate.accels[1]) == Approx(1705));   // 200 + 5 + 5 * 300
  CHECK(estimate.total_ms() == Approx(36805));
  CHECK(estimate_line(estimate) == "expected about 37 s: linear 35 s, kdbvh 1.7 s (each: build, sample and 5 passes)");
}
