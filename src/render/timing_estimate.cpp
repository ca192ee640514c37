#include "render/timing_estimate.h"

#include <algorithm>

#include "core/stopwatch.h"
#include "core/time_left.h"

namespace raycast {
namespace {

constexpr int kPacketRays = 8;  // rays traced together, as the renderer's packets

}  // namespace

const AccelEstimate* TimingEstimate::find(AccelKind kind) const {
  for (const AccelEstimate& accel : accels)
    if (accel.kind == kind) return &accel;
  return nullptr;
}

double TimingEstimate::planned_ms(const AccelEstimate& accel) const {
  return accel.build_ms + accel.sample_ms + passes * accel.frame_ms;
}

double TimingEstimate::accel_ms(const AccelEstimate& accel) const {
  return accel.skipped ? accel.build_ms + accel.sample_ms : planned_ms(accel);
}

double TimingEstimate::total_ms() const {
  double total = 0;
  for (const AccelEstimate& accel : accels) total += accel_ms(accel);
  return total;
}

int sample_extent(int pixels) { return (pixels + kSampleStep - 1) / kSampleStep; }

std::optional<double> trace_sample_ms(const Scene& scene, const Accelerator& accelerator, int width, int height,
                                      const std::atomic<bool>* cancel) {
  const Stopwatch watch;
  // The full frame's rays, so that the sample sees the frame's view (a smaller image would
  // change its aspect ratio); consecutive sample pixels of a row make a packet.
  const ImageRays image_rays = scene.camera.image_rays(width, height);
  Ray rays[kPacketRays];
  std::optional<SceneHit> hits[kPacketRays];
  for (int y = 0; y < height; y += kSampleStep) {
    for (int x = 0; x < width; x += kSampleStep * kPacketRays) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return std::nullopt;
      int count = 0;
      for (int px = x; px < width && count < kPacketRays; px += kSampleStep) rays[count++] = image_rays.ray(px, y);
      accelerator.closest_hits(rays, std::size_t(count), Interval{}, hits);
    }
  }
  return watch.elapsed_ms();
}

double frame_ms_from_sample(double sample_ms, int width, int height, int threads) {
  const double sample_pixels = double(sample_extent(width)) * sample_extent(height);
  if (sample_pixels == 0) return 0;
  return sample_ms * (double(width) * height / sample_pixels) / std::max(1, threads);
}

std::string estimate_line(const TimingEstimate& estimate) {
  std::string line = "expected about " + duration_text(estimate.total_ms() / 1000) + ":";
  bool first = true;
  for (const AccelEstimate& accel : estimate.accels) {
    if (accel.skipped) continue;
    line +=
        std::string(first ? " " : ", ") + accel_name(accel.kind) + " " + duration_text(estimate.accel_ms(accel) / 1000);
    first = false;
  }
  const std::string passes = std::to_string(estimate.passes) + (estimate.passes == 1 ? " pass" : " passes");
  return line + " (each: build, sample and " + passes + ")";
}

}  // namespace raycast
