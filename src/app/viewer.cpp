// The GLUT window: the only file that includes GLUT. Callbacks only change the Viewer's state
// and ask for a redisplay; a timer polls the background render and timing jobs, uploads the
// rows they finished and keeps the title and overlay up to date.
#include "app/viewer.h"

#include <GL/freeglut.h>
#include <GL/glew.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>
#include <utility>

#include "app/batch.h"
#include "app/camera_turn.h"
#include "app/display.h"
#include "app/overlay_text.h"
#include "app/render_job.h"
#include "app/viewer_state.h"
#include "core/atomic_file.h"
#include "render/frame_files.h"
#include "scene/scene_file.h"

// Last: Xlib's macros (Success, None, Status, ...) must not reach the headers above.
#include <X11/Xlib.h>

namespace raycast {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kExitNoDisplay = 2;
constexpr int kTimerMs = 30;                                    // how often the jobs are polled
constexpr auto kResizeSettle = std::chrono::milliseconds(300);  // quiet time before a resize re-renders
constexpr auto kMoveSettle = std::chrono::milliseconds(200);    // quiet time before a preview is refined
constexpr int kPreviewStep = 4;          // a moving camera traces every 4th pixel of every 4th row
constexpr double kTurnPerPixel = 0.004;  // radians of view turn per pixel of mouse drag
constexpr int kTimingPasses = 5;         // as --time's default

struct Viewer {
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

Viewer* g_viewer = nullptr;  // the one pointer GLUT's plain-function callbacks need

// ---- helpers (no GLUT) ----

bool busy(const Viewer& v) { return v.job.running() || v.timing.running(); }

const Accelerator& accelerator(Viewer& v, AccelKind kind) {
  const int i = int(kind);
  if (!v.accelerators[i]) {
    const auto start = Clock::now();
    v.accelerators[i] = make_accelerator(kind, v.scene.shapes);
    v.build_ms[i] = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  }
  return *v.accelerators[i];
}

double rays_per_s(const RenderStats& stats) {
  return stats.render_ms > 0 ? double(stats.rays) / (stats.render_ms / 1000.0) : 0.0;
}

void request_render(Viewer& v, int step) {
  v.render_wanted = true;
  v.wanted_step = step;
}

void start_render(Viewer& v) {
  if (v.timing.running()) {
    v.timing.request_cancel();
    std::printf("timing cancelled: a new render started\n");
    v.resume_after_timing = false;
  }
  v.render_wanted = false;
  v.render_width = v.window_width;
  v.render_height = v.window_height;
  v.pass_step = v.wanted_step;
  v.frame_complete = false;
  v.job.start(v.scene, v.state.camera, accelerator(v, v.state.accel), v.render_width, v.render_height, v.pass_step);
}

void write_images_now(Viewer& v) {
  const std::string dir = v.options.write_dir.value_or("out");
  const PassResult& pass = *v.last_full;
  try {
    const std::vector<std::string> paths =
        write_frame_files(dir, v.job.frame(), v.options.depth_range,
                          render_json(v.scene, v.state.accel, pass.width, pass.height, pass.stats.threads,
                                      v.build_ms[int(v.state.accel)], pass.stats.render_ms, pass.stats.rays));
    std::printf("p: wrote %zu files (%dx%d, %s) into %s\n", paths.size(), pass.width, pass.height,
                accel_name(v.state.accel).c_str(), std::filesystem::absolute(dir).string().c_str());
    v.message = "wrote " + dir + "/";
  } catch (const FileError& error) {
    std::fprintf(stderr, "raycast: %s\n", error.what());
    v.message = "write failed (see terminal)";
  }
}

void write_images_when_ready(Viewer& v) {
  if (v.frame_complete && !v.render_wanted && !v.refine_pending && v.last_full) return write_images_now(v);
  v.write_pending = true;
  if (!v.job.running() && !v.render_wanted) request_render(v, 1);
  std::printf("p: the render is not finished; writing when it is\n");
}

void reload(Viewer& v) {
  std::vector<std::string> warnings;
  try {
    Scene fresh = load_scene(v.scene.path, warnings);
    for (const std::string& warning : warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    v.job.cancel();  // the job and the accelerators point into the old scene
    v.timing.cancel();
    v.accelerators[0].reset();
    v.accelerators[1].reset();
    v.scene = std::move(fresh);
    v.state.camera = v.scene.camera;
    v.message = "reloaded";
    std::printf("r: reloaded %s (%zu shapes)\n", v.scene.path.c_str(), v.scene.shapes.size());
    request_render(v, 1);
  } catch (const SceneError& error) {
    for (const std::string& warning : warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    std::fprintf(stderr, "raycast: reload failed, keeping the old scene: %s\n", error.what());
    v.message = "reload failed (see terminal)";
  }
}

void start_timing(Viewer& v) {
  if (v.job.running()) {
    v.job.cancel();
    v.resume_after_timing = true;
  }
  const int threads = v.options.threads > 0 ? v.options.threads : 1;  // as --time: single-threaded
  std::printf("t: timing linear vs kdbvh, %d passes each, %dx%d, %d thread%s...\n", kTimingPasses, v.render_width,
              v.render_height, threads, threads == 1 ? "" : "s");
  v.timing.start(v.scene, v.render_width, v.render_height, kTimingPasses, threads);
}

void quit(Viewer& v) {
  v.quitting = true;
  v.job.cancel();
  v.timing.request_cancel();  // run_viewer waits for it, briefly
  v.display.reset();          // while the context is still current
  glutLeaveMainLoop();
}

// A finished pass: remember it, print its time, and write images that `p` asked for.
void pass_finished(Viewer& v, const PassResult& pass) {
  if (pass.stats.cancelled) {
    v.message = "render cancelled";
    return;
  }
  if (pass.preview_step != 1) return;
  v.last_full = pass;
  v.frame_complete = true;
  v.message.clear();
  if (!v.options.quiet || v.print_next_time)
    std::printf("%s%s: %dx%d in %.1f ms on %d thread%s (%.3g Mrays/s)\n", v.print_next_time ? "b: " : "",
                accel_name(v.state.accel).c_str(), pass.width, pass.height, pass.stats.render_ms, pass.stats.threads,
                pass.stats.threads == 1 ? "" : "s", rays_per_s(pass.stats) / 1e6);
  v.print_next_time = false;
  if (v.write_pending) {
    v.write_pending = false;
    write_images_now(v);
  }
}

void timing_finished(Viewer& v, const TimingResult& result) {
  if (result.cancelled) {
    v.message = "timing cancelled";
  } else {
    std::fputs(timing_table(result).c_str(), stdout);
    char line[160];
    std::snprintf(line, sizeof line, "timing: linear %.1f ms, kdbvh %.1f ms, speedup %.1fx", result.linear_avg_ms(),
                  result.kdbvh_avg_ms(), result.speedup());
    v.message = line;
  }
  if (v.resume_after_timing) request_render(v, 1);
  v.resume_after_timing = false;
}

std::string status_text(const Viewer& v) {
  char text[160];
  if (v.timing.running()) {
    std::snprintf(text, sizeof text, "timing %.0f%% (%s), Esc cancels", 100 * v.timing.fraction(),
                  v.timing.stage().c_str());
    return text;
  }
  if (v.job.running()) {
    const int total = std::max(1, v.job.rows_total());
    std::snprintf(text, sizeof text, "%s %d%%", v.pass_step == 1 ? "rendering" : "preview",
                  100 * v.job.rows_done() / total);
    return text;
  }
  return v.message;
}

std::string title_text(const Viewer& v) {
  std::string title = "raycast \xe2\x80\x94 " + v.scene_name + " \xe2\x80\x94 " + image_mode_name(v.state.mode) +
                      " \xe2\x80\x94 " + accel_name(v.state.accel) + " \xe2\x80\x94 ";
  char tail[64];
  if (v.job.running() || v.render_wanted || !v.last_full)
    std::snprintf(tail, sizeof tail, "rendering %d%%", 100 * v.job.rows_done() / std::max(1, v.job.rows_total()));
  else
    std::snprintf(tail, sizeof tail, "%.0f ms", v.last_full->stats.render_ms);
  return title + tail;
}

// ---- GLUT callbacks ----

void on_display() {
  Viewer& v = *g_viewer;
  if (!v.display) return;
  if (v.image_stale) {
    const RgbImage image = v.job.snapshot(v.state.mode, v.options.depth_range);
    if (image.width > 0) {  // nothing to show before the first pass has started
      v.display->set_image(image.width, image.height, image.rgb);
      v.image_stale = false;
    }
  }
  std::vector<std::string> lines;
  if (v.state.overlay) {
    const double ms = v.last_full ? v.last_full->stats.render_ms : 0;
    lines = overlay_lines(v.scene_name, v.state, ms, v.last_full ? rays_per_s(v.last_full->stats) : 0, status_text(v));
    if (v.state.help)
      for (const std::string& line : key_help_lines()) lines.push_back(line);
  }
  v.display->draw(v.window_width, v.window_height, lines);
  glutSwapBuffers();
}

void on_reshape(int width, int height) {
  Viewer& v = *g_viewer;
  v.window_width = std::max(1, width);
  v.window_height = std::max(1, height);
  v.resize_pending = v.window_width != v.render_width || v.window_height != v.render_height;
  v.last_resize = Clock::now();
  glutPostRedisplay();
}

void on_key(unsigned char key, int, int) {
  Viewer& v = *g_viewer;
  if (v.quitting) return;
  switch (handle_key(v.state, key, busy(v))) {
    case ViewerAction::kNone: return;
    case ViewerAction::kRedraw:
      if (std::tolower(key) == 'h')
        for (const std::string& line : key_help_lines()) std::printf("  %s\n", line.c_str());
      v.image_stale = true;
      break;
    case ViewerAction::kRender:
      v.print_next_time = true;
      request_render(v, 1);
      break;
    case ViewerAction::kMoveRender:
      request_render(v, kPreviewStep);
      v.refine_pending = true;
      v.last_move = Clock::now();
      break;
    case ViewerAction::kTime: start_timing(v); break;
    case ViewerAction::kWrite: write_images_when_ready(v); break;
    case ViewerAction::kReload: reload(v); break;
    case ViewerAction::kCancel:
      v.job.cancel();
      v.timing.request_cancel();
      v.render_wanted = v.refine_pending = v.write_pending = v.resume_after_timing = false;
      std::printf("Esc: cancelled\n");
      break;
    case ViewerAction::kQuit: quit(v); return;
  }
  glutPostRedisplay();
}

void on_mouse(int button, int button_state, int x, int y) {
  Viewer& v = *g_viewer;
  if (button != GLUT_LEFT_BUTTON) return;
  v.dragging = button_state == GLUT_DOWN;
  v.drag_x = x;
  v.drag_y = y;
  v.last_move = Clock::now();
}

void on_motion(int x, int y) {
  Viewer& v = *g_viewer;
  if (!v.dragging || v.quitting) return;
  // Dragging right turns the view right (a negative yaw about z); dragging up looks up.
  v.state.camera.orientation =
      turned_orientation(v.state.camera.orientation, -(x - v.drag_x) * kTurnPerPixel, -(y - v.drag_y) * kTurnPerPixel);
  v.drag_x = x;
  v.drag_y = y;
  request_render(v, kPreviewStep);
  v.refine_pending = true;
  v.last_move = Clock::now();
}

void on_timer(int) {
  Viewer& v = *g_viewer;
  if (v.quitting) return;
  const Clock::time_point now = Clock::now();
  if (v.resize_pending && now - v.last_resize >= kResizeSettle) {
    v.resize_pending = false;
    request_render(v, 1);
  }
  if (v.refine_pending && !v.dragging && now - v.last_move >= kMoveSettle) {
    v.refine_pending = false;
    request_render(v, 1);
  }
  if (v.render_wanted) start_render(v);

  bool redraw = busy(v);  // progress in the overlay
  if (v.job.take_dirty()) v.image_stale = redraw = true;
  if (const std::optional<PassResult> pass = v.job.take_finished()) {
    pass_finished(v, *pass);
    redraw = true;
  }
  if (const std::optional<TimingResult> result = v.timing.take_finished()) {
    timing_finished(v, *result);
    redraw = true;
  }
  const std::string title = title_text(v);
  if (title != v.title) {
    glutSetWindowTitle(title.c_str());
    v.title = title;
  }
  if (redraw) glutPostRedisplay();
  glutTimerFunc(kTimerMs, on_timer, 0);
}

void on_close() {
  Viewer& v = *g_viewer;
  v.quitting = true;
  v.job.cancel();
  v.timing.request_cancel();
  v.display.reset();
}

// An X connection of our own, opened to see whether there is a display at all. It stays open
// until GLUT has its own: an X server that has just lost its last client resets, and drops
// connections made during the reset (Xvfb without -noreset does this), which would turn our
// check into freeglut's "failed to open display".
struct XConnectionCloser {
  void operator()(::Display* x_display) const { XCloseDisplay(x_display); }  // Xlib's Display, not ours
};
using XConnection = std::unique_ptr<::Display, XConnectionCloser>;

}  // namespace

int run_viewer(Scene scene, const Options& options, const std::string& executable_path, int argc, char* argv[]) {
  XConnection x_check(XOpenDisplay(nullptr));
  if (!x_check) {
    std::fprintf(stderr,
                 "raycast: no display (DISPLAY is not set or cannot be opened); to write the images without a "
                 "window, run: raycast SCENE --write DIR (or --headless)\n");
    return kExitNoDisplay;
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // render times reach a pipe as they happen

  Viewer v(options.threads);
  v.options = options;
  v.scene = std::move(scene);
  v.scene_name = std::filesystem::path(v.scene.path).filename().string();
  v.state.accel = options.accel;
  v.state.camera = v.scene.camera;
  v.window_width = v.render_width = options.width.value_or(v.scene.width);
  v.window_height = v.render_height = options.height.value_or(v.scene.height);
  g_viewer = &v;

  // Window and context: OpenGL 3.3 core, entry points through GLEW.
  glutInit(&argc, argv);
  glutInitContextVersion(3, 3);
  glutInitContextProfile(GLUT_CORE_PROFILE);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
  glutInitWindowSize(v.window_width, v.window_height);
  glutCreateWindow("raycast");
  x_check.reset();
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  glewExperimental = GL_TRUE;
  if (const GLenum error = glewInit(); error != GLEW_OK) {
    std::fprintf(stderr, "raycast: glewInit failed: %s\n", reinterpret_cast<const char*>(glewGetErrorString(error)));
    return 1;
  }
  glGetError();  // glewInit's core-profile probe leaves GL_INVALID_ENUM behind
  try {
    v.display = std::make_unique<Display>(find_shader_dir(executable_path));
  } catch (const DisplayError& error) {
    std::fprintf(stderr, "raycast: %s\n", error.what());
    return 1;
  }

  // Callbacks.
  glutDisplayFunc(on_display);
  glutReshapeFunc(on_reshape);
  glutKeyboardFunc(on_key);
  glutMouseFunc(on_mouse);
  glutMotionFunc(on_motion);
  glutCloseFunc(on_close);
  glutTimerFunc(kTimerMs, on_timer, 0);

  // Loop: the first render starts on the first tick.
  request_render(v, 1);
  glutMainLoop();

  // Clean-up: the jobs stop before the scene they read goes away. The renderer looks at its
  // cancel flag after every pixel, so even a linear-list pass stops within milliseconds.
  v.job.cancel();
  v.timing.cancel();
  g_viewer = nullptr;
  return 0;
}

}  // namespace raycast
