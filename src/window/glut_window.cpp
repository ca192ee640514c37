// The GLUT window: the only file that includes GLUT. Each callback only translates its event
// into a call on the Viewer, the controller that owns the window's behaviour, and asks for a
// redisplay; the display callback draws the viewer's view(); a timer ticks the viewer's clock.
#include "window/glut_window.h"

// GLEW must come before every other GL header, and clang-format must not sort it after them.
#include <GL/glew.h>

#include <GL/freeglut.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <utility>

#include "gl/glew_init.h"
#include "viewer/viewer.h"
#include "viewer/window_scale.h"
#include "window/view_painter.h"
#include "window/x_window_watch.h"

namespace raycast {
namespace {

constexpr int kExitNoDisplay = 2;
constexpr double kQuitWaitS = 0.5;  // how long quitting waits for a reload, a build or a write to end

// The controller and the GL objects that draw it; the controller itself holds no GL.
struct Window {
  Viewer viewer;
  std::unique_ptr<ViewPainter> painter;  // null once quitting (deleted while the context is current)
  std::string title;                     // what the title bar shows
};

Window* g_window = nullptr;  // the one pointer GLUT's plain-function callbacks need

// Null once the window is gone or quitting: freeglut's own clean-up at exit may still call back.
Viewer* live_viewer() { return g_window && !g_window->viewer.quitting() ? &g_window->viewer : nullptr; }

// After every event: a viewer that decided to quit leaves the main loop.
void after_event() {
  if (!g_window) return;
  if (g_window->viewer.quitting()) {
    g_window->painter.reset();  // while the context is still current
    glutLeaveMainLoop();
    return;
  }
  glutPostRedisplay();
}

// ---- GLUT callbacks ----

void on_display() {
  if (!live_viewer() || !g_window->painter) return;
  try {
    const ViewerView view = g_window->viewer.view();
    // The cost view's strip under the picture grows the window by its height, and leaving it
    // shrinks the window back: the picture keeps its size and nothing is drawn over it.
    if (view.drawable && (view.width != glutGet(GLUT_WINDOW_WIDTH) || view.height != glutGet(GLUT_WINDOW_HEIGHT)))
      glutReshapeWindow(view.width, view.height);
    g_window->painter->paint(view);
    glutSwapBuffers();
  } catch (const std::exception& error) {  // a GL error: the next frame may draw again
    std::fprintf(stderr, "raycast: internal error while drawing the window: %s\n", error.what());
  }
}

void on_reshape(int width, int height) {
  if (Viewer* viewer = live_viewer())
    if (const std::optional<ImageSize> shrunk = viewer->resize(width, height))
      glutReshapeWindow(shrunk->width, shrunk->height);
  after_event();
}

void on_key(unsigned char key, int, int) {
  if (Viewer* viewer = live_viewer()) viewer->key(key);
  after_event();
}

// The keys GLUT reports apart from characters; those the key table binds reach the viewer.
void on_special_key(int key, int, int) {
  const KeyCode code = key == GLUT_KEY_HOME ? kKeyHome : key == GLUT_KEY_END ? kKeyEnd : 0;
  if (Viewer* viewer = live_viewer(); viewer && code != 0) viewer->key(code);
  after_event();
}

void on_mouse(int button, int state, int x, int y) {
  const MouseButton which = button == GLUT_LEFT_BUTTON    ? MouseButton::kLeft
                            : button == GLUT_RIGHT_BUTTON ? MouseButton::kRight
                                                          : MouseButton::kOther;
  if (Viewer* viewer = live_viewer()) viewer->button(which, state == GLUT_DOWN, x, y);
  after_event();
}

void on_motion(int x, int y) {
  if (Viewer* viewer = live_viewer()) viewer->motion(x, y);
  after_event();
}

// freeglut reports each notch of the wheel as one call, direction +1 for away from the user.
void on_wheel(int, int direction, int x, int y) {
  if (Viewer* viewer = live_viewer()) viewer->wheel(direction, x, y);
  after_event();
}

void on_timer(int) {
  Viewer* viewer = live_viewer();
  if (!viewer) return;
  if (window_destroyed()) {
    viewer->close("the window was destroyed");
    return after_event();
  }
  viewer->tick(Clock::now());
  if (const std::string title = viewer->title(); title != g_window->title) {
    glutSetWindowTitle(title.c_str());
    g_window->title = title;
  }
  if (viewer->take_redraw()) glutPostRedisplay();
  glutTimerFunc(viewer->poll_ms(), on_timer, 0);
}

// The window manager's close button (WM_DELETE_WINDOW): freeglut calls this, then returns from
// its main loop (GLUT_ACTION_GLUTMAINLOOP_RETURNS), and run_window ends as after q.
void on_close() {
  if (!g_window) return;
  g_window->viewer.close("the window was closed");
  g_window->painter.reset();
}

// g_window points at the window only while run_window's frame holds it, however it is left.
struct WindowRegistration {
  explicit WindowRegistration(Window& window) { g_window = &window; }
  ~WindowRegistration() { g_window = nullptr; }
};

}  // namespace

int run_window(Scene scene, const ViewerSettings& settings, const std::string& executable_path, int argc,
               char* argv[]) {
  XDisplayCheck x_check;
  if (!x_check.found()) {
    std::fprintf(stderr,
                 "raycast: no display (DISPLAY is not set or cannot be opened); to write the images without a "
                 "window, run: raycast SCENE --write DIR (or --headless)\n");
    return kExitNoDisplay;
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // render times reach a pipe as they happen

  // Window and context: OpenGL 3.3 core, entry points through GLEW; the scale for this screen.
  glutInit(&argc, argv);
  ViewerSettings scaled = settings;
  if (scaled.scale <= 0)
    scaled.scale = window_scale(ImageSize{settings.width, settings.height},
                                ImageSize{glutGet(GLUT_SCREEN_WIDTH), glutGet(GLUT_SCREEN_HEIGHT)});
  Window window{Viewer(std::move(scene), scaled), nullptr, ""};
  const WindowRegistration registration(window);
  Viewer& viewer = window.viewer;
  glutInitContextVersion(3, 3);
  glutInitContextProfile(GLUT_CORE_PROFILE);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
  glutInitWindowSize(viewer.window_size().width, viewer.window_size().height);
  glutCreateWindow("raycast");
  x_check.release();
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  // However the window goes away, the process ends: closed (on_close), destroyed (the watch),
  // or its X server gone.
  watch_current_window();
  try {
    init_glew("window");
    window.painter = std::make_unique<ViewPainter>(find_shader_dir(executable_path));
    GLint max_texture_side = 0;  // a larger render could not be shown, and llvmpipe crashed trying
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture_side);
    viewer.set_max_texture_side(max_texture_side);
  } catch (const std::runtime_error& error) {  // GlError or DisplayError
    std::fprintf(stderr, "raycast: %s\n", error.what());
    return 1;
  }

  // Callbacks.
  glutDisplayFunc(on_display);
  glutReshapeFunc(on_reshape);
  glutKeyboardFunc(on_key);
  glutSpecialFunc(on_special_key);
  glutMouseFunc(on_mouse);
  glutMotionFunc(on_motion);
  glutMouseWheelFunc(on_wheel);
  glutCloseFunc(on_close);
  glutTimerFunc(kIdlePollMs, on_timer, 0);

  // Loop: the first pass starts on the first tick.
  glutMainLoop();

  // Clean-up: the jobs stop before the scene they read goes away. A reload, a build or a write
  // cannot be stopped half-way; raycast does not wait for one long.
  if (!viewer.stop(kQuitWaitS)) {
    std::fprintf(stderr, "raycast: quitting while %s; not waiting for it\n", viewer.unfinished_work().c_str());
    std::fflush(nullptr);
    std::_Exit(0);  // the job's thread still runs: no destructor may pull the scene from under it
  }
  stop_watching_window();
  return 0;
}

}  // namespace raycast
