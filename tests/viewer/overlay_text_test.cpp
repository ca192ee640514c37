// The overlay's lines as its font draws them, and that they fit the default scene's 400-pixel
// window: measured by the display's own overlay_width, at the font's own size, which is what a
// window that narrow uses.
#include <catch2/catch.hpp>

#include "accel/accel_kinds.h"
#include "gl/display.h"
#include "viewer/box_lines.h"
#include "viewer/overlay_text.h"

using namespace raycast;

namespace {

constexpr int kWindowWidth = 400;  // scenes/testscene.scn's screen

void check_fits(const std::vector<std::string>& lines, bool with_bar) {
  for (const std::string& line : lines) {
    INFO(line);
    CHECK(overlay_width({line}, with_bar) <= kWindowWidth);
  }
}

}  // namespace

TEST_CASE("Overlay text: the font's ASCII only, an ellipsis as three dots, any other character as one ?", "[overlay]") {
  CHECK(overlay_printable("rendering\xe2\x80\xa6") == "rendering...");
  CHECK(overlay_printable("caf\xc3\xa9 \xe2\x80\x94 x") == "caf? ? x");  // two- and three-byte characters
  CHECK(overlay_printable("a\tb\x01") == "a b?");
  CHECK(overlay_printable("\xe2\x80") == "?");  // a character cut short
  CHECK(overlay_printable("plain [4]") == "plain [4]");
}

TEST_CASE("Overlay text: the width grows with the longest line, and leaves room for the bar's labels", "[overlay]") {
  // The checks below mean something only if the measure does.
  CHECK(overlay_width({"abcdefghij"}, false) > overlay_width({"abcde"}, false));
  CHECK(overlay_width({"abcde", "abcdefghij"}, false) == overlay_width({"abcdefghij"}, false));
  CHECK(overlay_width({std::string(80, 'm')}, false) > kWindowWidth);
  CHECK(overlay_width({"a"}, true) > overlay_width({"a"}, false));
}

TEST_CASE("Overlay text: every setting line and every cost line fits a 400-pixel window", "[overlay]") {
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    ViewerState state;
    state.accel = info.kind;
    state.move_step = 0.125;
    check_fits(overlay_lines("testscene.scn", state, 1234.5, 1.25e6, ""), false);
    check_fits(overlay_lines("testscene.scn", state, 0, 0, ""), false);  // still rendering
    // The largest numbers the default scene gives: the linear list's 81,006 tests per ray, and
    // a ray's time at the top of the time scale.
    CostSummary cost;
    cost.box_tests_mean = 76.9;
    cost.shape_tests_mean = 81006;
    cost.tests_max = 81006;
    cost.ns_mean = 471000;
    cost.ns_max = 1e6;
    for (CostView view : {CostView::kTests, CostView::kTime}) {
      check_fits(cost_overlay_lines(info.name, info.kind != AccelKind::kEmbree, view, cost), true);
      check_fits(cost_overlay_lines(info.name, info.kind != AccelKind::kEmbree, view, std::nullopt), true);
    }
    ShownBoxes boxes;
    boxes.levels = 16;
    boxes.level = 16;
    boxes.leaves = true;
    boxes.boxes.resize(12345);
    check_fits({boxes_line(info.name, boxes), boxes_line(info.name, ShownBoxes{})}, false);
  }
}
