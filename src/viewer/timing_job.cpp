#include "viewer/timing_job.h"

#include "core/time_left.h"

namespace raycast {

bool skip_slow_linear(const AccelEstimate& accel, const TimingEstimate& estimate, double limit_s) {
  return accel.kind == AccelKind::kLinear && estimate.planned_ms(accel) > limit_s * 1000;
}

std::string skipped_text(const AccelEstimate& accel, const TimingEstimate& estimate) {
  return accel_name(accel.kind) + " skipped: expected about " + duration_text(estimate.planned_ms(accel) / 1000) +
         "; T times every structure";
}

std::string skipped_notes(const TimingEstimate& estimate) {
  std::string notes;
  for (const AccelEstimate& accel : estimate.accels)
    if (accel.skipped) notes += "; " + skipped_text(accel, estimate);
  return notes;
}

void TimingJob::start(const Scene& scene, int width, int height, TimingOptions options) {
  cancel();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    fraction_ = 0;
    stage_ = "starting";
    started_ = Stopwatch();
    estimate_.reset();
    finished_.reset();
  }
  cancel_ = false;
  running_ = true;
  thread_ = std::thread([this, &scene, width, height, options = std::move(options)]() mutable {
    std::function<void(const TimingEstimate&)> on_estimate = std::move(options.estimated);
    options.cancel = &cancel_;
    options.progress = [this](double fraction, const std::string& stage) {
      std::lock_guard<std::mutex> lock(mutex_);
      fraction_ = fraction;
      stage_ = stage;
    };
    options.estimated = [this, &on_estimate](const TimingEstimate& estimate) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        estimate_ = estimate;
      }
      if (on_estimate) on_estimate(estimate);
    };
    TimingResult result = run_timing(scene, width, height, options);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_ = std::move(result);
    }
    running_ = false;
  });
}

void TimingJob::cancel() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

double TimingJob::elapsed_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return started_.elapsed_ms() / 1000.0;
}

double TimingJob::fraction() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return fraction_;
}

std::string TimingJob::stage() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stage_;
}

std::optional<TimingEstimate> TimingJob::estimate() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return estimate_;
}

bool TimingJob::idle() const {
  if (running()) return false;  // (finished_ is set before running_ is cleared)
  std::lock_guard<std::mutex> lock(mutex_);
  return !finished_.has_value();
}

std::optional<TimingResult> TimingJob::take_finished() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<TimingResult> result;
  result.swap(finished_);
  return result;
}

}  // namespace raycast
