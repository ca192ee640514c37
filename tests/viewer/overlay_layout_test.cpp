// The overlay laid out for a window: every piece of text inside the window at 200x150, 400x300
// and 800x600, whatever the mode, with the key list on or off and with long status lines;
// wrapping at blanks; the key list's columns in pixels; its pages; the cost strip under the
// picture. Widths are the font's own (stb_easy_font_width), the measure the display draws by.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <vector>

#include "core/overlay_font.h"
#include "session_support.h"
#include "viewer/key_table.h"
#include "viewer/overlay_layout.h"
#include "viewer/overlay_text.h"
#include "viewer/viewer.h"

using namespace raycast;
using namespace raycast::session_support;

namespace {

struct WindowSize {
  int width, height;
};
constexpr WindowSize kWindowSizes[] = {{200, 150}, {400, 300}, {800, 600}};

// The timing's result and a failed reload's error, as long as they come.
const std::string kLongTiming =
    "timing done: linear 2400.1 ms, kdbvh 35.2 ms (68.2x), bvh 30.1 ms (79.7x), embree 12.3 ms (195.1x); "
    "the table is in the terminal";
const std::string kLongError =
    "reload failed: /home/student/course/raycast/scenes/a_rather_long_folder_name/testscene.scn:12: expected "
    "'sphere X Y Z R' with four numbers, found 'sphere 1 2' (two numbers); keeping the old scene";

std::vector<std::pair<std::string, std::string>> help_entries() {
  std::vector<std::pair<std::string, std::string>> entries;
  for (const KeyBinding& binding : key_table()) entries.emplace_back(binding.keys, binding.description);
  for (const MouseBinding& binding : mouse_table()) entries.emplace_back(binding.gesture, binding.description);
  return entries;
}

// Every text, box and the bar of layout inside a window width x height; every text over the
// picture inside its picture_height rows.
void check_inside(const OverlayLayout& layout, int width, int picture_height, int height) {
  REQUIRE(layout.scale >= 1);
  for (const OverlayText& text : layout.texts) {
    INFO("\"" << text.text << "\" at " << text.x << ", " << text.y << " in " << width << "x" << height);
    CHECK(text.x >= 0);
    CHECK(text.y >= 0);
    CHECK(text.x + layout.scale * overlay_text_width(text.text) <= float(width));
    CHECK(text.y + layout.scale * kOverlayLineHeight <= float(height));
    if (text.y < float(picture_height)) CHECK(text.y + layout.scale * kOverlayLineHeight <= float(picture_height));
  }
  for (const OverlayBox& box : layout.boxes) {
    CHECK(box.x >= 0);
    CHECK(box.x + box.width <= float(width));
    CHECK(box.y + box.height <= float(height));
  }
  if (layout.bar) CHECK(layout.bar->x + layout.bar->width <= float(width));
}

// Every page of content's key list inside the window.
void check_every_page(OverlayContent content, int width, int height) {
  const int strip = content.bar ? cost_strip_height(width) : 0;
  const int pages = std::max(1, lay_out_overlay(content, width, height).help_pages);
  for (content.help_page = 0; content.help_page < pages; ++content.help_page)
    check_inside(lay_out_overlay(content, width, height).layout, width, height, height + strip);
}

}  // namespace

TEST_CASE("Overlay layout: a wrapped line's rows fit, break at blanks and keep every word in order", "[overlay]") {
  const float width = 150;
  const std::vector<std::string> rows = wrap_text(kLongError, width);
  REQUIRE(rows.size() > 3);
  std::string joined;
  for (const std::string& row : rows) {
    INFO(row);
    CHECK(overlay_text_width(row) <= width);
    joined += (joined.empty() ? "" : " ") + row.substr(row.rfind("  ", 0) == 0 ? 2 : 0);
  }
  // Only the path, wider than a row, is cut inside a word: elsewhere the words come back whole.
  CHECK(joined.find("keeping the old scene") != std::string::npos);
  CHECK(joined.find("expected 'sphere X Y Z R' with four numbers") != std::string::npos);
  CHECK(wrap_text("short line", width) == std::vector<std::string>{"short line"});
  CHECK(wrap_text("mode  depth  [1 2 3]", width) == std::vector<std::string>{"mode  depth  [1 2 3]"});
  CHECK(wrap_text("", width).empty());
}

