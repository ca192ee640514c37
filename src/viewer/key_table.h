// The window's keys: one table drives the key handler, `h` help, the overlay's key hints and
// the README's key section (a test checks the README against it). No GLUT here.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "viewer/viewer_state.h"

namespace raycast {

constexpr int kTimingPasses = 5;  // the `t` key's passes per accelerator

// A key as the viewer takes it: a byte as GLUT's keyboard callback gives it (8 Backspace, 9 Tab,
// 27 Esc), or one of the special keys below, which GLUT reports apart (glutSpecialFunc). Those
// lie above every byte, so that no character a keyboard sends can be taken for one.
using KeyCode = int;
constexpr KeyCode kKeyHome = 256;
constexpr KeyCode kKeyEnd = 257;

// The inspector's step that End asks for: the last, whichever that is (the window clamps it).
constexpr int kLastInspectStep = std::numeric_limits<int>::max();

// What the caller must do after a key changed the state.
enum class ViewerAction {
  kNone,         // the key is not bound
  kRedraw,       // draw again from the buffers already rendered (mode, overlay, help)
  kRender,       // cancel any render in progress and render again (accelerator changed)
  kMoveRender,   // the camera moved: cancel, render a coarse preview, then refine
  kTime,         // run the timing of every accelerator, but a linear list too slow to wait for
  kTimeAll,      // run the timing of every accelerator, however long the linear list takes
  kWrite,        // write the current images as --write would
  kReload,       // read the scene file again
  kPrintCamera,  // print the view as scene file lines
  kCancel,       // Esc while busy: cancel the timing or render in progress
  kInspect,      // the inspector turned on or off, or its step moved: walk or draw again
  kQuit,         // leave the program
};

// What a row of the table changes, so the overlay can show each setting beside its keys.
enum class KeyTopic {
  kMode,
  kCostScale,
  kAccel,
  kBoxes,
  kInspect,
  kTiming,
  kCamera,
  kStep,
  kView,
  kWrite,
  kReload,
  kOverlay,
  kHelp,
  kQuit
};

constexpr double kMinMoveStep = 1e-9;  // + and - stop here: far below any scene's detail...
constexpr double kMaxMoveStep = 1e9;   // ... and far beyond any scene's size, long before overflow

struct KeyBinding {
  KeyTopic topic;
  std::string keys;         // as shown to people, e.g. "1 2 3" or "q Esc"
  std::string description;  // one line
};

// Every key the viewer knows, in the order help lists them.
const std::vector<KeyBinding>& key_table();

// The keys of the rows about topic, joined as help shows them ("1 2 3, m Tab").
std::string keys_for(KeyTopic topic);

// The key as a person reads it: "Tab", "Esc", "Backspace", "Home", "w", or "code 200".
std::string key_name(KeyCode key);
// The topic of the row key belongs to; none for a key that is not bound.
std::optional<KeyTopic> key_topic(KeyCode key);

// Every code the key table binds, special keys too (an upper case letter no row binds matches
// its lower case): for the monkey.
std::vector<KeyCode> bound_key_codes();

// The key that shows mode: 1 2 3 4, in kViewModes' order.
unsigned char mode_key(ImageMode mode);

// Applies key to state and says what follows. busy: a render or timing is running (Esc then
// cancels; else, while inspecting, it leaves the inspector; else it quits).
ViewerAction handle_key(ViewerState& state, KeyCode key, bool busy);

// What the mouse does, as help lists it after the keys (not keys, so not in the key table).
struct MouseBinding {
  std::string gesture;      // "left drag"
  std::string description;  // one line
};
const std::vector<MouseBinding>& mouse_table();

// The key list as text lines, for `h` in the terminal and in the overlay.
std::vector<std::string> key_help_lines();

}  // namespace raycast
