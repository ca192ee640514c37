// The overlay laid out: where each piece of text, each dark backing and the colour bar go, in
// window pixels. Plain data, so that the controller can lay the overlay out and the display
// draw it without knowing each other.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scale_bar.h"

namespace raycast {

struct OverlayText {
  float x = 0, y = 0;  // window pixels, y down from the window's top: the text's top-left corner
  std::string text;    // one line, drawn as overlay_printable makes it
};

struct OverlayBox {
  float x = 0, y = 0, width = 0, height = 0;  // window pixels, y down
  bool opaque = false;                        // a strip outside the picture: nothing shows through
};

struct OverlayBar {
  ScaleBar bar;
  float x = 0, y = 0, width = 0, height = 0;  // window pixels, y down: the colours' rectangle
};

struct OverlayLayout {
  float scale = 1;                 // window pixels per font pixel
  std::vector<OverlayBox> boxes;   // drawn first, the text over them
  std::vector<OverlayText> texts;  // positions in window pixels; glyphs drawn scale times larger
  std::optional<OverlayBar> bar;   // the cost image's colour scale, with its tick labels in texts
};

}  // namespace raycast
