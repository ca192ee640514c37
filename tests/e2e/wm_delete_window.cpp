// What a window manager's close button sends: a WM_DELETE_WINDOW message to the window whose X
// id is the argument (xdotool has no command for it). For window_test.sh.
// Usage: raycast_wm_delete_window WINDOW_ID (DISPLAY names the server). Exits 0 once sent.
#include <X11/Xlib.h>

#include <cstdio>
#include <cstdlib>

int main(int argc, char* argv[]) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: raycast_wm_delete_window WINDOW_ID\n");
    return 2;
  }
  Display* x_display = XOpenDisplay(nullptr);
  if (!x_display) {
    std::fprintf(stderr, "raycast_wm_delete_window: cannot open the display\n");
    return 1;
  }
  const Window window = std::strtoul(argv[1], nullptr, 0);
  XEvent event{};
  event.xclient.type = ClientMessage;
  event.xclient.window = window;
  event.xclient.message_type = XInternAtom(x_display, "WM_PROTOCOLS", False);
  event.xclient.format = 32;
  event.xclient.data.l[0] = long(XInternAtom(x_display, "WM_DELETE_WINDOW", False));
  event.xclient.data.l[1] = CurrentTime;
  XSendEvent(x_display, window, False, NoEventMask, &event);
  XSync(x_display, False);
  XCloseDisplay(x_display);
  return 0;
}