TEST_CASE("Overlay layout: a shortened line ends in three dots and fits", "[overlay]") {
  const std::string shortened = shorten_text(kLongTiming, 100);
  CHECK(overlay_text_width(shortened) <= 100);
  CHECK(shortened.size() > 3);
  CHECK(shortened.substr(shortened.size() - 3) == "...");
  CHECK(shorten_text("fits", 100) == "fits");
}

TEST_CASE("Overlay layout: the key list's descriptions start at one pixel column, right of the widest keys",
          "[overlay]") {
  OverlayContent content;
  content.help = help_entries();
  const OverlayLayout layout = lay_out_overlay(content, 800, 600).layout;
  float keys_right = 0, description_x = -1;
  int descriptions = 0;
  for (const OverlayText& text : layout.texts)
    for (const auto& [keys, description] : content.help) {
      if (text.text == keys) keys_right = std::max(keys_right, text.x + layout.scale * overlay_text_width(keys));
      if (description.rfind(text.text, 0) == 0 && text.text.size() > 8) {
        if (description_x < 0) description_x = text.x;
        CHECK(text.x == description_x);  // one column, in pixels, whatever the keys' widths
        ++descriptions;
      }
    }
  CHECK(descriptions >= int(content.help.size()));
  CHECK(description_x > keys_right);
}

TEST_CASE("Overlay layout: a key list too long for the window goes into pages, each one h further", "[overlay]") {
  OverlayContent content;
  content.lines = {"testscene.scn"};
  content.help = help_entries();
  const int pages = lay_out_overlay(content, 200, 150).help_pages;
  REQUIRE(pages > 1);
  // Every entry's keys are on exactly one page.
  std::vector<int> seen(content.help.size(), 0);
  for (content.help_page = 0; content.help_page < pages; ++content.help_page) {
    const OverlayLayout layout = lay_out_overlay(content, 200, 150).layout;
    bool says_page = false;
    for (const OverlayText& text : layout.texts) {
      says_page = says_page || text.text.rfind("keys, page " + std::to_string(content.help_page + 1) + " of ", 0) == 0;
      for (std::size_t i = 0; i < content.help.size(); ++i) seen[i] += text.text == content.help[i].first;
    }
    CHECK(says_page);
  }
  for (std::size_t i = 0; i < seen.size(); ++i) {
    INFO(content.help[i].first);
    CHECK(seen[i] == 1);
  }
  // Wide and tall enough, it is one page.
  CHECK(lay_out_overlay(content, 1600, 1200).help_pages == 1);
}

TEST_CASE("Overlay layout: the cost strip lies under the picture, as tall for a width whatever it holds",
          "[overlay][cost]") {
  OverlayContent content;
  content.lines = {"testscene.scn"};
  content.bar = cost_scale_bar(CostView::kTests);
  content.strip_lines = {"measuring every ray"};
  const OverlayLayout short_strip = lay_out_overlay(content, 400, 300).layout;
  content.strip_lines = {kLongTiming, kLongError};
  const OverlayLayout long_strip = lay_out_overlay(content, 400, 300).layout;
  REQUIRE(short_strip.bar);
  CHECK(short_strip.bar->y >= 300);
  for (const OverlayLayout* layout : {&short_strip, &long_strip}) {
    check_inside(*layout, 400, 300, 300 + cost_strip_height(400));
    const auto strip =
        std::find_if(layout->boxes.begin(), layout->boxes.end(), [](const OverlayBox& b) { return b.opaque; });
    REQUIRE(strip != layout->boxes.end());
    CHECK(strip->y == 300);
    CHECK(strip->height == float(cost_strip_height(400)));
  }
}

TEST_CASE("Overlay layout: a strip cut short ends after a whole word, never inside a number", "[overlay][cost]") {
  OverlayContent content;
  content.bar = cost_scale_bar(CostView::kTests);
  // Eleven words of seven digits: far more rows than the strip holds at 200 pixels.
  std::string numbers;
  for (int i = 0; i < 11 * kStripTextRows; ++i) numbers += (i ? " " : "") + std::to_string(1234567 + i);
  content.strip_lines = {numbers};
  const OverlayLayout layout = lay_out_overlay(content, 200, 150).layout;
  std::vector<std::string> cut;
  for (const OverlayText& text : layout.texts)
    if (text.text.size() > 3 && text.text.compare(text.text.size() - 3, 3, "...") == 0) cut.push_back(text.text);
  REQUIRE(cut.size() == 1);
  INFO(cut[0]);
  std::string kept = cut[0].substr(0, cut[0].size() - 3);
  kept.erase(0, kept.find_first_not_of(' '));  // a continuing row is indented
  // What is left before the dots is whole words of the line, the last one complete.
  CHECK(numbers.find(kept) != std::string::npos);
  CHECK(kept.size() >= 7);
  CHECK(kept.back() != ' ');
  CHECK(numbers[numbers.find(kept) + kept.size()] == ' ');
}

