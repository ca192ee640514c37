// The window's controller, without GLUT or GL: everything the window does, driven by input
// methods and a clock. The GLUT window and --headless translate their events into these calls
// and draw what view() returns; the tests and the monkey call them directly.
//
// Input: key, button, motion, wheel, resize, close, and tick(now), the only way time comes in.
// None of them throws or waits for a background job: an internal error is printed with what was
// being handled, the window keeps its last frame and goes on. What happens next is decided by a
// Schedule (viewer/schedule.h), whose named states the tests walk.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "accel/accel_kinds.h"
#include "core/image_io.h"
#include "core/line_set.h"
#include "core/memory_available.h"
#include "core/scale_bar.h"
#include "scene/scene.h"
#include "viewer/box_lines.h"
#include "viewer/file_watch.h"
#include "viewer/inspector.h"
#include "viewer/key_table.h"
#include "viewer/overlay_layout.h"
#include "viewer/render_job.h"
#include "viewer/render_size.h"
#include "viewer/scene_job.h"
#include "viewer/schedule.h"
#include "viewer/timing_job.h"
#include "viewer/viewer_settings.h"
#include "viewer/viewer_state.h"
#include "viewer/write_job.h"

namespace raycast {

constexpr double kFullFrameBudgetMs = 16.0;  // frames at most this slow stay full-size while moving (60 fps)
constexpr double kOrbitPerPixel = 0.004;  // radians of orbit per pixel of a right drag (the left drag: turn_per_pixel)
constexpr double kWheelFactor = 0.8;      // one wheel notch towards a point leaves this much of the distance
constexpr int kIdlePollMs = 30;           // how often the window ticks while nothing runs
constexpr double kWriteWaitS = 10;        // how long stopping waits for `p`'s files at least
constexpr int kBusyPollMs = 2;            // ... and while something does: a finished frame shows at once
constexpr int kClickRadius = 4;  // window pixels: a left press released within this of where it began is a click
// What a window pixel costs apart from the render's buffers (kWindowBytesPerPixel counts those):
// Mesa's back buffer and the image it is sent to the X server in, 4 bytes each (an estimate).
constexpr std::uint64_t kDrawableBytesPerPixel = 8;

enum class MouseButton { kLeft, kRight, kOther };

// Everything one frame of the window shows.
struct ViewerView {
  int width = 0, height = 0;         // the window (viewport), pixels: the picture and the strip under it
  int picture_height = 0;            // the window's top rows the picture fills; a strip under them (the cost
                                     // view's colour bar and lines) keeps those off the picture
  bool drawable = true;              // false while the window is larger than GL can draw (it is being shrunk)
  const ByteImage* image = nullptr;  // the picture in the shown mode; null before the first pass
  std::uint64_t image_version = 0;   // changes whenever *image does: upload it again
  std::vector<std::string> overlay;  // the overlay's lines, top first; empty with the overlay off
  std::optional<ScaleBar> bar;       // the cost image's colour scale, in the strip under the picture
  OverlayLayout layout;              // the overlay laid out in the window's pixels, what is drawn
  const LineSet* boxes = nullptr;    // v's boxes, projected by the camera; null with v off
  // The inspector's lines (inspection_drawing.h), one set per colour, projected as boxes are;
  // null with the inspector off or before its first walk.
  const std::vector<LineSet>* inspection = nullptr;
  float picture_brightness = 1;  // the picture's colours times this: dimmed while the inspector is on
  std::string title;
};

// What the viewer reads from the world, replaceable in tests.
struct ViewerHooks {
  SceneLoader load;                                        // what `r` reads the scene file with (load_scene if empty)
  std::function<std::optional<MemoryAvailable>()> memory;  // available_memory if empty
};

class Viewer {
 public:
  // The scene's camera (or --camera's), the settings' accelerator and window size; the first
  // pass is wanted from the start and begins at the first tick.
  Viewer(Scene scene, const ViewerSettings& settings, ViewerHooks hooks = {});
  ~Viewer();  // stops the jobs (see stop)
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // ---- input ----
  void key(KeyCode key);  // GLUT's ASCII codes (8 Backspace, 9 Tab, 27 Esc), or kKeyHome, kKeyEnd
  // Positions are window pixels, y = 0 the top row (as GLUT counts). While inspecting, a left
  // press released within kClickRadius is a click: it inspects the pixel under it.
  void button(MouseButton button, bool down, int x, int y);
  void motion(int x, int y);              // with a button down (GLUT's motion callback)
  void wheel(int notches, int x, int y);  // positive: towards the point under the cursor
  // The window became width x height. A size GL cannot draw is answered with the largest with
  // its aspect that it can, which the window must be reshaped to.
  std::optional<ImageSize> resize(int width, int height);
  void close(const std::string& why);  // the window is gone (closed, destroyed): quit
  void tick(Clock::time_point now);
  // Turns the inspector on and picks pixel (image_x, image_y) of the picture's image (top-left
  // origin, as in the PNG): its ray is walked (now, or once the picture's pass or the structure
  // in use is ready) and its last step shown; stdout gets walk_table's table unless --quiet.
  void inspect(int image_x, int image_y);
  // GL_MAX_TEXTURE_SIZE, once the front-end has a context (0: no limit).
  void set_max_texture_side(int side) { max_texture_side_ = side; }

