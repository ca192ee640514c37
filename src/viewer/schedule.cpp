#include "viewer/schedule.h"

namespace raycast {

std::string stage_name(Stage stage) {
  switch (stage) {
    case Stage::kResting: return "resting";
    case Stage::kPassWanted: return "pass wanted";
    case Stage::kBuilding: return "building";
    case Stage::kSettling: return "settling";
    case Stage::kRendering: return "rendering";
    case Stage::kPreviewing: return "previewing";
    case Stage::kPreviewed: return "previewed";
    case Stage::kTiming: return "timing";
    case Stage::kTimingThenPass: return "timing, then a pass";
    case Stage::kQuitting: return "quitting";
  }
  return "?";
}

bool Schedule::picture_pending() const {
  switch (stage_) {
    case Stage::kResting:
    case Stage::kTiming:
    case Stage::kQuitting: return false;
    default: return true;
  }
}

void Schedule::want_pass(int step) {
  // A settling window's pass comes once the size is still, and is a full one anyway.
  if (!accepts_input() || stage_ == Stage::kSettling) return;
  stage_ = Stage::kPassWanted;
  wanted_step_ = step;
}

void Schedule::camera_moved(bool fast, Clock::time_point now) {
  last_move_ = now;
  if (!accepts_input() || stage_ == Stage::kSettling) return;
  want_pass(fast ? 1 : kPreviewStep);
}

void Schedule::resized(Clock::time_point now) {
  last_resize_ = now;
  if (!accepts_input()) return;
  // The timing keeps its size; the window's new one is rendered once the timing ends.
  stage_ = timing() ? Stage::kTimingThenPass : Stage::kSettling;
}

void Schedule::timing_started() {
  if (!accepts_input()) return;
  stage_ = stage_ == Stage::kResting || stage_ == Stage::kTiming ? Stage::kTiming : Stage::kTimingThenPass;
}

void Schedule::cancelled() {
  if (!accepts_input()) return;
  stage_ = Stage::kResting;
  write_ = WriteRequest::kNone;
}

void Schedule::quit() { stage_ = Stage::kQuitting; }

bool Schedule::write_requested(bool frame_complete) {
  if (!accepts_input()) return false;
  // During a timing that started at rest, the shown frame is still the view's complete frame.
  if (frame_complete && (stage_ == Stage::kResting || stage_ == Stage::kTiming)) return true;
  if (write_ == WriteRequest::kNone) write_ = WriteRequest::kWaiting;
  if (stage_ == Stage::kResting || stage_ == Stage::kTiming) want_pass(1);
  return false;
}

bool Schedule::reload_requested(bool scene_job_busy) {
  if (!accepts_input()) return false;
  if (!scene_job_busy) return true;
  reload_queued_ = true;
  return false;
}

void Schedule::build_started() {
  if (stage_ == Stage::kPassWanted) stage_ = Stage::kBuilding;
}

void Schedule::build_ended(bool ok) {
  if (stage_ == Stage::kBuilding) stage_ = ok ? Stage::kPassWanted : Stage::kResting;
}

void Schedule::pass_started(int step) {
  if (stage_ != Stage::kPassWanted) return;
  stage_ = step == 1 ? Stage::kRendering : Stage::kPreviewing;
}

bool Schedule::pass_ended(int step, bool cancelled) {
  if (cancelled) return false;  // whoever cancelled it has already moved the stage on
  if (step != 1) {
    if (stage_ == Stage::kPreviewing) stage_ = Stage::kPreviewed;
    return false;
  }
  if (stage_ == Stage::kRendering) stage_ = Stage::kResting;
  // A full pass that ended is the frame `p` waited for, whatever was chosen since (`b`).
  const bool write_now = write_ != WriteRequest::kNone;
  write_ = WriteRequest::kNone;
  return write_now;
}

void Schedule::timing_ended() {
  if (stage_ == Stage::kTimingThenPass) {
    stage_ = Stage::kPassWanted;
    wanted_step_ = 1;
  } else if (stage_ == Stage::kTiming) {
    stage_ = Stage::kResting;
  }
}

void Schedule::scene_replaced() {
  if (!accepts_input() || stage_ == Stage::kSettling) return;
  stage_ = Stage::kPassWanted;
  wanted_step_ = 1;
}

void Schedule::tick(Clock::time_point now, bool dragging) {
  if (stage_ == Stage::kSettling && now - last_resize_ >= kResizeSettle) {
    stage_ = Stage::kPassWanted;
    wanted_step_ = 1;
  } else if ((stage_ == Stage::kPreviewing || stage_ == Stage::kPreviewed) && !dragging &&
             now - last_move_ >= kMoveSettle) {
    stage_ = Stage::kPassWanted;
    wanted_step_ = 1;
  }
}

}  // namespace raycast
