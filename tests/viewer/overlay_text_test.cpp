// The overlay's lines, and that each fits the default scene's 400-pixel window on one row
// (overlay_layout_test.cpp checks that longer ones wrap to fit any window).
#include <catch2/catch.hpp>

#include "accel/accel_kinds.h"
#include "core/overlay_font.h"
#include "viewer/box_lines.h"
#include "viewer/overlay_text.h"

using namespace raycast;

namespace {

constexpr int kWindowWidth = 400;  // scenes/testscene.scn's screen

void check_fits(const std::vector<std::string>& lines) {
  for (const std::string& line : lines) {
    INFO(line);
    CHECK(overlay_text_width(line) + 2 * kOverlayPadding <= kWindowWidth);
  }
}

}  // namespace

TEST_CASE("Overlay text: every setting line and every cost line fits a 400-pixel window", "[overlay]") {
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    ViewerState state;
    state.accel = info.kind;
    state.move_step = 0.125;
    check_fits(overlay_lines("testscene.scn", state, 1234.5, 1.25e6, ""));
    check_fits(overlay_lines("testscene.scn", state, 0, 0, ""));  // still rendering
    // The largest numbers the default scene gives: the linear list's 81,006 tests per ray, and
    // a ray's time at the top of the time scale.
    CostSummary cost;
    cost.box_tests_mean = 76.9;
    cost.shape_tests_mean = 81006;
    cost.tests_max = 81006;
    cost.ns_mean = 471000;
    cost.ns_max = 1e6;
    cost.ns_p999 = 2100;
    for (CostView view : {CostView::kTests, CostView::kTime})
      for (CostScaleKind kind : {CostScaleKind::kFixed, CostScaleKind::kFrame}) {
        const CostColours colours = cost_colours(view, kind, &cost);
        check_fits(cost_overlay_lines(info.name, info.kind != AccelKind::kEmbree, view, kind, colours, cost));
        check_fits(cost_overlay_lines(info.name, info.kind != AccelKind::kEmbree, view, kind, colours, std::nullopt));
      }
    check_fits({cost_pass_line(4651.5)});
    ShownBoxes boxes;
    boxes.levels = 16;
    boxes.level = 16;
    boxes.leaves = true;
    boxes.boxes.resize(12345);
    check_fits({boxes_line(info.name, boxes), boxes_line(info.name, ShownBoxes{})});
  }
}
