// The overlay's font, stb_easy_font, as far as laying text out needs it: what it can draw and
// how wide that is. No GL: the controller lays the overlay out with it, the display draws it.
#pragma once

#include <string>

namespace raycast {

constexpr float kOverlayLineHeight = 12;  // font pixels from one line's top to the next's
constexpr float kOverlayPadding = 4;      // font pixels between a backing's edge and its text

// What the font, which knows printable ASCII only, draws for line: "…" as "...", "µ" as "u",
// any other character outside ASCII as one "?", a tab as a blank.
std::string overlay_printable(const std::string& line);

// The width of line (as overlay_printable makes it) in font pixels.
float overlay_text_width(const std::string& line);

}  // namespace raycast
