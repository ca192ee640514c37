// The `t` key's work: the timing of every accelerator (the --time table) on a background
// thread, which the GUI thread polls and cancels without ever waiting for it.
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

class TimingJob {
 public:
  TimingJob() = default;
  ~TimingJob() { cancel(); }
  TimingJob(const TimingJob&) = delete;
  TimingJob& operator=(const TimingJob&) = delete;

  // Cancels and joins any running timing, then starts one. scene must outlive it. on_estimate,
  // if given, is called on the timing's thread once the estimate is known, before the first pass.
  void start(const Scene& scene, int width, int height, int passes, int threads,
             std::function<void(const TimingEstimate&)> on_estimate = {});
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
