// The GLUT window: the only file that includes GLUT. Callbacks only change the Viewer's state
// and ask for a redisplay; a timer polls the background render and timing jobs, uploads the
// rows they finished and keeps the title and overlay up to date.
#include "app/viewer.h"

// GLEW must come before every other GL header, and clang-format must not sort it after them.
#include <GL/glew.h>

#include <GL/freeglut.h>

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
#include "app/viewer_session.h"
#include "app/viewer_state.h"
#include "core/atomic_file.h"
#include "render/frame_files.h"
#include "scene/scene_file.h"

// Last: Xlib's macros (Success, None, Status, ...) must not reach the headers above.
#include <X11/Xlib.h>

namespace raycast {
namespace {

constexpr int kExitNoDisplay = 2;
constexpr int kTimerMs = 30;                                    // how often the jobs are polled
constexpr auto kResizeSettle = std::chrono::milliseconds(300);  // quiet time before a resize re-renders
constexpr auto kMoveSettle = std::chrono::milliseconds(200);    // quiet time before a preview is refined
constexpr int kPreviewStep = 4;          // a moving camera traces every 4th pixel of every 4th row
constexpr double kTurnPerPixel = 0.004;  // radians of view turn per pixel of mouse drag

Viewer* g_viewer = nullptr;  // the one pointer GLUT's plain-function callbacks need

void quit(Viewer& v) {
  v.quitting = true;
  v.job.cancel();
  v.timing.request_cancel();  // run_viewer joins it once the main loop returns
  v.display.reset();          // while the context is still current
  glutLeaveMainLoop();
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
