// The key handler as a plain function of state and key: every key of the table, checked
// against the state change and the action the window must take.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "test_values.h"
#include "viewer/key_table.h"

using namespace raycast;

namespace {

constexpr unsigned char kBackspace = 8;
constexpr unsigned char kTab = 9;
constexpr unsigned char kEsc = 27;

// The `x 90` orientation of a scene file: a quarter turn about x, so the camera looks along
// +y (forward = -(q z) = -(0, -1, 0)), its right is +x (q x = x) and its up is +z (q y = z).
ViewerState looking_along_y() {
  ViewerState state;
  state.camera.eye = Vec3(1, 2, 3);
  state.camera.orientation = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));
  state.move_step = 0.5;
  return state;
}

bool same_state(const ViewerState& a, const ViewerState& b) {
  return a.mode == b.mode && a.accel == b.accel && a.overlay == b.overlay && a.help == b.help &&
         a.camera.eye == b.camera.eye && a.camera.orientation.coeffs() == b.camera.orientation.coeffs() &&
         a.camera.ry == b.camera.ry && a.move_step == b.move_step;
}

void require_eye(const ViewerState& state, const Vec3& expected) {
  INFO("eye " << state.camera.eye.transpose() << ", expected " << expected.transpose());
  REQUIRE((state.camera.eye - expected).norm() < 1e-12);
}

// The code of one KeyBinding::keys word: a single character, "Tab", "Esc", "Backspace", or one
// of the special keys, "Home" and "End".
KeyCode code_of(const std::string& word) {
  if (word == "Tab") return kTab;
  if (word == "Esc") return kEsc;
  if (word == "Backspace") return kBackspace;
  if (word == "Home") return kKeyHome;
  if (word == "End") return kKeyEnd;
  REQUIRE(word.size() == 1);
  return static_cast<unsigned char>(word[0]);
}

}  // namespace

TEST_CASE("Keys: 1 2 3 choose the diffuse, depth and normal image and only redraw", "[viewer][keys]") {
  ViewerState state;
  state.mode = ImageMode::kNormal;
  ViewerState expected = state;

  REQUIRE(handle_key(state, '1', false) == ViewerAction::kRedraw);
  expected.mode = ImageMode::kDiffuse;
  REQUIRE(same_state(state, expected));

  REQUIRE(handle_key(state, '2', false) == ViewerAction::kRedraw);
  expected.mode = ImageMode::kDepth;
  REQUIRE(same_state(state, expected));

  REQUIRE(handle_key(state, '3', true) == ViewerAction::kRedraw);
  expected.mode = ImageMode::kNormal;
  REQUIRE(same_state(state, expected));
}

TEST_CASE("Keys: m and Tab step diffuse -> depth -> normal -> cost -> id -> diffuse", "[viewer][keys]") {
  for (const unsigned char key : {static_cast<unsigned char>('m'), kTab}) {
    ViewerState state;
    REQUIRE(state.mode == ImageMode::kDiffuse);
    REQUIRE(handle_key(state, key, false) == ViewerAction::kRedraw);
    REQUIRE(state.mode == ImageMode::kDepth);
    REQUIRE(handle_key(state, key, false) == ViewerAction::kRedraw);
    REQUIRE(state.mode == ImageMode::kNormal);
    REQUIRE(handle_key(state, key, false) == ViewerAction::kRedraw);
    REQUIRE(state.mode == ImageMode::kCost);
    REQUIRE(handle_key(state, key, false) == ViewerAction::kRedraw);
    REQUIRE(state.mode == ImageMode::kId);
    REQUIRE(handle_key(state, key, false) == ViewerAction::kRedraw);
    REQUIRE(state.mode == ImageMode::kDiffuse);
  }
}

TEST_CASE("Keys: 5 shows the id image, from any mode, and mode_key names it 5", "[viewer][keys]") {
  for (const unsigned char from : {'1', '2', '3', '4', '5'}) {
    ViewerState state;
    handle_key(state, from, false);
    REQUIRE(handle_key(state, '5', false) == ViewerAction::kRedraw);
    CHECK(state.mode == ImageMode::kId);
  }
  CHECK(mode_key(ImageMode::kId) == '5');
}

