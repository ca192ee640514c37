// An image's size in pixels, the largest side allowed anywhere, and the one reader of "WxH"
// (raycast's and raycast_bench's --size).
#pragma once

#include <optional>
#include <string>

namespace raycast {

// Pixels per side, for scene files' `screen` and both programs' --size: 16384^2 already costs
// gigabytes per image.
constexpr int kMaxImageSide = 16384;

struct ImageSize {
  int width = 0;   // pixels
  int height = 0;  // pixels
};

// What a "WxH" text turned out to be: a size, or what was wrong with it, so that each program
// can word its own message.
struct ImageSizeText {
  std::optional<ImageSize> size;  // set when W and H are whole numbers from 1 to kMaxImageSide
  bool has_x = false;             // an 'x' separates W from H; when false, nothing else was looked at
  std::string bad_side;           // when has_x but no size: the first of W and H that is not such a number
};

ImageSizeText parse_image_size(const std::string& text);

}  // namespace raycast
