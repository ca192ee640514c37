// The GLUT window: the only file that includes GLUT. Callbacks only change the session's state
// and ask for a redisplay; a timer polls the background render and timing jobs, uploads the
// rows they finished and keeps the title and overlay up to date.
#include "viewer/glut_window.h"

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

#include "gl/display.h"
#include "gl/glew_init.h"
#include "viewer/camera_turn.h"
#include "viewer/key_table.h"
#include "viewer/overlay_text.h"
#include "viewer/viewer_session.h"

// Last: Xlib's macros (Success, None, Status, ...) must not reach the headers above.
#include <GL/glx.h>
#include <X11/Xlib.h>

namespace raycast {
namespace {

constexpr int kExitNoDisplay = 2;
constexpr int kExitDisplayLost = 1;  // the X server went away under the window
constexpr int kIdlePollMs = 30;      // how often the jobs are polled while nothing runs
constexpr int kBusyPollMs = 2;       // ... and while a render runs: a finished frame reaches the screen at once
constexpr auto kResizeSettle = std::chrono::milliseconds(300);  // quiet time before a resize re-renders
constexpr auto kMoveSettle = std::chrono::milliseconds(200);    // quiet time before a preview is refined
constexpr double kQuitWaitS = 0.5;                              // how long q waits for a reload or build to end

// The session and the GL objects that show it; the session itself holds no GL.
struct Window {
  ViewerSession session;
  std::unique_ptr<Display> display;  // null once quitting (deleted while the context is current)
};

Window* g_window = nullptr;  // the one pointer GLUT's plain-function callbacks need

// An X connection of our own, opened to see whether there is a display at all. It stays open
// until GLUT has its own: an X server that has just lost its last client resets, and drops
// connections made during the reset (Xvfb without -noreset does this), which would turn our
// check into freeglut's "failed to open display".
struct XConnectionCloser {
  void operator()(::Display* x_display) const { XCloseDisplay(x_display); }  // Xlib's Display, not ours
};
using XConnection = std::unique_ptr<::Display, XConnectionCloser>;

// A window destroyed by another client (XDestroyWindow, as `xdotool windowclose` does) is
// reported only as a DestroyNotify event, which freeglut ignores: the process would run on
// with no window. A connection of our own watches for it, polled by the timer.
struct DestroyWatch {
  XConnection connection;
  ::Window window = 0;  // the GLUT window's X id
  bool destroyed = false;
};
DestroyWatch g_destroy_watch;

void watch_for_destroy(::Window window) {
  g_destroy_watch.connection.reset(XOpenDisplay(nullptr));
  if (!g_destroy_watch.connection) return;  // the window works without the watch
  g_destroy_watch.window = window;
  XSelectInput(g_destroy_watch.connection.get(), window, StructureNotifyMask);
  XFlush(g_destroy_watch.connection.get());
}

bool window_destroyed() {
  ::Display* x_display = g_destroy_watch.connection.get();
  while (x_display && XPending(x_display) > 0) {
    XEvent event;
    XNextEvent(x_display, &event);
    if (event.type == DestroyNotify && event.xdestroywindow.window == g_destroy_watch.window)
      g_destroy_watch.destroyed = true;
  }
  return g_destroy_watch.destroyed;
}

// Once the window is gone, freeglut's own clean-up asks the server about it and is told
// BadWindow (or BadDrawable): expected then, and not worth Xlib's default of exiting with 1.
int (*g_default_x_error_handler)(::Display*, XErrorEvent*) = nullptr;
int on_x_error(::Display* x_display, XErrorEvent* error) {
  if (g_destroy_watch.destroyed && (error->error_code == BadWindow || error->error_code == BadDrawable)) return 0;
  return g_default_x_error_handler ? g_default_x_error_handler(x_display, error) : 0;
}

// The X server went away (killed, or the connection dropped): nothing can be drawn any more.
// Xlib calls this once and exits if it returns; a message saying why is better than XIO's.
[[noreturn]] int on_x_connection_lost(::Display*) {
  std::fprintf(stderr, "raycast: lost the connection to the X server (%s); exiting\n",
               std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "no DISPLAY");
  std::fflush(nullptr);
  // The render threads may still run: no destructor may pull the scene from under them.
  std::_Exit(kExitDisplayLost);
}

void quit(ViewerSession& v) {
  v.quitting = true;
  v.job.cancel();
  v.timing.request_cancel();  // run_window joins it once the main loop returns
  g_window->display.reset();  // while the context is still current
  glutLeaveMainLoop();
}

// A key or a drag asked for a render: start it now rather than at the next poll, unless the
// window is still being resized (that render waits for the size to settle).
void start_render_now(ViewerSession& v) {
  if (v.render_wanted && !v.resize_pending) start_render(v);
}

// ---- GLUT callbacks ----

void on_display() {
  ViewerSession& v = g_window->session;
  Display* display = g_window->display.get();
  if (!display || v.window_too_big) return;  // Mesa would crash drawing into it: wait for the reshape
  if (v.image_stale) {
    const ByteImage image = v.job.snapshot(v.state.mode, v.settings.depth_range, shown_cost_view(v));
    if (image.width > 0) {  // nothing to show before the first pass has started
      display->set_image(image.width, image.height, image.values);
      v.image_stale = false;
    }
  }
  std::string boxes_line;
  const LineSet* boxes = boxes_to_draw(v, boxes_line);
  std::vector<std::string> lines;
  if (v.state.overlay) {
    const std::optional<RenderStats> shown = shown_render_stats(v);
    lines = overlay_lines(v.scene_name, v.state, shown ? shown->render_ms : 0, shown ? rays_per_second(*shown) : 0,
                          status_text(v));
    if (const std::string notice = warnings_notice(v); !notice.empty()) lines.insert(lines.begin() + 1, notice);
    for (const std::string* note : {&v.render_size_note, &v.window_size_note})
      if (!note->empty()) lines.insert(lines.begin() + 1, *note);
    for (const std::string& line : cost_lines(v)) lines.push_back(line);
    if (!boxes_line.empty()) lines.push_back(boxes_line);
    if (v.state.help)
      for (const std::string& line : key_help_lines()) lines.push_back(line);
  }
  // The colour bar is made only when shown: on_display runs every 2 ms while a render runs.
  std::optional<ScaleBar> bar;
  if (v.state.overlay && v.state.mode == ImageMode::kCost) bar = cost_scale_bar(shown_cost_view(v));
  display->draw(v.window_width, v.window_height, lines, bar ? &*bar : nullptr, boxes);
  glutSwapBuffers();
}

void on_reshape(int width, int height) {
  ViewerSession& v = g_window->session;
  if (const std::optional<ImageSize> shrunk = window_resized(v, width, height, Clock::now()))
    glutReshapeWindow(shrunk->width, shrunk->height);
  glutPostRedisplay();
}

void on_key(unsigned char key, int, int) {
  ViewerSession& v = g_window->session;
  if (v.quitting) return;
  if (v.warnings_to_show > 0) {  // the first key after a load acknowledges its warnings
    v.warnings_to_show = 0;
    glutPostRedisplay();
  }
  switch (handle_key(v.state, key, busy(v))) {
    case ViewerAction::kNone: return;
    case ViewerAction::kRedraw:
      if (std::tolower(key) == 'h')
        for (const std::string& line : key_help_lines()) std::printf("  %s\n", line.c_str());
      mode_changed(v);
      start_render_now(v);
      v.image_stale = true;
      break;
    case ViewerAction::kRender:
      v.print_next_time = true;
      request_render(v, 1);
      start_render_now(v);
      break;
    case ViewerAction::kMoveRender:
      camera_moved(v);
      start_render_now(v);
      break;
    case ViewerAction::kTime: start_timing(v); break;
    case ViewerAction::kWrite: write_images_when_ready(v); break;
    case ViewerAction::kReload: reload(v); break;
    case ViewerAction::kPrintCamera: std::fputs(view_text(v).c_str(), stdout); break;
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
  ViewerSession& v = g_window->session;
  if (v.quitting) return;
  if (button == GLUT_RIGHT_BUTTON) {
    if (button_state == GLUT_DOWN && !v.dragging)
      start_orbit(v, x, y);
    else
      v.orbiting = false;
    v.last_move = Clock::now();
    return;
  }
  if (button != GLUT_LEFT_BUTTON || v.orbiting) return;
  v.dragging = button_state == GLUT_DOWN;
  v.drag_x = x;
  v.drag_y = y;
  v.last_move = Clock::now();
}

// freeglut reports each notch of the wheel as one call, direction +1 for away from the user.
void on_wheel(int, int direction, int x, int y) {
  ViewerSession& v = g_window->session;
  if (v.quitting) return;
  wheel(v, x, y, direction);
  start_render_now(v);
}

void on_motion(int x, int y) {
  ViewerSession& v = g_window->session;
  if (v.quitting) return;
  if (v.orbiting) {
    orbit_to(v, x, y);
    start_render_now(v);
    return;
  }
  if (!v.dragging) return;
  // Dragging right turns the view right (a negative yaw about z); dragging up looks up.
  v.state.camera.orientation =
      turned_orientation(v.state.camera.orientation, -(x - v.drag_x) * kTurnPerPixel, -(y - v.drag_y) * kTurnPerPixel);
  v.drag_x = x;
  v.drag_y = y;
  camera_moved(v);
  start_render_now(v);
}

void on_timer(int) {
  ViewerSession& v = g_window->session;
  if (v.quitting) return;
  if (window_destroyed()) {
    std::printf("the window was destroyed: quitting\n");
    quit(v);
    return;
  }
  const Clock::time_point now = Clock::now();
  if (v.resize_pending && now - v.last_resize >= kResizeSettle) {
    v.resize_pending = false;
    request_render(v, 1);
  }
  if (v.refine_pending && !v.dragging && !v.orbiting && now - v.last_move >= kMoveSettle) {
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
  if (std::optional<PreparedScene> prepared = v.scene_job.take_finished()) {
    scene_job_finished(v, std::move(*prepared));
    if (v.render_wanted) start_render(v);
    redraw = true;
  }
  const std::string title = title_text(v);
  if (title != v.title) {
    glutSetWindowTitle(title.c_str());
    v.title = title;
  }
  if (redraw) glutPostRedisplay();
  const bool active = busy(v) || v.render_wanted || v.refine_pending || v.resize_pending;
  glutTimerFunc(active ? kBusyPollMs : kIdlePollMs, on_timer, 0);
}

// The window manager's close button (WM_DELETE_WINDOW): freeglut calls this, then returns from
// its main loop (GLUT_ACTION_GLUTMAINLOOP_RETURNS), and run_window ends as after q.
void on_close() {
  ViewerSession& v = g_window->session;
  v.quitting = true;
  v.job.cancel();
  v.timing.request_cancel();
  g_window->display.reset();
}

}  // namespace

int run_window(Scene scene, const ViewerSettings& settings, const std::string& executable_path, int argc,
               char* argv[]) {
  XConnection x_check(XOpenDisplay(nullptr));
  if (!x_check) {
    std::fprintf(stderr,
                 "raycast: no display (DISPLAY is not set or cannot be opened); to write the images without a "
                 "window, run: raycast SCENE --write DIR (or --headless)\n");
    return kExitNoDisplay;
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // render times reach a pipe as they happen

  Window window{ViewerSession(std::move(scene), settings), nullptr};
  ViewerSession& v = window.session;
  g_window = &window;

  // Window and context: OpenGL 3.3 core, entry points through GLEW.
  glutInit(&argc, argv);
  glutInitContextVersion(3, 3);
  glutInitContextProfile(GLUT_CORE_PROFILE);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
  glutInitWindowSize(v.window_width, v.window_height);
  glutCreateWindow("raycast");
  x_check.reset();
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  // However the window goes away, the process ends: closed (on_close), destroyed (the watch),
  // or its X server gone (the IO error handler).
  XSetIOErrorHandler(on_x_connection_lost);
  g_default_x_error_handler = XSetErrorHandler(on_x_error);
  watch_for_destroy(glXGetCurrentDrawable());
  try {
    init_glew("window");
    window.display = std::make_unique<Display>(find_shader_dir(executable_path));
    GLint max_texture_side = 0;  // a larger render could not be shown, and llvmpipe crashed trying
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture_side);
    v.max_texture_side = max_texture_side;
  } catch (const std::runtime_error& error) {  // GlError or DisplayError
    std::fprintf(stderr, "raycast: %s\n", error.what());
    g_window = nullptr;
    return 1;
  }

  // Callbacks.
  glutDisplayFunc(on_display);
  glutReshapeFunc(on_reshape);
  glutKeyboardFunc(on_key);
  glutMouseFunc(on_mouse);
  glutMotionFunc(on_motion);
  glutMouseWheelFunc(on_wheel);
  glutCloseFunc(on_close);
  glutTimerFunc(kIdlePollMs, on_timer, 0);

  // Loop: the first render starts on the first tick.
  request_render(v, 1);
  glutMainLoop();

  // Clean-up: the jobs stop before the scene they read goes away. The renderer looks at its
  // cancel flag after every packet of pixels, so even a linear-list pass stops within
  // milliseconds. A reload or a build cannot be stopped half-way (a file being read, a tree
  // being built): its result would be thrown away, so raycast does not wait for it long.
  v.job.cancel();
  v.timing.cancel();
  if (!v.scene_job.wait_for(kQuitWaitS)) {
    std::fprintf(stderr, "raycast: quitting while %s; not waiting for it\n",
                 v.scene_job.reloading() ? "the scene is read again" : "an accelerator is built");
    std::fflush(nullptr);
    std::_Exit(0);  // the job's thread still runs: no destructor may pull the scene from under it
  }
  g_window = nullptr;
  g_destroy_watch.connection.reset();
  return 0;
}

}  // namespace raycast