TEST_CASE("Keys: 4 shows the cost image, and 4 again switches it between tests and time per ray", "[viewer][keys]") {
  ViewerState state;
  REQUIRE(state.cost_view == CostView::kTests);
  REQUIRE(handle_key(state, '4', false) == ViewerAction::kRedraw);
  REQUIRE(state.mode == ImageMode::kCost);
  REQUIRE(state.cost_view == CostView::kTests);  // the first press only switches the mode
  handle_key(state, '4', false);
  REQUIRE(state.cost_view == CostView::kTime);
  handle_key(state, '4', false);
  REQUIRE(state.cost_view == CostView::kTests);
  handle_key(state, '1', false);
  REQUIRE(state.mode == ImageMode::kDiffuse);
  handle_key(state, '4', false);  // back in the cost mode: the view chosen last
  REQUIRE(state.cost_view == CostView::kTests);
  REQUIRE(state.mode == ImageMode::kCost);
}

TEST_CASE("Keys: b steps through every accelerator kind in table order and asks for a render", "[viewer][keys]") {
  const std::vector<AccelInfo>& table = accel_table();
  REQUIRE(table.size() >= 2);
  ViewerState state;
  state.accel = table.front().kind;
  ViewerState expected = state;
  // Once round the table and back to the first: every kind is reached, none twice.
  for (std::size_t step = 1; step <= table.size(); ++step) {
    REQUIRE(handle_key(state, 'b', step % 2 == 0) == ViewerAction::kRender);
    expected.accel = table[step % table.size()].kind;
    REQUIRE(same_state(state, expected));
  }
  REQUIRE(state.accel == table.front().kind);
}

TEST_CASE("Keys: t, p and r ask for the timing, a write and a reload without changing the state", "[viewer][keys]") {
  const ViewerState before = looking_along_y();
  ViewerState state = before;
  REQUIRE(handle_key(state, 't', false) == ViewerAction::kTime);
  REQUIRE(handle_key(state, 'p', false) == ViewerAction::kWrite);
  REQUIRE(handle_key(state, 'r', false) == ViewerAction::kReload);
  REQUIRE(same_state(state, before));
}

TEST_CASE("Keys: w a s d e c move the eye by move_step along the camera's axes", "[viewer][keys][camera]") {
  // looking_along_y: eye (1, 2, 3), step 0.5, forward +y, right +x, up +z.
  struct Move {
    unsigned char key;
    Vec3 eye;
  };
  const Move moves[] = {
      {'w', Vec3(1, 2.5, 3)},  // forward: + 0.5 y
      {'s', Vec3(1, 1.5, 3)},  // back: - 0.5 y
      {'a', Vec3(0.5, 2, 3)},  // left: - 0.5 x
      {'d', Vec3(1.5, 2, 3)},  // right: + 0.5 x
      {'e', Vec3(1, 2, 3.5)},  // up: + 0.5 z
      {'c', Vec3(1, 2, 2.5)},  // down: - 0.5 z
  };
  for (const Move& move : moves) {
    INFO("key " << move.key);
    ViewerState state = looking_along_y();
    ViewerState expected = state;
    REQUIRE(handle_key(state, move.key, false) == ViewerAction::kMoveRender);
    require_eye(state, move.eye);
    expected.camera.eye = state.camera.eye;  // nothing else changes
    REQUIRE(same_state(state, expected));
  }
}

TEST_CASE("Keys: a move is exactly move_step long even for a course file's non-unit quaternion",
          "[viewer][keys][camera]") {
  // testscene-like quaternions have norm 0.9996; q * v then scales v by about 0.9992, which
  // the handler must not pass on to the step.
  ViewerState state;
  state.camera.orientation = Quat(0.7, 0.7, 0.1, 0.0);  // norm sqrt(0.49 + 0.49 + 0.01) = 0.99499
  state.move_step = 0.25;
  for (const unsigned char key : {'w', 'a', 's', 'd', 'e', 'c'}) {
    const Vec3 before = state.camera.eye;
    REQUIRE(handle_key(state, key, false) == ViewerAction::kMoveRender);
    REQUIRE(std::abs((state.camera.eye - before).norm() - 0.25) < 1e-12);
  }
}

