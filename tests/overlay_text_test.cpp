// The overlay's lines fit the default scene's 400-pixel-wide window: measured with the font the
// display draws them in (stb_easy_font), at its own size, which is what a 400-pixel window uses.
#include <catch2/catch.hpp>

#include <stb/stb_easy_font.h>

#include "accel/accel_kinds.h"
#include "viewer/box_lines.h"
#include "viewer/overlay_text.h"

using namespace raycast;

namespace {

constexpr int kWindowWidth = 400;  // scenes/testscene.scn's screen
constexpr int kPadding = 4;        // font pixels each side of the text (src/gl/display.cpp)

int text_width(const std::string& line) { return stb_easy_font_width(const_cast<char*>(line.c_str())); }

void check_fits(const std::vector<std::string>& lines) {
  for (const std::string& line : lines) {
    INFO(line);
    CHECK(text_width(line) + 2 * kPadding <= kWindowWidth);
  }
}

}  // namespace

TEST_CASE("Overlay text: the font measures a longer line wider", "[overlay]") {
  // The check below means something only if the measure does.
  CHECK(text_width("abcdefghij") > text_width("abcde"));
  CHECK(text_width(std::string(80, 'm')) > kWindowWidth);
}

TEST_CASE("Overlay text: every setting line and every cost line fits a 400-pixel window", "[overlay]") {
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    ViewerState state;
    state.accel = info.kind;
    state.move_step = 0.125;
    check_fits(overlay_lines("testscene.scn", state, 1234.5, 1.25e6, ""));
    // The largest numbers the default scene gives: the linear list's 81,006 tests per ray, and
    // a ray's time at the top of the time scale.
    CostSummary cost;
    cost.box_tests_mean = 76.9;
    cost.shape_tests_mean = 81006;
    cost.tests_max = 81006;
    cost.ns_mean = 471000;
    cost.ns_max = 1e6;
    for (CostView view : {CostView::kTests, CostView::kTime}) {
      check_fits(cost_overlay_lines(info.name, info.kind != AccelKind::kEmbree, view, cost));
      check_fits(cost_overlay_lines(info.name, info.kind != AccelKind::kEmbree, view, std::nullopt));
    }
    ShownBoxes boxes;
    boxes.levels = 16;
    boxes.level = 16;
    boxes.leaves = true;
    boxes.boxes.resize(12345);
    check_fits({boxes_line(info.name, boxes), boxes_line(info.name, ShownBoxes{})});
  }
}