  // ---- output ----
  ViewerView view();    // everything the next frame shows (the picture converted as needed)
  bool take_redraw();   // something view() shows has changed since the last call
  int poll_ms() const;  // how soon the next tick is wanted
  bool quitting() const { return schedule_.quitting(); }
  bool quit_asked() const { return quit_asked_; }  // a quit key came (--headless: the keys stop there)
  bool idle() const;  // nothing runs, is wanted or waits to be taken in: a headless run is done
  // Stops the jobs so that the scene can go: the render at once; the timing, a reload or a
  // build, which cannot stop half-way, are waited for up to wait_s. False if one still runs:
  // then the viewer must not be destroyed (the process ends without it).
  bool stop(double wait_s);
  std::string unfinished_work() const;  // what stop found still running, for the message

  // ---- read-only, for --headless and tests ----
  const ViewerState& state() const { return state_; }
  const Schedule& schedule() const { return schedule_; }
  const Scene& scene() const { return *scene_; }
  const std::optional<PassResult>& last_full_pass() const { return results_.last_full; }
  bool frame_complete() const { return results_.frame_complete; }
  const std::string& message() const { return results_.message; }
  std::size_t internal_errors() const { return results_.internal_errors; }  // reported by guarded() so far
  ImageSize render_size() const { return {input_.render_width, input_.render_height}; }
  // The window: the picture and, in the cost view with the overlay on, the strip under it.
  ImageSize window_size() const { return {input_.window_width, input_.window_height + strip_height()}; }
  ImageSize picture_size() const { return {input_.window_width, input_.window_height}; }
  const std::string& render_size_note() const { return input_.render_size_note; }
  const BuiltAccelerator* built(AccelKind kind) const;  // null until built
  // The inspector: its pixel and walk; the step shown is state().inspect_step, an index into
  // its shown_steps().
  const Inspector& inspector() const { return inspector_; }
  Frame frame() const { return jobs_.render.frame(); }  // a copy of the shown frame
  std::string status() const;                           // the overlay's status line
  std::string title() const;
  std::vector<std::string> cost_lines() const;  // the overlay's lines about the cost image
  std::string depth_line() const;               // the depth mode's range in use, else ""
  std::string watch_line() const;               // the overlay's line about watching the scene's files
  // The point the ray through window pixel (x, y) hits first; none on the background or before
  // the accelerator in use is built.
  std::optional<Vec3> point_under(int x, int y) const;

 private:
  // The window's input as it stands: its size and the mouse.
  struct Input {
    int window_width = 0, window_height = 0;  // the picture's part of the window, pixels
    int render_width = 0, render_height = 0;  // the size passes are made at
    int fitted_width = 0, fitted_height = 0;  // the window size the render size was fitted to
    std::string render_size_note;             // why renders are smaller than the window
    bool window_too_big = false;              // larger than GL can draw: nothing drawn until shrunk
    ImageSize shrunk_to;                      // the size such a window was reshaped to
    std::string window_size_note;             // that it was, until the next resize
    bool dragging = false;                    // the left button is down: a drag turns the view
    bool orbiting = false;                    // the right button is down: a drag orbits
    int drag_x = 0, drag_y = 0;               // the dragging button's last position
    bool click_pending = false;               // inspecting, the left button went down and has not left kClickRadius
    int press_x = 0, press_y = 0;             // where it went down
    Vec3 orbit_centre = Vec3::Zero();         // world space: what a right drag orbits around
  };
  // The background work and what the schedule waits for.
  struct Jobs {
    explicit Jobs(int threads) : render(threads) {}
    RenderJob render;
    TimingJob timing;
    SceneJob scene;               // a reload or a build
    WriteJob write;               // `p`'s files
    bool write_queued = false;    // `p` came while a write ran
    std::uint64_t last_pass = 0;  // the id of the last pass started
    // A scene a reload replaced, with its structures, kept until no job reads them any more.
    struct Retired {
      std::unique_ptr<Scene> scene;  // before the structures, which refer to its shapes: destroyed after them
      std::map<AccelKind, BuiltAccelerator> accelerators;
      std::uint64_t last_pass = 0;  // the last pass that may read them
      bool timing_reads = false;    // a cancelled timing may still read the scene
    };
    std::vector<Retired> retired;
  };
  // What the passes, the timing and the writes left, and what the overlay says about them.
  struct Results {
    std::optional<PassResult> last_full;   // the last complete full pass, with what traced it
    std::optional<PassResult> last_plain;  // ... of those, the last that was not a cost pass: the render's time
    bool frame_complete = false;           // the shown frame is one full pass of the current view
    bool buffers_held = false;             // a pass has allocated the render job's frames
    bool print_next_time = false;          // `b`: print the next full pass's time even if quiet
    std::string message;                   // the overlay's status when nothing runs
    std::size_t warnings_to_show = 0;      // the scene file's warnings, noted until a key
    std::string last_error;                // the last internal error, printed once
    std::size_t internal_errors = 0;       // how many exceptions guarded() caught
    ByteImage image;                       // the shown mode's picture, as view() last made it
    std::uint64_t image_version = 0;
    std::optional<DepthSpan> image_depth_span;  // the t of the hits in image's frame (the depth line's auto range)
    bool image_stale = true;                    // make image again before the next view
    bool redraw = true;                         // take_redraw's answer
    // v's boxes, kept while the view moves: made again when the structure or level changes.
    const Accelerator* boxes_of = nullptr;
    ShownBoxes boxes;
    LineSet box_line_set;
    // The inspector's lines, made again when its walk or step changes.
    std::vector<LineSet> inspection_line_sets;
    std::uint64_t lines_of_walk = 0;
    int lines_of_step = -1;
    std::optional<Box3> scene_box;  // the box around every shape, which the marks are sized by
    bool print_walk = false;        // a pick or b: print the next walk's table (unless quiet)
  };

