// The `t` and `T` keys' work: the timing of the accelerators (the --time table) on a background
// thread, which the GUI thread polls and cancels without ever waiting for it; and t's rule for
// leaving out a linear list too slow to wait for.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/stopwatch.h"
#include "render/timing.h"
#include "scene/scene.h"

namespace raycast {

// t's rule: accel is left out when it is the linear list and its build, sample and passes are
// expected to take more than limit_s. The trees are always timed: they are what the timing is for.
bool skip_slow_linear(const AccelEstimate& accel, const TimingEstimate& estimate, double limit_s);
// "linear skipped: expected about 23 min; T times every structure", for the terminal and overlay.
std::string skipped_text(const AccelEstimate& accel, const TimingEstimate& estimate);
// skipped_text of each structure the estimate skipped, each after "; ".
std::string skipped_notes(const TimingEstimate& estimate);

class TimingJob {
 public:
  TimingJob() = default;
  ~TimingJob() { cancel(); }
  TimingJob(const TimingJob&) = delete;
  TimingJob& operator=(const TimingJob&) = delete;

  // Cancels and joins any running timing, then starts one. scene must outlive it. options'
  // passes, threads, kinds and skip are used as given; its estimated, if given, is called on the
  // timing's thread once the estimate is known, before the first pass; cancel and progress are
  // the job's own.
  void start(const Scene& scene, int width, int height, TimingOptions options);
  void cancel();  // stops the running timing (if any) and joins it
  // Asks the running timing to stop without waiting (the GUI thread never blocks on it);
  // running() turns false once the pass in progress has seen the flag.
  void request_cancel() { cancel_ = true; }
  bool cancel_requested() const { return cancel_.load(); }

  bool running() const { return running_.load(); }
  bool idle() const;          // nothing runs and no result waits to be taken
  double fraction() const;    // work done, in [0, 1], each pass counted by its estimated time
  double elapsed_s() const;   // since the running (or last) timing started
  std::string stage() const;  // what is running, e.g. "pass 2 kdbvh"
  // What the running (or last) timing is expected to take; nothing until its samples are traced.
  std::optional<TimingEstimate> estimate() const;

  // The result of the timing that ended since the last call, once (cancelled set if Esc).
  std::optional<TimingResult> take_finished();

 private:
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> running_{false};
  mutable std::mutex mutex_;  // guards the members below
  double fraction_ = 0;
  Stopwatch started_;  // when the timing started
  std::string stage_;
  std::optional<TimingEstimate> estimate_;
  std::optional<TimingResult> finished_;
};

}  // namespace raycast
