#include "viewer/timing_job.h"

namespace raycast {

void TimingJob::start(const Scene& scene, int width, int height, int passes, int threads,
                      std::function<void(const TimingEstimate&)> on_estimate) {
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
  thread_ = std::thread([this, &scene, width, height, passes, threads, on_estimate = std::move(on_estimate)] {
    TimingOptions options;
    options.passes = passes;
    options.threads = threads;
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