TEST_CASE("Keys: o and h toggle the overlay and the key list, and only redraw", "[viewer][keys]") {
  ViewerState state;
  REQUIRE(state.overlay);
  REQUIRE_FALSE(state.help);
  ViewerState expected = state;

  REQUIRE(handle_key(state, 'o', false) == ViewerAction::kRedraw);
  expected.overlay = false;
  REQUIRE(same_state(state, expected));
  REQUIRE(handle_key(state, 'o', false) == ViewerAction::kRedraw);
  expected.overlay = true;
  REQUIRE(same_state(state, expected));

  REQUIRE(handle_key(state, 'h', false) == ViewerAction::kRedraw);
  expected.help = true;
  REQUIRE(same_state(state, expected));
  REQUIRE(handle_key(state, 'h', true) == ViewerAction::kRedraw);
  expected.help = false;
  REQUIRE(same_state(state, expected));
}

TEST_CASE("Keys: q quits, and Esc cancels while busy and quits when idle", "[viewer][keys]") {
  const ViewerState before;
  ViewerState state = before;
  REQUIRE(handle_key(state, 'q', false) == ViewerAction::kQuit);
  REQUIRE(handle_key(state, 'q', true) == ViewerAction::kQuit);
  REQUIRE(handle_key(state, kEsc, true) == ViewerAction::kCancel);
  REQUIRE(handle_key(state, kEsc, false) == ViewerAction::kQuit);
  REQUIRE(same_state(state, before));
}

TEST_CASE("Keys: upper-case letters act like lower-case ones, but for T", "[viewer][keys]") {
  ViewerState lower = looking_along_y(), upper = looking_along_y();
  for (const char key : std::string("mbwasdecohprq")) {
    INFO("key " << key);
    const ViewerAction lower_action = handle_key(lower, static_cast<unsigned char>(key), false);
    const ViewerAction upper_action = handle_key(upper, static_cast<unsigned char>(std::toupper(key)), false);
    REQUIRE(lower_action != ViewerAction::kNone);
    REQUIRE(upper_action == lower_action);
    REQUIRE(same_state(upper, lower));
  }
}

TEST_CASE("Keys: T is a row of its own, timing every structure, where t may leave the linear list out",
          "[viewer][keys][timing]") {
  ViewerState state = looking_along_y();
  const ViewerState before = state;
  CHECK(handle_key(state, 't', false) == ViewerAction::kTime);
  CHECK(handle_key(state, 'T', false) == ViewerAction::kTimeAll);
  CHECK(same_state(state, before));
  CHECK(key_topic('T') == KeyTopic::kTiming);
  CHECK(keys_for(KeyTopic::kTiming) == "t, T");
  CHECK(key_name('T') == "T");
  const std::vector<KeyCode> codes = bound_key_codes();
  CHECK(std::count(codes.begin(), codes.end(), KeyCode('T')) == 1);
  // Every other upper-case letter is still its lower case's: only a row naming it takes it.
  CHECK(handle_key(state, 'B', false) == ViewerAction::kRender);
  CHECK(handle_key(state, 'Z', false) == ViewerAction::kNone);
}

TEST_CASE("Keys: + and - double and halve the move step, within bounds, and only redraw", "[viewer][keys][camera]") {
  ViewerState state = looking_along_y();  // step 0.5
  REQUIRE(handle_key(state, '+', false) == ViewerAction::kRedraw);
  REQUIRE(state.move_step == 1.0);
  REQUIRE(handle_key(state, '-', false) == ViewerAction::kRedraw);
  REQUIRE(handle_key(state, '-', false) == ViewerAction::kRedraw);
  REQUIRE(state.move_step == 0.25);
  // The doubled step is what w then moves: 0.5 along +y.
  handle_key(state, '+', false);
  const Vec3 eye = state.camera.eye;
  REQUIRE(handle_key(state, 'w', false) == ViewerAction::kMoveRender);
  require_eye(state, eye + Vec3(0, 0.5, 0));
  for (int i = 0; i < 200; ++i) handle_key(state, '+', false);
  REQUIRE(state.move_step == kMaxMoveStep);
  for (int i = 0; i < 400; ++i) handle_key(state, '-', false);
  REQUIRE(state.move_step == kMinMoveStep);
}

TEST_CASE("Keys: Backspace returns to the home camera, l asks for the view to be printed", "[viewer][keys][camera]") {
  ViewerState state = looking_along_y();
  state.home_camera = state.camera;
  handle_key(state, 'w', false);
  handle_key(state, 'd', false);
  REQUIRE_FALSE(state.camera.eye == state.home_camera.eye);
  const ViewerState moved = state;
  REQUIRE(handle_key(state, 'l', false) == ViewerAction::kPrintCamera);
  REQUIRE(same_state(state, moved));
  REQUIRE(handle_key(state, kBackspace, false) == ViewerAction::kMoveRender);
  REQUIRE(state.camera.eye == state.home_camera.eye);
  REQUIRE(state.camera.orientation.coeffs() == state.home_camera.orientation.coeffs());
}

