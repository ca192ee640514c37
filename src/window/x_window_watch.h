// What GLUT does not tell about the X side of the window: whether there is a display at all,
// that another client destroyed the window, and that the X server went away. Xlib's headers
// stay in the .cpp: their macros (Success, None, Status) would break the headers after them.
#pragma once

#include <memory>

namespace raycast {

// An X connection of our own, opened to see whether there is a display at all. Kept open
// until GLUT has its own: an X server that has just lost its last client resets, and drops
// connections made during the reset (Xvfb without -noreset does this), which would turn the
// check into freeglut's "failed to open display".
class XDisplayCheck {
 public:
  XDisplayCheck();
  ~XDisplayCheck();
  XDisplayCheck(const XDisplayCheck&) = delete;
  XDisplayCheck& operator=(const XDisplayCheck&) = delete;
  bool found() const { return connection_ != nullptr; }
  void release();  // GLUT has its own connection now

 private:
  void* connection_ = nullptr;  // Xlib's Display*
};

// Watches the window of the current GLX context: a window destroyed by another client
// (XDestroyWindow, as `xdotool windowclose` does) is reported only as a DestroyNotify event,
// which freeglut ignores, and the process would run on with no window. Also installs Xlib's
// error handlers: the BadWindow errors freeglut's clean-up gets for a destroyed window are
// expected, and a lost X server ends the process with a message saying why (exit status 1).
void watch_current_window();
bool window_destroyed();  // polls the watch; true once the window is gone
void stop_watching_window();

}  // namespace raycast
