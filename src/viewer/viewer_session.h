// The window's state and the work its keys start, without GLUT or GL: renders, timing,
// writing, reloading, and the text of the title and the status line. glut_window.cpp drives it
// from GLUT's callbacks; the tests drive it directly.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <map>

#include "accel/accel_kinds.h"
#include "core/memory_available.h"
#include "scene/scene.h"
#include "viewer/box_lines.h"
#include "viewer/render_job.h"
#include "viewer/render_size.h"
#include "viewer/scene_job.h"
#include "viewer/timing_job.h"
#include "viewer/viewer_settings.h"
#include "viewer/viewer_state.h"

namespace raycast {

using Clock = std::chrono::steady_clock;

constexpr int kPreviewStep = 4;              // a slow moving camera traces every 4th pixel of every 4th row
constexpr double kFullFrameBudgetMs = 16.0;  // frames at most this slow stay full-size while moving (60 fps)
constexpr double kTurnPerPixel = 0.004;      // radians of turn (or orbit) per pixel of mouse drag
constexpr double kWheelFactor = 0.8;         // one wheel notch towards a point leaves this much of the distance
// What a window pixel costs apart from the render's buffers (kWindowBytesPerPixel counts those):
// Mesa's back buffer and the image it is sent to the X server in, 4 bytes each (an estimate).
constexpr std::uint64_t kDrawableBytesPerPixel = 8;

struct ViewerSession {  // everything the window knows, apart from its GL objects
  // Behind a pointer so that a reload replaces it without moving it: the accelerators refer to
  // its shapes vector itself. Declared before the jobs, which read it, so that it outlives them.
  std::unique_ptr<Scene> scene;
  ViewerSettings settings;
  ViewerState state;
  std::string scene_name;                              // the scene's file name
  std::map<AccelKind, BuiltAccelerator> accelerators;  // built on first use, by scene_job
  SceneJob scene_job;                                  // a reload or a build, in the background
  SceneLoader scene_loader;                            // what `r` reads the file with: load_scene
  bool reload_again = false;                           // `r` came while a reload or a build ran
  RenderJob job;
  TimingJob timing;
  int window_width = 0, window_height = 0;  // the viewport, pixels
  int render_width = 0, render_height = 0;  // the size renders are made at
  // What a new window size is checked against: the GL side sets the texture limit once it has
  // a context; the memory comes from available_memory (tests give their own).
  int max_texture_side = 0;  // GL_MAX_TEXTURE_SIZE; 0: not known, no limit
  std::function<std::optional<MemoryAvailable>()> memory_reader;
  int fitted_width = 0, fitted_height = 0;  // the window size render_width x render_height was fitted to
  bool buffers_held = false;                // a pass has allocated the render job's frames
  std::string render_size_note;             // why renders are smaller than the window, for the overlay
  bool window_too_big = false;              // the window is larger than GL can draw: draw nothing until shrunk
  ImageSize shrunk_to;                      // the size such a window was reshaped to
  std::string window_size_note;             // that it was, for the overlay, until the next resize
  int pass_step = 1;                        // preview_step of the running pass
  bool render_wanted = false;               // start a pass on the next tick
  int wanted_step = 1;                      // its preview_step
  bool resize_pending = false;              // the window size differs from render size
  Clock::time_point last_resize;
  bool refine_pending = false;  // a preview awaits its full render
  Clock::time_point last_move;
  bool dragging = false;                // the left button is down
  bool orbiting = false;                // the right button is down
  int drag_x = 0, drag_y = 0;           // the dragging button's last position, window pixels
  Vec3 orbit_centre = Vec3::Zero();     // world space: what a right drag orbits around
  bool print_next_time = false;         // `b`: print the next render's time
  bool write_pending = false;           // `p` waits for a complete frame
  bool resume_after_timing = false;     // the timing interrupted a render
  bool frame_complete = false;          // the shown frame is one full pass
  bool image_stale = true;              // upload a new snapshot before drawing
  std::optional<PassResult> last_full;  // the last complete full pass, with what traced it
  bool pending_write_moved_on = false;  // the pass `p` waited for was replaced: it writes the next one
  std::string message;                  // the overlay's status when idle
  std::size_t warnings_to_show = 0;     // the scene file's warnings, noted in the overlay until a key
  std::string title;                    // what the title shows now
  // The boxes v draws, kept while the view moves: rebuilt when the structure or level changes.
  const Accelerator* boxes_of = nullptr;  // the structure they come from
  ShownBoxes boxes;
  LineSet box_line_set;
  bool quitting = false;