TEST_CASE("Overlay layout: every line fits at 200x150, 400x300 and 800x600, in every mode, help on and off",
          "[overlay]") {
  CostSummary cost;
  cost.box_tests_mean = 76.9;
  cost.shape_tests_mean = 81006;
  cost.tests_max = 81006;
  cost.ns_mean = 471000;
  cost.ns_max = 4667973;
  cost.ns_p999 = 2100;
  for (const WindowSize size : kWindowSizes)
    for (ImageMode mode : kViewModes)
      for (const std::string& status : {std::string(), kLongTiming, kLongError})
        for (bool help : {false, true}) {
          INFO(size.width << "x" << size.height << ", " << image_mode_name(mode) << ", help " << help << ", "
                          << status);
          ViewerState state;
          state.mode = mode;
          state.help = help;
          state.move_step = 0.125;
          OverlayContent content;
          content.lines = overlay_lines("a_scene_with_a_long_name.scn", state, 1234.5, 1.25e6, status);
          content.lines.push_back("watching a_scene_with_a_long_name.scn and its 12 meshes: a save reloads it");
          if (mode == ImageMode::kCost) {
            const CostColours colours = cost_colours(CostView::kTime, CostScaleKind::kFrame, &cost);
            content.bar = cost_scale_bar(CostView::kTime, colours);
            content.strip_lines =
                cost_overlay_lines("embree", false, CostView::kTime, CostScaleKind::kFrame, colours, cost);
            content.strip_lines.push_back(cost_pass_line(465.2));
          }
          if (help) content.help = help_entries();
          check_every_page(content, size.width, size.height);
        }
}

TEST_CASE("Overlay layout: the window's own overlay fits it at every size, mode and page of keys",
          "[overlay][viewer]") {
  for (const WindowSize size : kWindowSizes) {
    SmallViewer session("fits_" + std::to_string(size.width));
    Viewer& v = session.v;
    v.resize(size.width, size.height);
    tick_until_idle(v, session.now);
    for (ImageMode mode : kViewModes) {
      v.key(mode_key(mode));
      tick_until_idle(v, session.now);
      for (int press = 0; press < 20 && (press == 0 || v.state().help); ++press) {
        const ViewerView view = v.view();
        INFO(size.width << "x" << size.height << ", " << image_mode_name(mode) << ", page " << v.state().help_page);
        CHECK(view.width == size.width);
        // The cost view's strip grows the window under the picture, which keeps its size.
        CHECK(view.picture_height == size.height);
        CHECK(view.height == size.height + (mode == ImageMode::kCost ? cost_strip_height(size.width) : 0));
        check_inside(view.layout, view.width, view.picture_height, view.height);
        v.key('h');
      }
      CHECK_FALSE(v.state().help);  // the last page's h hides the keys
    }
    // The long status lines the window really makes: the timing's result, a failed reload's error.
    v.key('t');
    tick_until_idle(v, session.now);
    const std::string timing = v.status();
    std::ofstream(session.folder.path / "small.scn") << "screen 64 48\ncamera 0 0 10 0.5\nsphere 0 0\n";
    v.key('r');
    tick_until_idle(v, session.now);
    const std::string error = v.status();
    CHECK(overlay_text_width(timing) > 200);  // long enough to need wrapping at 200x150
    CHECK(overlay_text_width(error) > 200);
    for (ImageMode mode : kViewModes) {
      v.key(mode_key(mode));
      const ViewerView view = v.view();
      INFO(size.width << "x" << size.height << ", " << image_mode_name(mode) << ", status " << error);
      check_inside(view.layout, view.width, view.picture_height, view.height);
    }
    // The inspector's lines too: the walk's summary and its step's line are long.
    v.inspect(size.width / 2, size.height / 2);
    for (ImageMode mode : kViewModes) {
      v.key(mode_key(mode));
      tick_until_idle(v, session.now);
      const ViewerView view = v.view();
      INFO(size.width << "x" << size.height << ", " << image_mode_name(mode) << ", inspecting");
      REQUIRE(view.inspection);
      check_inside(view.layout, view.width, view.picture_height, view.height);
    }
  }
}
