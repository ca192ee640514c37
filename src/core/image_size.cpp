#include "core/image_size.h"

#include "core/parse_number.h"

namespace raycast {

ImageSizeText parse_image_size(const std::string& text) {
  ImageSizeText parsed;
  const std::size_t x = text.find('x');
  if (x == std::string::npos) return parsed;
  parsed.has_x = true;
  const std::string width = text.substr(0, x), height = text.substr(x + 1);
  const std::optional<long long> w = parse_whole_number(width, 1, kMaxImageSide);
  const std::optional<long long> h = parse_whole_number(height, 1, kMaxImageSide);
  if (!w)
    parsed.bad_side = width;
  else if (!h)
    parsed.bad_side = height;
  else
    parsed.size = ImageSize{int(*w), int(*h)};
  return parsed;
}

}  // namespace raycast
