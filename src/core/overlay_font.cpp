#include "core/overlay_font.h"

// Header-only with static functions; this file uses only one of them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace raycast {

std::string overlay_printable(const std::string& line) {
  static const std::string kEllipsis = "\xe2\x80\xa6";
  static const std::string kMicro = "\xc2\xb5";
  std::string text;
  for (std::size_t i = 0; i < line.size();) {
    const unsigned char c = static_cast<unsigned char>(line[i]);
    if (line.compare(i, kEllipsis.size(), kEllipsis) == 0) {
      text += "...";
      i += kEllipsis.size();
    } else if (line.compare(i, kMicro.size(), kMicro) == 0) {
      text += 'u';  // "us" is how ASCII writes microseconds
      i += kMicro.size();
    } else if (c >= 0x80) {
      // One character of UTF-8 is one "?": its lead byte and the continuation bytes after it
      // (stb_easy_font indexes its table by character - 32, and would read outside it).
      text += '?';
      for (++i; i < line.size() && (static_cast<unsigned char>(line[i]) & 0xC0) == 0x80; ++i) {
      }
    } else {
      text += c == '\t' ? ' ' : c < 32 || c == 127 ? '?' : char(c);
      ++i;
    }
  }
  return text;
}

float overlay_text_width(const std::string& line) {
  std::string text = overlay_printable(line);
  return float(stb_easy_font_width(text.data()));
}

}  // namespace raycast
