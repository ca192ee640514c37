// The window's state and the work its keys start, without GLUT: renders, timing, writing,
// reloading, and the text of the title and the status line. viewer.cpp drives it from GLUT's
// callbacks.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "app/display.h"
#include "app/options.h"
#include "app/render_job.h"
#include "app/viewer_state.h"
#include "render/timing.h"
#include "scene/scene.h"

namespace raycast {

using Clock = std::chrono::steady_clock;

constexpr int kTimingPasses = 5;  // the `t` key's passes, as --time's default

struct Viewer {  // everything the window knows
  Scene scene;
  Options options;
  ViewerState state;
  std::string scene_name;                        // the scene's file name
  std::unique_ptr<Accelerator> accelerators[2];  // by AccelKind, built on first use
  double build_ms[2] = {0, 0};                   // their build times
  RenderJob job;
  TimingJob timing;
  std::unique_ptr<Display> display;         // null once quitting
  int window_width = 0, window_height = 0;  // the viewport, pixels
  int render_width = 0, render_height = 0;  // the size renders are made at
  int pass_step = 1;                        // preview_step of the running pass
  bool render_wanted = false;               // start a pass on the next tick
  int wanted_step = 1;                      // its preview_step
  bool resize_pending = false;              // the window size differs from render size
  Clock::time_point last_resize;
  bool refine_pending = false;  // a preview awaits its full render
  Clock::time_point last_move;
  bool dragging = false;                // the left button is down
  int drag_x = 0, drag_y = 0;           // its last position, pixels
  bool print_next_time = false;         // `b`: print the next render's time
  bool write_pending = false;           // `p` waits for a complete frame
  bool resume_after_timing = false;     // the timing interrupted a render
  bool frame_complete = false;          // the shown frame is one full pass
  bool image_stale = true;              // upload a new snapshot before drawing
  std::optional<PassResult> last_full;  // the last complete full pass
  std::string message;                  // the overlay's status when idle
  std::string title;                    // what the title shows now
  bool quitting = false;

  explicit Viewer(int threads) : job(threads) {}
};

bool busy(const Viewer& v);                                 // a render or timing is running
const Accelerator& accelerator(Viewer& v, AccelKind kind);  // built on first use
double rays_per_s(const RenderStats& stats);
void request_render(Viewer& v, int step);  // start a pass with this preview step on the next tick
void start_render(Viewer& v);              // cancel any timing and start the requested pass
void write_images_when_ready(Viewer& v);   // `p`: now if the frame is complete, else after it
void reload(Viewer& v);                    // `r`: a new scene, or the old one and a message
void start_timing(Viewer& v);              // `t`
void pass_finished(Viewer& v, const PassResult& pass);
void timing_finished(Viewer& v, const TimingResult& result);
std::string status_text(const Viewer& v);  // the overlay's status line
std::string title_text(const Viewer& v);   // the window title

}  // namespace raycast