TEST_CASE("Keys: v shows the tree's boxes, and , and . move their level, never above the root",
          "[viewer][keys][boxes]") {
  ViewerState state;
  REQUIRE_FALSE(state.show_boxes);
  REQUIRE(handle_key(state, 'v', false) == ViewerAction::kRedraw);
  REQUIRE(state.show_boxes);
  REQUIRE(state.box_level == 0);
  handle_key(state, '.', false);
  handle_key(state, '.', false);
  REQUIRE(state.box_level == 2);
  handle_key(state, ',', false);
  REQUIRE(state.box_level == 1);
  handle_key(state, ',', false);
  handle_key(state, ',', false);
  REQUIRE(state.box_level == 0);  // the root's level is the top
  handle_key(state, 'v', false);
  REQUIRE_FALSE(state.show_boxes);
  REQUIRE(handle_key(state, '.', false) == ViewerAction::kRedraw);
  REQUIRE(state.show_boxes);  // moving the level shows the boxes again
}

TEST_CASE("Keys: an unbound key changes nothing", "[viewer][keys]") {
  const ViewerState before = looking_along_y();
  const int unbound[] = {'z', 'x', 'Z', ' ', '0', '6', '\r', 0, 127, 200, 255};
  for (const int key : unbound) {
    INFO("key " << key);
    ViewerState state = before;
    REQUIRE(handle_key(state, static_cast<unsigned char>(key), true) == ViewerAction::kNone);
    REQUIRE(same_state(state, before));
  }
}

TEST_CASE("Keys: every key the table lists is bound, and help shows every row", "[viewer][keys]") {
  const std::vector<std::string> help = key_help_lines();
  REQUIRE(help.size() >= key_table().size());
  int keys_checked = 0;
  for (std::size_t row = 0; row < key_table().size(); ++row) {
    const KeyBinding& binding = key_table()[row];
    INFO("row " << binding.keys);
    REQUIRE_FALSE(binding.description.empty());
    REQUIRE(help[row].find(binding.keys) != std::string::npos);
    REQUIRE(help[row].find(binding.description) != std::string::npos);
    // The keys, at least two blanks, then the text: none runs into it (once "w a s d e c" did).
    REQUIRE(help[row].rfind(binding.keys + "  ", 0) == 0);
    CHECK(help[row].find(binding.description) == help[0].find(key_table()[0].description));  // one column
    std::size_t begin = 0;
    while (begin < binding.keys.size()) {
      const std::size_t end = std::min(binding.keys.find(' ', begin), binding.keys.size());
      ViewerState state = looking_along_y();
      REQUIRE(handle_key(state, code_of(binding.keys.substr(begin, end - begin)), false) != ViewerAction::kNone);
      ++keys_checked;
      begin = end + 1;
    }
  }
  // 1 2 3, 4, 5, m Tab, f, b, v, , ., i, [ ], Home End, t, T, w a s d e c, + -, l, Backspace, p, r, o,
  // h, q Esc.
  REQUIRE(keys_checked == 3 + 1 + 1 + 2 + 1 + 1 + 1 + 2 + 1 + 2 + 2 + 1 + 1 + 6 + 2 + 1 + 1 + 1 + 1 + 1 + 1 + 2);
  // The mouse after the keys, in the same column.
  REQUIRE(help.size() == key_table().size() + mouse_table().size());
  for (std::size_t row = 0; row < mouse_table().size(); ++row) {
    const std::string& line = help[key_table().size() + row];
    REQUIRE(line.rfind(mouse_table()[row].gesture + "  ", 0) == 0);
    CHECK(line.find(mouse_table()[row].description) == help[0].find(key_table()[0].description));
  }
}

