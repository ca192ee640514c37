#include "viewer/key_table.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>

#include "core/time_left.h"
#include "viewer/viewer_settings.h"

namespace raycast {
namespace {

constexpr unsigned char kEsc = 27;

// One row of the key table: the codes that trigger it, how help shows it, and what it does.
// handle_key, key_table and key_help_lines all read this one list, so they cannot disagree.
struct KeyRule {
  // GLUT ASCII codes, letters in lower case; an upper case letter matches its lower case, unless
  // a row binds the upper case itself (T, apart from t).
  const char* codes;
  KeyBinding binding;
  ViewerAction (*apply)(ViewerState& state, KeyCode key, bool busy);
  std::vector<KeyCode> special_codes = {};  // kKeyHome, kKeyEnd: keys that are no character
};

// Moves the eye by move_step along direction (normalised, since orientations are used
// unnormalised as the scene file wrote them).
ViewerAction move_eye(ViewerState& state, const Vec3& direction) {
  const double length = direction.norm();
  if (length == 0) return ViewerAction::kNone;
  state.camera.eye += state.move_step * direction / length;
  return ViewerAction::kMoveRender;
}

ViewerAction set_mode(ViewerState& state, KeyCode key, bool) {
  state.mode = kImageModes[std::size_t(key - '1')];
  return ViewerAction::kRedraw;
}

// 4 shows the cost image; pressed again there, it switches between tests and time per ray.
ViewerAction cost_mode(ViewerState& state, KeyCode, bool) {
  if (state.mode == ImageMode::kCost)
    state.cost_view = state.cost_view == CostView::kTests ? CostView::kTime : CostView::kTests;
  state.mode = ImageMode::kCost;
  return ViewerAction::kRedraw;
}

ViewerAction id_mode(ViewerState& state, KeyCode, bool) {
  state.mode = ImageMode::kId;
  return ViewerAction::kRedraw;
}

ViewerAction toggle_cost_scale(ViewerState& state, KeyCode, bool) {
  state.cost_scale = state.cost_scale == CostScaleKind::kFixed ? CostScaleKind::kFrame : CostScaleKind::kFixed;
  return ViewerAction::kRedraw;
}

ViewerAction next_mode(ViewerState& state, KeyCode, bool) {
  const std::size_t current = std::size_t(state.mode);
  state.mode = kViewModes[(current + 1) % kViewModes.size()];
  return ViewerAction::kRedraw;
}

ViewerAction next_accelerator(ViewerState& state, KeyCode, bool) {
  state.accel = next_accel(state.accel);
  return ViewerAction::kRender;
}

// The course framework's keys: w/s along the view, a/d sideways, e/c along the camera's up.
ViewerAction move(ViewerState& state, KeyCode key, bool) {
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

// + doubles the step, - halves it: a few presses reach any scale from a molecule to a city.
ViewerAction change_step(ViewerState& state, KeyCode key, bool) {
  state.move_step = std::clamp(key == '+' ? state.move_step * 2 : state.move_step / 2, kMinMoveStep, kMaxMoveStep);
  return ViewerAction::kRedraw;
}

ViewerAction return_home(ViewerState& state, KeyCode, bool) {
  state.camera = state.home_camera;
  return ViewerAction::kMoveRender;
}

ViewerAction toggle_boxes(ViewerState& state, KeyCode, bool) {
  state.show_boxes = !state.show_boxes;
  return ViewerAction::kRedraw;
}

// , goes up the tree (towards the root), . down (towards the leaves); the window clamps the level
// to the tree's depth, which the key table does not know.
ViewerAction change_box_level(ViewerState& state, KeyCode key, bool) {
  state.show_boxes = true;
  state.box_level = std::max(0, state.box_level + (key == '.' ? 1 : -1));
  return ViewerAction::kRedraw;
}

ViewerAction toggle_overlay(ViewerState& state, KeyCode, bool) {
  state.overlay = !state.overlay;
  return ViewerAction::kRedraw;
}

// h shows the key list; again, its next page while there is one, then hides it.
ViewerAction toggle_help(ViewerState& state, KeyCode, bool) {
  if (state.help && state.help_page + 1 < state.help_pages) {
    ++state.help_page;
  } else {
    state.help = !state.help;
    state.help_page = 0;
  }
  return ViewerAction::kRedraw;
}

// i shows the inspector; a click then picks the pixel whose ray it walks. Again: hides it,
// keeping the pixel for the next i.
ViewerAction toggle_inspector(ViewerState& state, KeyCode, bool) {
  state.inspecting = !state.inspecting;
  return ViewerAction::kInspect;
}

// [ the step before, ] the step after; the window clamps the step to the walk's, which the key
// table does not know. Either shows the inspector if i hid it.
ViewerAction step_inspection(ViewerState& state, KeyCode key, bool) {
  state.inspecting = true;
  if (key == '[')
    state.inspect_step = std::max(0, state.inspect_step - 1);
  else if (state.inspect_step < kLastInspectStep)
    ++state.inspect_step;
  return ViewerAction::kInspect;
}

ViewerAction jump_inspection(ViewerState& state, KeyCode key, bool) {
  state.inspecting = true;
  state.inspect_step = key == kKeyHome ? 0 : kLastInspectStep;
  return ViewerAction::kInspect;
}

// Esc stops what runs first, then leaves the inspector, and only then quits.
ViewerAction quit(ViewerState& state, KeyCode key, bool busy) {
  if (key != kEsc) return ViewerAction::kQuit;
  if (busy) return ViewerAction::kCancel;
  if (state.inspecting) {
    state.inspecting = false;
    return ViewerAction::kInspect;
  }
  return ViewerAction::kQuit;
}

const std::vector<KeyRule>& key_rules() {
  static const std::vector<KeyRule> rules = {
      {"123", {KeyTopic::kMode, "1 2 3", "show the diffuse, depth or normal image"}, set_mode},
      {"4",
       {KeyTopic::kMode, "4",
        "the cost image: tests per ray (box + shape); 4 again: time per ray (ns), Embree's only one"},
       cost_mode},
      {"5", {KeyTopic::kMode, "5", "the id image: one colour per shape (per mesh for its triangles)"}, id_mode},
      {"m\t", {KeyTopic::kMode, "m Tab", "next image mode (of the five)"}, next_mode},
      {"f",
       {KeyTopic::kCostScale, "f",
        "the cost image's scale: fixed, the same for every accelerator, or this frame's own, smallest to largest"},
       toggle_cost_scale},
      {"b",
       {KeyTopic::kAccel, "b", "next accelerator (" + accel_names(", ") + "); prints the render time"},
       next_accelerator},
      {"v",
       {KeyTopic::kBoxes, "v", "draw the tree's boxes over the picture (kdbvh, bvh), one level at a time"},
       toggle_boxes},
      {",.",
       {KeyTopic::kBoxes, ", .", "boxes one level up (towards the root) or down (towards the leaves, the last)"},
       change_box_level},
      {"i",
       {KeyTopic::kInspect, "i",
        "the ray inspector on/off: click a pixel to see its ray walk the structure, step by step"},
       toggle_inspector},
      {"[]",
       {KeyTopic::kInspect, "[ ]", "the inspected ray's step before or after (either shows the inspector)"},
       step_inspection},
      {"",
       {KeyTopic::kInspect, "Home End", "the inspected ray's first or last step"},
       jump_inspection,
       {kKeyHome, kKeyEnd}},
      {"t",
       {KeyTopic::kTiming, "t",
        "time every accelerator, " + std::to_string(kTimingPasses) +
            " passes each, at the scene's size (table); the linear list only if expected under " +
            duration_text(kLinearSkipS)},
       [](ViewerState&, KeyCode, bool) { return ViewerAction::kTime; }},
      {"T",
       {KeyTopic::kTiming, "T", "as t, and the linear list however long it takes"},
       [](ViewerState&, KeyCode, bool) { return ViewerAction::kTimeAll; }},
      {"wasdec", {KeyTopic::kCamera, "w a s d e c", "move forward, left, back, right, up, down"}, move},
      {"+-", {KeyTopic::kStep, "+ -", "double or halve the step of w a s d e c (the overlay shows it)"}, change_step},
      {"l",
       {KeyTopic::kView, "l", "print the view as scene file lines (camera, screen): for the .scn or --camera"},
       [](ViewerState&, KeyCode, bool) { return ViewerAction::kPrintCamera; }},
      {"\b", {KeyTopic::kView, "Backspace", "back to the file's camera (or --camera's)"}, return_home},
      {"p",
       {KeyTopic::kWrite, "p", "write the images into a new numbered folder, out/0001/, out/0002/..."},
       [](ViewerState&, KeyCode, bool) { return ViewerAction::kWrite; }},
      {"r",
       {KeyTopic::kReload, "r", "read the scene file again, in the background (an error keeps the old scene)"},
       [](ViewerState&, KeyCode, bool) { return ViewerAction::kReload; }},
      {"o", {KeyTopic::kOverlay, "o", "overlay on/off"}, toggle_overlay},
      {"h",
       {KeyTopic::kHelp, "h", "list the keys (here and in the overlay); again: the next page, if any, or hide them"},
       toggle_help},
      {"q\x1b",
       {KeyTopic::kQuit, "q Esc", "quit; Esc first cancels a render or timing, then leaves the inspector"},
       quit},
  };
  return rules;
}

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

namespace {

bool is_byte(KeyCode key) { return key > 0 && key <= 255; }  // 0 too is not one: strchr would match the terminator

const KeyRule* rule_binding(KeyCode code) {
  for (const KeyRule& rule : key_rules()) {
    if (is_byte(code) && std::strchr(rule.codes, code)) return &rule;
    if (std::find(rule.special_codes.begin(), rule.special_codes.end(), code) != rule.special_codes.end()) return &rule;
  }
  return nullptr;
}

// The row key belongs to: the one binding it, else for an upper case letter the one binding its
// lower case; null for a key that is not bound.
const KeyRule* rule_of(KeyCode key, KeyCode& code) {
  code = key;
  if (const KeyRule* rule = rule_binding(code)) return rule;
  if (!is_byte(key) || !std::isupper(key)) return nullptr;
  code = std::tolower(key);
  return rule_binding(code);
}

}  // namespace

std::string key_name(KeyCode key) {
  if (key == kKeyHome) return "Home";
  if (key == kKeyEnd) return "End";
  if (key == '\t') return "Tab";
  if (key == kEsc) return "Esc";
  if (key == '\b') return "Backspace";
  if (key < 32 || key > 126) return "code " + std::to_string(int(key));
  return std::string(1, char(key));
}

std::vector<KeyCode> bound_key_codes() {
  std::vector<KeyCode> codes;
  for (const KeyRule& rule : key_rules()) {
    for (const char* code = rule.codes; *code; ++code) codes.push_back(static_cast<unsigned char>(*code));
    codes.insert(codes.end(), rule.special_codes.begin(), rule.special_codes.end());
  }
  return codes;
}

unsigned char mode_key(ImageMode mode) {
  for (std::size_t i = 0; i < kViewModes.size(); ++i)
    if (kViewModes[i] == mode) return static_cast<unsigned char>('1' + i);
  return 0;
}

std::optional<KeyTopic> key_topic(KeyCode key) {
  KeyCode code = 0;
  const KeyRule* rule = rule_of(key, code);
  if (!rule) return std::nullopt;
  return rule->binding.topic;
}

ViewerAction handle_key(ViewerState& state, KeyCode key, bool busy) {
  KeyCode code = 0;
  const KeyRule* rule = rule_of(key, code);
  return rule ? rule->apply(state, code, busy) : ViewerAction::kNone;
}

const std::vector<MouseBinding>& mouse_table() {
  static const std::vector<MouseBinding> table = {
      {"left drag", "turn the view"},
      {"left click", "with the inspector on (i): walk the ray of the pixel under the cursor"},
      {"right drag", "orbit around the point under the cursor (the scene's centre on the background)"},
      {"wheel", "move towards or away from the point under the cursor"},
  };
  return table;
}

std::vector<std::string> key_help_lines() {
  std::size_t width = 0;
  for (const KeyBinding& binding : key_table()) width = std::max(width, binding.keys.size());
  for (const MouseBinding& binding : mouse_table()) width = std::max(width, binding.gesture.size());
  std::vector<std::string> lines;
  for (const KeyBinding& binding : key_table()) lines.push_back(help_line(binding.keys, binding.description, width));
  for (const MouseBinding& binding : mouse_table())
    lines.push_back(help_line(binding.gesture, binding.description, width));
  return lines;
}

}  // namespace raycast