  // The scene's camera, the settings' accelerator and window size; nothing runs yet.
  ViewerSession(Scene scene, const ViewerSettings& settings);
};

bool busy(const ViewerSession& v);                // a render, a timing, a reload or a build is running
void request_render(ViewerSession& v, int step);  // start a pass with this preview step on the next tick
// The window became width x height (GLUT's reshape): a render at the new size follows once the
// size has settled (resize_pending, last_resize = now). A window with a side above
// max_texture_side cannot be drawn at all (llvmpipe crashed drawing into 32767 x 32767): then
// nothing changes but window_too_big, and the answer is the largest size with its aspect that
// can be, which the window must be reshaped to.
std::optional<ImageSize> window_resized(ViewerSession& v, int width, int height, Clock::time_point now);
// The size to render the window's size at: its own, or the largest with its aspect that fits
// in max_texture_side and in the memory available (kWindowBytesPerPixel a pixel, after
// kDrawableBytesPerPixel a window pixel; the frames the job holds now count as free, as the new
// ones replace them). Reads the memory.
RenderSize render_size_for_window(const ViewerSession& v);
// The camera moved: render at full size if the last full frame took at most kFullFrameBudgetMs,
// else a coarse preview, refined once the camera rests.
void camera_moved(ViewerSession& v);
double frames_per_second(const ViewerSession& v);  // of the last full frame; 0 before the first
// The last full frame's stats if it was traced with the accelerator now chosen; after `b`, none
// until the new one's frame ends (the overlay says "rendering…" rather than another's time).
std::optional<RenderStats> shown_render_stats(const ViewerSession& v);
// Cancels any timing and starts the requested pass, at render_size_for_window when the window's
// size changed (a smaller size is printed once and noted in render_size_note); if its
// accelerator is not built yet, starts building it instead (the pass starts once the build is
// taken in by scene_job_finished).
void start_render(ViewerSession& v);
void write_images_when_ready(ViewerSession& v);  // `p`: now if the frame is complete, else after it
// `r`: starts reading the scene file again in the background; while a reload or a build runs,
// presses are gathered into one more reload after it.
void reload(ViewerSession& v);
// Takes in what the scene job finished: a new scene (the old one kept, and a message, if the
// file cannot be used) or a built accelerator; then the reload asked for meanwhile, if any.
void scene_job_finished(ViewerSession& v, PreparedScene prepared);
// A key changed the image mode: the cost image needs a cost pass, if the shown frame is not one.
void mode_changed(ViewerSession& v);
// In the cost mode, the overlay's lines about it: the scale, and the last cost pass's mean and
// largest tests (or nanoseconds) per ray; for Embree, that it cannot count. Empty in other modes.
std::vector<std::string> cost_lines(const ViewerSession& v);
// The view the cost image shows: the chosen one, or time for an accelerator that cannot count.
CostView shown_cost_view(const ViewerSession& v);

// With v on, the tree's boxes at the chosen level (clamped to the tree's, into state.box_level)
// as lines projected by the current camera; null with v off or before the structure is built.
// The overlay line about them goes into line.
const LineSet* boxes_to_draw(ViewerSession& v, std::string& line);

// `l`: the view as scene file lines, "camera X Y Z RY q W X Y Z" and "screen W H", exact to the
// bit, with a heading (view_text).
std::string view_text(const ViewerSession& v);

// The point the ray through window pixel (x, y) (y = 0 the top row, as GLUT counts) hits
// first, with the accelerator in use; none on the background or before it is built.
std::optional<Vec3> point_under(const ViewerSession& v, int x, int y);
// Right button down at (x, y): a drag orbits around the point there, or the scene's centre.
void start_orbit(ViewerSession& v, int x, int y);
// The right drag reached (x, y): eye and view turn together around orbit_centre, so that
// the centre stays where it is in the picture and at the same distance.
void orbit_to(ViewerSession& v, int x, int y);
// Wheel notches at (x, y), positive towards the point there (or the scene's centre): a notch
// towards leaves kWheelFactor of the eye's distance to it, one away divides by it, so the eye
// never passes through the point.
void wheel(ViewerSession& v, int x, int y, int notches);

void start_timing(ViewerSession& v);  // `t`
void pass_finished(ViewerSession& v, const PassResult& pass);
void timing_finished(ViewerSession& v, const TimingResult& result);
std::string status_text(const ViewerSession& v);  // the overlay's status line
// "N warnings (see terminal)" while the last read scene's warnings are unacknowledged, else "".
std::string warnings_notice(const ViewerSession& v);
std::string title_text(const ViewerSession& v);  // the window title

}  // namespace raycast