  // Runs fn; an exception escaping it is reported with what was being done, not thrown.
  void guarded(const char* what, const std::function<void()>& fn);
  bool busy() const;  // a render, timing, reload, build or write runs

  // The schedule's wishes carried out, and the jobs' results taken in.
  void advance();  // starts the pass (or its build) the schedule wants now
  void start_pass();
  void fit_render_size();
  RenderSize render_size_for_window() const;
  void take_in_ended_pass();
  void poll_jobs();
  void release_retired();  // the replaced scenes no job reads any more
  void pass_finished(const PassResult& pass);
  void timing_finished(const TimingResult& result);
  void scene_job_finished(PreparedScene prepared);
  void take_in_new_scene(PreparedScene& prepared);
  void keep_or_take_camera();
  void cut_short(const std::string& why);  // the pass `p` waits for will not end

  // What the keys start.
  void act(ViewerAction action, KeyCode key);
  void camera_moved();
  void mode_changed();
  void write_when_ready();
  void write_now();
  void write_finished(const WriteResult& result);
  void reload();
  void start_timing(bool every_structure);  // false: t's rule leaves out a slow linear list
  ImageSize timing_size() const;            // the scene's screen, or --size
  void cancel();
  void quit();
  void watch_scene_files();  // the scene file and the meshes it names, if watching
  void start_orbit(int x, int y);
  void turn_to(int x, int y);
  void orbit_to(int x, int y);

  // The inspector (viewer_inspect.cpp).
  void pick_pixel(ImagePixel pixel);
  void click(int x, int y);
  bool within_click(int x, int y) const;
  void walk_inspected_pixel();  // walks the picked pixel if its walk is due and can be made now
  void clamp_inspect_step();
  void inspector_replaced_scene();
  const std::vector<LineSet>* inspection_to_draw(std::vector<std::string>& lines);
  std::vector<std::string> inspector_waiting_lines() const;

  const LineSet* boxes_to_draw(std::string& line);
  int strip_height() const;  // the window's rows under the picture: the cost view's strip, or none
  void add_overlay(ViewerView& view, const std::string& boxes_line, const std::vector<std::string>& inspect_lines);
  CostView shown_cost_view() const;
  CostColours shown_cost_colours() const;
  const PassResult* current_cost_pass() const;  // the last full pass, if a cost pass of the shown accelerator
  bool accel_counts() const;

  // Behind a pointer so that a reload replaces it without moving it: the accelerators refer to
  // its shapes. Declared before the jobs, which read it, so that it outlives them.
  std::unique_ptr<Scene> scene_;
  std::map<AccelKind, BuiltAccelerator> accelerators_;  // built on first use, by the scene job
  ViewerSettings settings_;
  ViewerHooks hooks_;
  std::string scene_name_;  // the scene's file name
  ViewerState state_;
  Input input_;
  Schedule schedule_;
  Jobs jobs_;
  Results results_;
  Inspector inspector_;
  std::unique_ptr<FileWatch> watch_;  // the scene's files, reloaded when saved; null with --no-watch
  Clock::time_point now_{};           // the last tick's time: when input that came since happened
  int max_texture_side_ = 0;
  bool quit_asked_ = false;
};

}  // namespace raycast
