#include "viewer/key_table.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>

namespace raycast {
namespace {

constexpr unsigned char kEsc = 27;

// One row of the key table: the codes that trigger it, how help shows it, and what it does.
// handle_key, key_table and key_help_lines all read this one list, so they cannot disagree.
struct KeyRule {
  const char* codes;  // GLUT ASCII codes, letters in lower case (upper case matches too)
  KeyBinding binding;
  ViewerAction (*apply)(ViewerState& state, unsigned char key, bool busy);
};

// Moves the eye by move_step along direction (normalised, since orientations are used
// unnormalised as the scene file wrote them).
ViewerAction move_eye(ViewerState& state, const Vec3& direction) {
  const double length = direction.norm();
  if (length == 0) return ViewerAction::kNone;
  state.camera.eye += state.move_step * direction / length;
  return ViewerAction::kMoveRender;
}

ViewerAction set_mode(ViewerState& state, unsigned char key, bool) {
  state.mode = kImageModes[std::size_t(key - '1')];
  return ViewerAction::kRedraw;
}

ViewerAction next_mode(ViewerState& state, unsigned char, bool) {
  const std::size_t current = std::size_t(state.mode);
  state.mode = kImageModes[(current + 1) % kImageModes.size()];
  return ViewerAction::kRedraw;
}

ViewerAction next_accelerator(ViewerState& state, unsigned char, bool) {
  state.accel = next_accel(state.accel);
  return ViewerAction::kRender;
}

// The course framework's keys: w/s along the view, a/d sideways, e/c along the camera's up.
ViewerAction move(ViewerState& state, unsigned char key, bool) {
  const Quat& q = state.camera.orientation;
  const Vec3 forward = -(q * Vec3::UnitZ());
  const Vec3 right = q * Vec3::UnitX();
  const Vec3 up = q * Vec3::UnitY();
  switch (key) {
    case 'w': return move_eye(state, forward);
    case 's': return move_eye(state, -forward);
    case 'a': return move_eye(state, -right);
    case 'd': return move_eye(state, right);
    case 'e': return move_eye(state, up);
    case 'c': return move_eye(state, -up);
  }
  return ViewerAction::kNone;
}

ViewerAction toggle_overlay(ViewerState& state, unsigned char, bool) {
  state.overlay = !state.overlay;
  return ViewerAction::kRedraw;
}

ViewerAction toggle_help(ViewerState& state, unsigned char, bool) {
  state.help = !state.help;
  return ViewerAction::kRedraw;
}

ViewerAction quit(ViewerState&, unsigned char key, bool busy) {
  return key == kEsc && busy ? ViewerAction::kCancel : ViewerAction::kQuit;
}

const std::vector<KeyRule>& key_rules() {
  static const std::vector<KeyRule> rules = {
      {"123", {KeyTopic::kMode, "1 2 3", "show the diffuse, depth or normal image"}, set_mode},
      {"m\t", {KeyTopic::kMode, "m Tab", "next image mode"}, next_mode},
      {"b", {KeyTopic::kAccel, "b", "next accelerator (" + accel_names(", ") + "); prints the render time"},
       next_accelerator},
      {"t",
       {KeyTopic::kTiming, "t",
        "time every accelerator, " + std::to_string(kTimingPasses) + " passes each (table)"},
       [](ViewerState&, unsigned char, bool) { return ViewerAction::kTime; }},
      {"wasdec", {KeyTopic::kCamera, "w a s d e c", "move forward, left, back, right, up, down"}, move},
      {"p",
       {KeyTopic::kWrite, "p", "write the images into out/, as --write does"},
       [](ViewerState&, unsigned char, bool) { return ViewerAction::kWrite; }},
      {"r",
       {KeyTopic::kReload, "r", "read the scene file again, in the background (an error keeps the old scene)"},
       [](ViewerState&, unsigned char, bool) { return ViewerAction::kReload; }},
      {"o", {KeyTopic::kOverlay, "o", "overlay on/off"}, toggle_overlay},
      {"h", {KeyTopic::kHelp, "h", "list the keys (here and in the overlay)"}, toggle_help},
      {"q\x1b", {KeyTopic::kQuit, "q Esc", "quit; Esc first cancels a render or timing"}, quit},
  };
  return rules;
}

// Not a key, so not in the table, but help should list it beside the keys.
constexpr const char* kDragKeys = "left drag";
constexpr const char* kDragDescription = "turn the view";

// The keys in a column as wide as the widest, then two blanks, so that no row's keys run into
// its text ("w a s d e c" is 11 characters).
std::string help_line(const std::string& keys, const std::string& description, std::size_t keys_width) {
  return keys + std::string(keys_width + 2 - keys.size(), ' ') + description;
}

}  // namespace

const std::vector<KeyBinding>& key_table() {
  static const std::vector<KeyBinding> table = [] {
    std::vector<KeyBinding> bindings;
    for (const KeyRule& rule : key_rules()) bindings.push_back(rule.binding);
    return bindings;
  }();
  return table;
}

std::string keys_for(KeyTopic topic) {
  std::string keys;
  for (const KeyBinding& binding : key_table())
    if (binding.topic == topic) keys += (keys.empty() ? "" : ", ") + binding.keys;
  return keys;
}

ViewerAction handle_key(ViewerState& state, unsigned char key, bool busy) {
  if (key == 0) return ViewerAction::kNone;  // strchr would match the terminator
  const unsigned char code = std::isupper(key) ? static_cast<unsigned char>(std::tolower(key)) : key;
  for (const KeyRule& rule : key_rules())
    if (std::strchr(rule.codes, code)) return rule.apply(state, code, busy);
  return ViewerAction::kNone;
}

std::vector<std::string> key_help_lines() {
  std::size_t width = std::string(kDragKeys).size();
  for (const KeyBinding& binding : key_table()) width = std::max(width, binding.keys.size());
  std::vector<std::string> lines;
  for (const KeyBinding& binding : key_table()) lines.push_back(help_line(binding.keys, binding.description, width));
  lines.push_back(help_line(kDragKeys, kDragDescription, width));
  return lines;
}

}  // namespace raycast
