// The window's background render: a pass on its own thread, which the GUI thread polls,
// cancels and restarts. No GL here; the tests drive it directly.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "accel/accel_kinds.h"
#include "core/image_io.h"
#include "core/stopwatch.h"
#include "render/cost_image.h"
#include "render/frame.h"
#include "render/renderer.h"

namespace raycast {

// What made a pass, carried with it so that whatever shows or writes its frame names the
// accelerator that traced it, not the one chosen since.
struct PassLabel {
  AccelKind accel = AccelKind::kLinear;  // the structure it traced with
  double build_ms = 0;                   // that structure's build time
};

// How a pass that ended went.
struct PassResult {
  PassLabel label;    // the accelerator that traced it, and its build time
  RenderStats stats;  // time, rays, threads, and whether it was cancelled
  int width = 0;      // pixels
  int height = 0;
  int preview_step = 1;             // 1 for a full-resolution pass
  Camera camera;                    // the view it traced
  std::optional<CostSummary> cost;  // a cost pass's mean and largest tests and times per ray
};

class RenderJob {
 public:
  explicit RenderJob(int threads) : threads_(threads) {}  // threads per pass; 0 = one per core
  ~RenderJob() { cancel(); }
  RenderJob(const RenderJob&) = delete;
  RenderJob& operator=(const RenderJob&) = delete;

  // Cancels and joins the running pass, then starts a new one. The renderer checks the cancel
  // flag after every packet of 8 pixels, so this waits for one packet per thread at most. scene and accelerator
  // must stay alive and unchanged until the pass ends (call cancel() before replacing them).
  // cost: a cost pass (RenderOptions::cost), which also measures every ray for the cost image.
  // label: what accelerator is, handed back in the pass's result.
  void start(const Scene& scene, const Camera& camera, const Accelerator& accelerator, int width, int height,
             int preview_step = 1, bool cost = false, const PassLabel& label = {});
  void cancel();  // stops the running pass (if any) and joins it

  bool running() const { return running_.load(); }
  bool idle() const;                                                   // nothing runs and no result waits to be taken
  int rows_done() const { return rows_done_.load(); }                  // rows (of blocks, for a preview) finished
  int rows_total() const { return rows_total_.load(); }                // rows in the running or last pass
  double elapsed_s() const { return started_.elapsed_ms() / 1000.0; }  // since the running (or last) pass started

  // True once after new rows reached the shown frame.
  bool take_dirty() { return dirty_.exchange(false); }
  // The shown frame in one image mode: the finished rows of the running pass over what the
  // previous pass of the same size left. All modes come from the same pass.
  // In the cost mode, view picks tests or time (time where the accelerator cannot count); black
  // until a cost pass has drawn.
  ByteImage snapshot(ImageMode mode, const DepthRange& depth_range, CostView view = CostView::kTests) const;
  // Whether the shown frame's cost comes from the latest pass: false once a normal pass starts.
  bool shows_cost() const;
  Frame frame() const;  // a copy of the shown frame
  // The frame `p` writes, once no pass runs: the last pass's own buffers, moved out, when it was
  // a full pass that ended uncut (the next pass renders into new ones), else a copy of the shown
  // frame. Moving saves the window a copy of the largest thing it holds.
  Frame take_frame();

  // The result of the pass that ended since the last call, once. A pass that start() cut
  // short is not reported; one stopped by cancel() is, with stats.cancelled set.
  std::optional<PassResult> take_finished();

 private:
  void run(const Scene& scene, Camera camera, const Accelerator& accelerator, int width, int height, int preview_step,
           bool cost, PassLabel label);

  const int threads_;                 // render threads per pass
  std::thread thread_;                // the running pass, if joinable
  std::atomic<bool> cancel_{false};   // tells the renderer to stop
  std::atomic<bool> running_{false};  // a pass is running
  std::atomic<bool> dirty_{false};    // rows arrived since take_dirty
  std::atomic<int> rows_done_{0};
  std::atomic<int> rows_total_{0};
  Stopwatch started_;         // when the running (or last) pass started; only start() sets it, on the caller's thread
  Frame working_;             // the renderer's frame; only the pass's thread touches it while one runs
  std::atomic<bool> working_whole_{false};  // working_ holds a full pass that ended uncut
  mutable std::mutex mutex_;  // guards shown_ and finished_
  Frame shown_;               // rows copied out of working_ as they finish
  std::optional<PassResult> finished_;  // the last pass's result, until taken
};

}  // namespace raycast
