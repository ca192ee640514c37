#include "window/x_window_watch.h"

#include <GL/glx.h>
#include <X11/Xlib.h>

#include <cstdio>
#include <cstdlib>

namespace raycast {
namespace {

constexpr int kExitDisplayLost = 1;  // the X server went away under the window

struct DestroyWatch {
  ::Display* connection = nullptr;
  ::Window window = 0;  // the GLUT window's X id
  bool destroyed = false;
};
DestroyWatch g_watch;

int (*g_default_x_error_handler)(::Display*, XErrorEvent*) = nullptr;

int on_x_error(::Display* x_display, XErrorEvent* error) {
  if (g_watch.destroyed && (error->error_code == BadWindow || error->error_code == BadDrawable)) return 0;
  return g_default_x_error_handler ? g_default_x_error_handler(x_display, error) : 0;
}

// Xlib calls this once and exits if it returns; a message saying why is better than XIO's.
[[noreturn]] int on_x_connection_lost(::Display*) {
  std::fprintf(stderr, "raycast: lost the connection to the X server (%s); exiting\n",
               std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "no DISPLAY");
  std::fflush(nullptr);
  // The render threads may still run: no destructor may pull the scene from under them.
  std::_Exit(kExitDisplayLost);
}

}  // namespace

XDisplayCheck::XDisplayCheck() : connection_(XOpenDisplay(nullptr)) {}
XDisplayCheck::~XDisplayCheck() { release(); }

void XDisplayCheck::release() {
  if (connection_) XCloseDisplay(static_cast<::Display*>(connection_));
  connection_ = nullptr;
}

void watch_current_window() {
  XSetIOErrorHandler(on_x_connection_lost);
  g_default_x_error_handler = XSetErrorHandler(on_x_error);
  g_watch.connection = XOpenDisplay(nullptr);
  if (!g_watch.connection) return;  // the window works without the watch
  g_watch.window = glXGetCurrentDrawable();
  XSelectInput(g_watch.connection, g_watch.window, StructureNotifyMask);
  XFlush(g_watch.connection);
}

bool window_destroyed() {
  while (g_watch.connection && XPending(g_watch.connection) > 0) {
    XEvent event;
    XNextEvent(g_watch.connection, &event);
    if (event.type == DestroyNotify && event.xdestroywindow.window == g_watch.window) g_watch.destroyed = true;
  }
  return g_watch.destroyed;
}

void stop_watching_window() {
  if (g_watch.connection) XCloseDisplay(g_watch.connection);
  g_watch.connection = nullptr;
}

}  // namespace raycast