TEST_CASE("Keys: the README's key table lists the key table's rows, in order", "[viewer][keys][readme]") {
  // The README's rows look like "| `1` `2` `3` | what it does |": the first cell's backquoted
  // words, joined by spaces, must be a KeyBinding::keys.
  std::ifstream readme(RAYCAST_SOURCE_DIR "/README.md");
  REQUIRE(readme);
  std::vector<std::string> rows;
  bool in_table = false;
  for (std::string line; std::getline(readme, line);) {
    if (line.rfind("| key | what it does |", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table || line.rfind("|---", 0) == 0) continue;
    if (line.empty() || line[0] != '|') break;
    const std::string cell = line.substr(1, line.find('|', 1) - 1);
    std::string keys;
    for (std::size_t open = cell.find('`'); open != std::string::npos; open = cell.find('`', open)) {
      const std::size_t close = cell.find('`', open + 1);
      keys += (keys.empty() ? "" : " ") + cell.substr(open + 1, close - open - 1);
      open = close + 1;
    }
    rows.push_back(keys);
  }
  std::vector<std::string> expected;
  for (const KeyBinding& binding : key_table()) expected.push_back(binding.keys);
  REQUIRE(rows == expected);
}

// ---- the inspector ----

TEST_CASE("Keys: i turns the inspector on and off, and Esc leaves it when nothing runs", "[viewer][keys][inspect]") {
  ViewerState state = looking_along_y();
  REQUIRE_FALSE(state.inspecting);
  REQUIRE(handle_key(state, 'i', false) == ViewerAction::kInspect);
  REQUIRE(state.inspecting);
  REQUIRE(handle_key(state, 'I', false) == ViewerAction::kInspect);  // upper case as lower
  REQUIRE_FALSE(state.inspecting);
  handle_key(state, 'i', false);
  // Esc cancels what runs first, leaving the inspector on; then it leaves the inspector; then it quits.
  REQUIRE(handle_key(state, kEsc, true) == ViewerAction::kCancel);
  REQUIRE(state.inspecting);
  REQUIRE(handle_key(state, kEsc, false) == ViewerAction::kInspect);
  REQUIRE_FALSE(state.inspecting);
  REQUIRE(handle_key(state, kEsc, false) == ViewerAction::kQuit);
  // q quits, inspecting or not.
  handle_key(state, 'i', false);
  REQUIRE(handle_key(state, 'q', false) == ViewerAction::kQuit);
  CHECK(key_topic('i') == KeyTopic::kInspect);
  CHECK(keys_for(KeyTopic::kInspect) == "i, [ ], Home End");
}

TEST_CASE("Keys: [ and ] step back and forth, never below the first step, and show the inspector",
          "[viewer][keys][inspect]") {
  ViewerState state;
  REQUIRE(handle_key(state, ']', false) == ViewerAction::kInspect);
  REQUIRE(state.inspecting);  // stepping shows the inspector if i hid it
  REQUIRE(state.inspect_step == 1);
  handle_key(state, ']', false);
  REQUIRE(state.inspect_step == 2);
  handle_key(state, '[', false);
  REQUIRE(state.inspect_step == 1);
  for (int i = 0; i < 5; ++i) handle_key(state, '[', false);
  REQUIRE(state.inspect_step == 0);
  // End asks for the last step, whichever the walk's is; ] there does not overflow.
  state.inspecting = false;
  REQUIRE(handle_key(state, kKeyEnd, false) == ViewerAction::kInspect);
  REQUIRE(state.inspecting);
  REQUIRE(state.inspect_step == kLastInspectStep);
  handle_key(state, ']', false);
  REQUIRE(state.inspect_step == kLastInspectStep);
  REQUIRE(handle_key(state, kKeyHome, false) == ViewerAction::kInspect);
  REQUIRE(state.inspect_step == 0);
}

TEST_CASE("Keys: Home and End are special keys, apart from every byte a keyboard sends", "[viewer][keys][inspect]") {
  CHECK(kKeyHome > 255);
  CHECK(kKeyEnd > 255);
  CHECK(key_name(kKeyHome) == "Home");
  CHECK(key_name(kKeyEnd) == "End");
  CHECK(key_topic(kKeyHome) == KeyTopic::kInspect);
  const std::vector<KeyCode> codes = bound_key_codes();
  CHECK(std::count(codes.begin(), codes.end(), kKeyHome) == 1);
  CHECK(std::count(codes.begin(), codes.end(), kKeyEnd) == 1);
  // Every byte, and codes beyond the special keys, leave Home's row alone.
  for (int code = 0; code <= 255; ++code) {
    INFO("code " << code);
    ViewerState state;
    state.inspect_step = 3;
    handle_key(state, code, false);
    CHECK(state.inspect_step != 0);
  }
  ViewerState state;
  CHECK(handle_key(state, kKeyEnd + 1, false) == ViewerAction::kNone);
  CHECK(handle_key(state, -1, false) == ViewerAction::kNone);
}
