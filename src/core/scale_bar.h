// A colour scale as the overlay draws it under its text (the cost image's): plain data, so
// that the renderer can describe it and the display can draw it without knowing each other.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace raycast {

struct ScaleBar {
  std::vector<std::array<std::uint8_t, 3>> colours;  // left to right, in equal steps
  std::vector<std::pair<float, std::string>> ticks;  // a position in [0, 1] along the bar, and its label
};

}  // namespace raycast
