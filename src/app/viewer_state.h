// What the window shows and how keys change it: plain state and a plain function, no GLUT,
// so the window, the headless path (--keys) and the tests all share one key handler.
#pragma once

#include <string>
#include <vector>

#include "accel/accelerator.h"
#include "render/image_mode.h"
#include "scene/camera.h"

namespace raycast {

struct ViewerState {
  ImageMode mode = ImageMode::kDiffuse;  // the image on screen
  AccelKind accel = AccelKind::kKdBvh;   // the structure renders use
  bool overlay = true;                   // the text overlay is drawn
  bool help = false;                     // the overlay lists the keys
  Camera camera;                         // the view; starts as the scene's camera
  double move_step = 0.1;                // world units one w/a/s/d/e/c press moves the eye
};

// What the caller must do after a key changed the state.
enum class ViewerAction {
  kNone,        // the key is not bound
  kRedraw,      // draw again from the buffers already rendered (mode, overlay, help)
  kRender,      // cancel any render in progress and render again (accelerator changed)
  kMoveRender,  // the camera moved: cancel, render a coarse preview, then refine
  kTime,        // run the linear-vs-KdBVH timing
  kWrite,       // write the current images as --write would
  kReload,      // read the scene file again
  kCancel,      // Esc while busy: cancel the timing or render in progress
  kQuit,        // leave the program
};

struct KeyBinding {
  std::string keys;         // as shown to people, e.g. "1 2 3" or "q Esc"
  std::string description;  // one line
};

// Every key the viewer knows, in the order help lists them. README's key table matches it.
const std::vector<KeyBinding>& key_table();

// Applies key to state and says what follows. busy: a render or timing is running (Esc then
// cancels instead of quitting). Keys are GLUT's ASCII codes: 9 is Tab, 27 is Esc.
ViewerAction handle_key(ViewerState& state, unsigned char key, bool busy);

// The key list as text lines, for `h` in the terminal and in the overlay.
std::vector<std::string> key_help_lines();

}  // namespace raycast
