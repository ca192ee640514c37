// What the window does next, as a state machine with named states: when a pass starts, whether
// it is a coarse preview or the full frame, when a resize or a resting camera calls for one,
// what the timing interrupts, when `p` writes and when `r` reads again. Pure: no threads, no
// jobs, no clock of its own; the viewer tells it what happened and does what it says, and the
// tests walk every transition with a stepped clock.
#pragma once

#include <chrono>
#include <string>

namespace raycast {

using Clock = std::chrono::steady_clock;

constexpr int kPreviewStep = 4;  // a slow moving camera traces every 4th pixel of every 4th row
constexpr auto kResizeSettle = std::chrono::milliseconds(300);  // quiet time before a resize re-renders
constexpr auto kMoveSettle = std::chrono::milliseconds(200);    // quiet time before a preview is refined

enum class Stage {
  kResting,         // nothing to do: the picture is the last pass's (complete, or cut short by Esc)
  kPassWanted,      // a pass is wanted (wanted_step): it starts as soon as its accelerator is built
  kBuilding,        // the wanted pass waits for its accelerator, being built in the background
  kSettling,        // the window's size changed: a full pass once it has been still for kResizeSettle
  kRendering,       // a full pass runs
  kPreviewing,      // a coarse pass runs; the full pass follows once the camera rests (kMoveSettle)
  kPreviewed,       // the coarse pass ended; the full pass follows once the camera rests
  kTiming,          // `t`'s timing runs; then rest
  kTimingThenPass,  // the timing interrupted a pass (or a resize): a full pass when it ends
  kQuitting,        // q, Esc when idle, or a closed window: nothing starts any more
};
std::string stage_name(Stage stage);  // "resting", "pass wanted", ...

enum class WriteRequest {
  kNone,
  kWaiting,         // `p` came before the frame was complete: it writes the next full frame
  kWaitingMovedOn,  // ... and the pass it came during was cut short (said once)
};

class Schedule {
 public:
  Stage stage() const { return stage_; }
  // The preview step of the wanted pass: above 1, a coarse pass refined once the camera rests.
  int wanted_step() const { return wanted_step_; }
  WriteRequest write() const { return write_; }
  bool reload_queued() const { return reload_queued_; }  // `r` came while a reload or build ran
  bool quitting() const { return stage_ == Stage::kQuitting; }
  // A pass is wanted now and nothing holds it back: the viewer starts it (or its build).
  bool pass_due() const { return stage_ == Stage::kPassWanted; }
  // A pass is running, wanted or will be: what `p` must wait for, and when the poll is quick.
  bool picture_pending() const;

  // Events from input: each moves from the stage it finds (no change in kQuitting).
  void want_pass(int step);                             // a key changed the picture: a pass of this step
  void camera_moved(bool fast, Clock::time_point now);  // fast: the last full frame is quick enough to repeat
  void resized(Clock::time_point now);
  // A button went down or up: a preview is refined only once kMoveSettle has passed after this.
  void mouse_pressed_or_released(Clock::time_point now) { last_move_ = now; }
  void timing_started();  // the viewer started `t`'s timing
  void cancelled();       // Esc: everything stops, `p` is forgotten
  void quit();
  // `p`: true if the frame may be written now (it is complete and nothing is pending); else
  // the next full frame is written, and a pass is wanted if none is pending.
  bool write_requested(bool frame_complete);
  // `r`: true if a reload may start now (busy: a reload or build runs); else it is queued.
  bool reload_requested(bool scene_job_busy);
  void reload_started() { reload_queued_ = false; }

  // Events from the jobs.
  void build_started();
  void build_ended(bool ok);
  void pass_started(int step);
  // A pass ended: true if `p` waited for it (a full pass) and it should be written now.
  bool pass_ended(int step, bool cancelled);
  void pass_cut_short() {
    if (write_ != WriteRequest::kNone) write_ = WriteRequest::kWaitingMovedOn;
  }
  void timing_ended();
  void scene_replaced();  // a reload was taken in: a full pass of the new scene

  // Time: a resize that has settled, or a camera at rest after a preview, wants the full pass.
  // dragging: a mouse button is down, so the camera is not at rest however long it is still.
  void tick(Clock::time_point now, bool dragging);

 private:
  bool accepts_input() const { return stage_ != Stage::kQuitting; }
  bool timing() const { return stage_ == Stage::kTiming || stage_ == Stage::kTimingThenPass; }

  Stage stage_ = Stage::kPassWanted;  // the first frame is wanted from the start
  int wanted_step_ = 1;
  Clock::time_point last_move_{};
  Clock::time_point last_resize_{};
  WriteRequest write_ = WriteRequest::kNone;
  bool reload_queued_ = false;
};

}  // namespace raycast
