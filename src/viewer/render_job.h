// The window's background render: a pass on its own thread, which the GUI thread polls,
// cancels and restarts. No GL here; the tests drive it directly.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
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
#include "render/depth_span.h"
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
  // threads: render threads per pass; 0 = one per core. The job's own thread waits for passes.
  explicit RenderJob(int threads);
  ~RenderJob();  // cancels, and waits for the pass in progress to stop
  RenderJob(const RenderJob&) = delete;
  RenderJob& operator=(const RenderJob&) = delete;

  // Asks for a pass and returns at once: the running pass (if any) is told to stop and the new
  // one begins as soon as it has (the renderer checks after every packet of 8 pixels). The
  // caller never waits for a pass, however loaded the machine. scene and accelerator must stay
  // alive and unchanged until last_ended() reaches the returned id.
  // cost: a cost pass (RenderOptions::cost), which also measures every ray for the cost image.
  // label: what accelerator is, handed back in the pass's result.
  std::uint64_t start(const Scene& scene, const Camera& camera, const Accelerator& accelerator, int width, int height,
                      int preview_step = 1, bool cost = false, const PassLabel& label = {});
  void request_cancel();  // the running pass, and any waiting to begin, stop soon; no wait
  void cancel();          // request_cancel, then waits until no pass runs

  bool running() const { return busy_.load(); }  // a pass runs or waits to begin
  bool idle() const;                             // nothing runs and no result waits to be taken
  // Every pass with an id up to this one has ended, or was replaced before it began.
  std::uint64_t last_ended() const { return last_ended_.load(); }
  int rows_done() const { return rows_done_.load(); }    // rows (of blocks, for a preview) finished
  int rows_total() const { return rows_total_.load(); }  // rows in the running or last pass
  double elapsed_s() const;                              // since the running (or last) pass began

  // True once after new rows reached the shown frame.
  bool take_dirty() { return dirty_.exchange(false); }
  // The shown frame in one image mode: the finished rows of the running pass over what the
  // previous pass of the same size left. All modes come from the same pass.
  // In the cost mode, view picks tests or time (time where the accelerator cannot count); black
  // until a cost pass has drawn.
  // colours: the cost image's scale for view (the fixed one if none, or if the frame cannot
  // show view).
  ByteImage snapshot(ImageMode mode, const DepthRange& depth_range, CostView view = CostView::kTests,
                     const std::optional<CostColours>& colours = std::nullopt) const;
  // The t of the shown frame's hits (what --depth-range auto maps to black and white).
  std::optional<DepthSpan> shown_depth_span() const;
  // Whether the shown frame's cost comes from the latest pass: false once a normal pass begins.
  bool shows_cost() const;
  Frame frame() const;  // a copy of the shown frame
  // The frame `p` writes: a copy of the shown frame. When no pass runs, the job also frees the
  // buffers the next pass would render into (it makes new ones), so that the window never holds
  // three frames.
  Frame take_frame();

  // The result of the pass that ended since the last call, once. A pass that start() cut
  // short is not reported; one stopped by cancel() or request_cancel() is, with stats.cancelled set.
  std::optional<PassResult> take_finished();
  // take_finished, once a result is there or at_most has passed: for a caller with nothing else
  // to do meanwhile, which then neither polls nor wakes between passes.
  std::optional<PassResult> wait_finished(std::chrono::microseconds at_most);

 private:
  struct Request {
    const Scene* scene = nullptr;
    Camera camera;
    const Accelerator* accelerator = nullptr;
    int width = 0, height = 0, preview_step = 1;
    bool cost = false;
    PassLabel label;
    std::uint64_t id = 0;
  };
  void serve();  // the job's thread: runs requests until the job goes
  void run(const Request& request);
  // The shown frame made ready for request, with fresh buffers if its size is new
  // (else fresh is null), and cost's zeroed buffer if a cost pass of the same size needs one
  // (else null); both made outside the lock.
  void begin_shown_frame(const Request& request, Frame* fresh, std::vector<RayCost>* cost);
  // Copies the rows the running pass finished since the last look into shown_ (frame_mutex_ held).
  void flush_ready_rows() const;

  struct ReadyRows {
    int first_y, rows;
  };

  const int threads_;                // render threads per pass
  std::atomic<bool> cancel_{false};  // tells the running pass to stop
  std::atomic<bool> busy_{false};    // active_ || pending_, for running() without the lock
  std::atomic<bool> dirty_{false};   // rows arrived since take_dirty
  std::atomic<int> rows_done_{0};
  std::atomic<int> rows_total_{0};
  std::atomic<std::uint64_t> last_ended_{0};
  // Two locks, so that starting or taking in a pass never waits for rows being copied into the
  // picture (or the picture being converted for the screen): mutex_ guards the passes' state,
  // frame_mutex_ the shown frame. Taken in that order when both are. (ready_mutex_, below, only
  // guards the list of finished rows.)
  mutable std::mutex mutex_;                // guards everything below but shown_
  std::condition_variable wake_;            // a request came, or the job goes
  std::condition_variable rested_;          // no pass runs any more
  std::condition_variable finished_ready_;  // finished_ was set
  std::optional<Request> pending_;          // the next pass, waiting for the running one to stop
  bool active_ = false;                     // a pass runs on the job's thread
  bool stopping_ = false;                   // the job goes: the thread ends
  std::uint64_t next_id_ = 0;
  Stopwatch started_;               // when the running (or last) pass began
  Frame working_;                   // the renderer's frame; the job's thread's while a pass runs
  mutable std::mutex frame_mutex_;  // guards shown_ and flushing_rows_
  // The last uncut pass's frame, with the rows of the running one copied over it when looked at.
  mutable Frame shown_;
  mutable std::vector<ReadyRows> flushing_rows_;  // ready_rows_ being copied (kept for its capacity)
  // Taken alone by the workers, and inside frame_mutex_ by the readers.
  mutable std::mutex ready_mutex_;
  mutable std::vector<ReadyRows> ready_rows_;  // rows of working_ finished and not yet in shown_
  std::optional<PassResult> finished_;         // the last pass's result, until taken
  std::thread thread_;                         // last: it starts once everything above exists
};

}  // namespace raycast
