// The overlay laid out in pixels for a window's size: lines too long for it wrap at blanks (a
// word wider than the window is cut), the key list goes into two columns where there is room
// and into pages where there is not, and the cost view's colour bar and lines go into a strip
// under the picture, so that they never cover it. Measured with the font's own widths
// (core/overlay_font.h): the font is proportional, so columns are made of pixels, not blanks.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/overlay_layout.h"
#include "core/scale_bar.h"

namespace raycast {

constexpr int kStripTextRows = 4;  // the cost strip's lines of text under its bar: its height is fixed

// What the overlay holds, before it is laid out.
struct OverlayContent {
  std::vector<std::string> lines;                         // top left, over the picture
  std::vector<std::pair<std::string, std::string>> help;  // keys and what they do; empty: not shown
  int help_page = 0;                                      // the page of the key list shown, from 0
  std::vector<std::string> strip_lines;                   // the cost view's lines, under the picture
  std::optional<ScaleBar> bar;                            // the cost view's colour bar, in the strip
};

struct OverlayFit {
  OverlayLayout layout;
  int help_pages = 0;  // the pages the key list took (0 without it)
};

// Window pixels per font pixel: twice the font's size where the window is wide enough for it.
float overlay_scale(int window_width);

// The height in window pixels of the cost strip under the picture in a window that wide: fixed
// for a width, so that the window does not change size as the strip's text does.
int cost_strip_height(int window_width);

// content laid out over a picture width x picture_height pixels, with the strip (if content has
// a bar or strip lines) under it, from picture_height to picture_height + cost_strip_height.
OverlayFit lay_out_overlay(const OverlayContent& content, int width, int picture_height);

// line as the font draws it, in rows at most width font pixels wide, broken at blanks; a word
// wider than a row is cut. Rows after the first are indented by two blanks.
std::vector<std::string> wrap_text(const std::string& line, float width);

// line as the font draws it, cut to at most width font pixels and ending in "..." if it was cut.
std::string shorten_text(const std::string& line, float width);

}  // namespace raycast
