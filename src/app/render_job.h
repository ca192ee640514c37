// The window's background work: a render pass (or the timing table) on its own thread, which
// the GUI thread polls, cancels and restarts. No GL here; the tests drive it directly.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "render/frame.h"
#include "render/renderer.h"
#include "render/timing.h"

namespace raycast {

// One image of the shown frame, as the display wants it.
struct RgbImage {
  int width = 0;                  // pixels
  int height = 0;                 // pixels
  std::vector<std::uint8_t> rgb;  // 8-bit RGB, top row first (to_rgb8)
};

// How a pass that ended went.
struct PassResult {
  RenderStats stats;  // time, rays, threads, and whether it was cancelled
  int width = 0;      // pixels
  int height = 0;
  int preview_step = 1;  // 1 for a full-resolution pass
};

class RenderJob {
 public:
  explicit RenderJob(int threads) : threads_(threads) {}  // threads per pass; 0 = one per core
  ~RenderJob() { cancel(); }
  RenderJob(const RenderJob&) = delete;
  RenderJob& operator=(const RenderJob&) = delete;

  // Cancels and joins the running pass, then starts a new one. The renderer checks the cancel
  // flag after every row, so this waits for one row per thread at most. scene and accelerator
  // must stay alive and unchanged until the pass ends (call cancel() before replacing them).
  void start(const Scene& scene, const Camera& camera, const Accelerator& accelerator, int width, int height,
             int preview_step = 1);
  void cancel();  // stops the running pass (if any) and joins it

  bool running() const { return running_.load(); }
  int rows_done() const { return rows_done_.load(); }    // rows (of blocks, for a preview) finished
  int rows_total() const { return rows_total_.load(); }  // rows in the running or last pass

  // True once after new rows reached the shown frame.
  bool take_dirty() { return dirty_.exchange(false); }
  // The shown frame in one image mode: the finished rows of the running pass over what the
  // previous pass of the same size left. All modes come from the same pass.
  RgbImage snapshot(ImageMode mode, const DepthRange& depth_range) const;
  Frame frame() const;  // a copy of the shown frame

  // The result of the pass that ended since the last call, once. A pass that start() cut
  // short is not reported; one stopped by cancel() is, with stats.cancelled set.
  std::optional<PassResult> take_finished();

 private:
  void run(const Scene& scene, Camera camera, const Accelerator& accelerator, int width, int height, int preview_step);

  const int threads_;                 // render threads per pass
  std::thread thread_;                // the running pass, if joinable
  std::atomic<bool> cancel_{false};   // tells the renderer to stop
  std::atomic<bool> running_{false};  // a pass is running
  std::atomic<bool> dirty_{false};    // rows arrived since take_dirty
  std::atomic<int> rows_done_{0};
  std::atomic<int> rows_total_{0};
  Frame working_;                       // the renderer's frame; only the pass's thread touches it
  mutable std::mutex mutex_;            // guards shown_ and finished_
  Frame shown_;                         // rows copied out of working_ as they finish
  std::optional<PassResult> finished_;  // the last pass's result, until taken
};

// The `t` key: run_timing (linear vs KdBVH, the --time table) on a background thread.
class TimingJob {
 public:
  TimingJob() = default;
  ~TimingJob() { cancel(); }
  TimingJob(const TimingJob&) = delete;
  TimingJob& operator=(const TimingJob&) = delete;

  // Cancels and joins any running timing, then starts one. scene must outlive it.
  void start(const Scene& scene, int width, int height, int passes, int threads);
  void cancel();  // stops the running timing (if any) and joins it
  // Asks the running timing to stop without waiting (the GUI thread never blocks on it);
  // running() turns false once the pass in progress has seen the flag.
  void request_cancel() { cancel_ = true; }

  bool running() const { return running_.load(); }
  double fraction() const;    // work done, in [0, 1]
  std::string stage() const;  // what is running, e.g. "pass 2 kdbvh"

  // The result of the timing that ended since the last call, once (cancelled set if Esc).
  std::optional<TimingResult> take_finished();

 private:
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> running_{false};
  mutable std::mutex mutex_;  // guards the members below
  double fraction_ = 0;
  std::string stage_;
  std::optional<TimingResult> finished_;
};

}  // namespace raycast
