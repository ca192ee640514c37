#include "viewer/overlay_layout.h"

#include <algorithm>
#include <cmath>

#include "core/overlay_font.h"

namespace raycast {
namespace {

constexpr int kDoubleFontWidth = 1000;           // window pixels from which the font is drawn twice its size
constexpr float kColumnGap = 8;                  // font pixels between the keys and what they do
constexpr float kMinDescriptionWidth = 90;       // font pixels: narrower, a key's text goes under it
constexpr float kMinTwoColumnDescription = 200;  // font pixels a description needs before two columns are worth it
constexpr float kHelpColumnGap = 16;             // font pixels between two columns of keys
constexpr int kMinHelpRows = 6;                  // fewer rows free under the settings: the keys take the whole box
constexpr float kBarHeight = 10;                 // font pixels of the colour bar
constexpr float kBarLabelGap = 4;                // font pixels between two tick labels at least
constexpr const char* kEllipsis = "...";

// One piece of text at (x, row) in font pixels and rows from the top-left of a box's text.
struct Piece {
  float x = 0;
  int row = 0;
  std::string text;
};

// A key list entry (or a setting line): its pieces and how many rows it takes.
struct Block {
  std::vector<Piece> pieces;
  int rows = 0;
};

std::string cut_to_width(const std::string& text, float width) {
  std::size_t length = text.size();
  while (length > 0 && overlay_text_width(text.substr(0, length)) > width) --length;
  return text.substr(0, length);
}

Block wrapped_block(const std::string& line, float x, float width) {
  Block block;
  for (const std::string& row : wrap_text(line, width)) block.pieces.push_back({x, block.rows++, row});
  return block;
}

// A key list entry: the keys in a column as wide as the widest keys, what they do beside them,
// wrapped; in a column too narrow for both, what they do under the keys, indented.
Block help_block(const std::pair<std::string, std::string>& entry, float keys_width, float column_width) {
  const float description_width = column_width - keys_width;
  const bool beside = description_width >= kMinDescriptionWidth;
  Block block;
  if (beside) {
    block = wrapped_block(entry.second, keys_width, description_width);
  } else {
    block = wrapped_block(entry.second, kColumnGap, column_width - kColumnGap);
    for (Piece& piece : block.pieces) ++piece.row;
    ++block.rows;
  }
  block.pieces.push_back({0, 0, shorten_text(entry.first, beside ? keys_width - kColumnGap : column_width)});
  block.rows = std::max(block.rows, 1);
  return block;
}

// A row ending in "..." after its last whole word that leaves room for the dots: cut inside a
// word, "max 3731" would read as "max 373...", another number.
std::string ended_row(std::string text, float width) {
  while (overlay_text_width(text + kEllipsis) > width) {
    const std::size_t blank = text.find_last_of(' ');
    if (blank == std::string::npos || blank == 0) return shorten_text(text + kEllipsis, width);
    text.erase(blank);
  }
  return text + kEllipsis;
}

// A block cut to its first rows rows, the last of them ending in "...".
void cut_block(Block& block, int rows, float width) {
  if (block.rows <= rows) return;
  block.pieces.erase(
      std::remove_if(block.pieces.begin(), block.pieces.end(), [&](const Piece& piece) { return piece.row >= rows; }),
      block.pieces.end());
  for (Piece& piece : block.pieces)
    if (piece.row == rows - 1) piece.text = ended_row(piece.text, width - piece.x);
  block.rows = rows;
}

// The key list in pages of columns of rows_per_column rows: each page's pieces, its rows from 0.
std::vector<std::vector<Piece>> help_pages(const std::vector<std::pair<std::string, std::string>>& help, float width,
                                           int rows_per_column) {
  float keys_width = 0;
  for (const auto& entry : help) keys_width = std::max(keys_width, overlay_text_width(entry.first) + kColumnGap);
  const int columns = width >= 2 * (keys_width + kMinTwoColumnDescription) + kHelpColumnGap ? 2 : 1;
  const float column_width = (width - float(columns - 1) * kHelpColumnGap) / float(columns);
  std::vector<std::vector<Piece>> pages(1);
  int column = 0, row = 0;
  for (const auto& entry : help) {
    Block block = help_block(entry, keys_width, column_width);
    cut_block(block, rows_per_column, column_width);
    if (row > 0 && row + block.rows > rows_per_column) {
      row = 0;
      if (++column == columns) {
        column = 0;
        pages.emplace_back();
      }
    }
    for (Piece piece : block.pieces)
      pages.back().push_back({piece.x + float(column) * (column_width + kHelpColumnGap), row + piece.row, piece.text});
    row += block.rows;
  }
  return pages;
}

// The line heading the key list: which page, and what h does next.
std::string page_line(int page, int pages) {
  if (pages == 1) return "keys: h hides them";
  return "keys, page " + std::to_string(page + 1) + " of " + std::to_string(pages) +
         (page + 1 < pages ? ": h shows the next" : ": h hides them");
}

// The box of pieces (font pixels, rows) with its top-left corner at the window's, scaled.
void add_box(OverlayLayout& layout, const std::vector<Piece>& pieces, int rows) {
  if (pieces.empty()) return;
  const float s = layout.scale;
  float right = 0;
  for (const Piece& piece : pieces) {
    right = std::max(right, piece.x + overlay_text_width(piece.text));
    layout.texts.push_back(
        {s * (kOverlayPadding + piece.x), s * (kOverlayPadding + float(piece.row) * kOverlayLineHeight), piece.text});
  }
  layout.boxes.push_back(
      {0, 0, s * (right + 2 * kOverlayPadding), s * (float(rows) * kOverlayLineHeight + 2 * kOverlayPadding), false});
}

}  // namespace

std::vector<std::string> wrap_text(const std::string& line, float width) {
  const std::string text = overlay_printable(line);
  std::vector<std::string> rows;
  std::string row;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    std::string word = text.substr(start, end - start);
    start = end + 1;
    const std::string joined = row + (row.empty() || row == "  " ? "" : " ") + word;
    if (overlay_text_width(joined) <= width) {
      row = joined;
      continue;
    }
    const bool continuing = !rows.empty() || !row.empty();
    if (!row.empty() && row != "  ") rows.push_back(row);
    row = continuing ? "  " : "";  // a row that continues a line starts indented
    // A word wider than a whole row is cut into rows of what fits.
    while (overlay_text_width(row + word) > width) {
      const std::string fits = cut_to_width(row + word, width);
      if (fits.size() <= row.size()) return rows;  // not even one character fits
      word = word.substr(fits.size() - row.size());
      rows.push_back(fits);
    }
    row += word;
  }
  if (!row.empty() && row != "  ") rows.push_back(row);
  return rows;
}

std::string shorten_text(const std::string& line, float width) {
  const std::string text = overlay_printable(line);
  if (overlay_text_width(text) <= width) return text;
  return cut_to_width(text, width - overlay_text_width(kEllipsis)) + kEllipsis;
}

float overlay_scale(int window_width) { return window_width >= kDoubleFontWidth ? 2.0f : 1.0f; }

int cost_strip_height(int window_width) {
  const float rows = 1 + kStripTextRows;  // the bar's labels, then the text
  return int(
      std::ceil(overlay_scale(window_width) * (2 * kOverlayPadding + kBarHeight + 2 + rows * kOverlayLineHeight)));
}

namespace {

// The cost strip under the picture: opaque, the colour bar across it, its tick labels (any
// that would run into the one before left out), then the lines, cut to the strip's rows.
void lay_out_strip(OverlayLayout& layout, const OverlayContent& content, int width, int picture_height) {
  const float s = layout.scale;
  const float text_width = float(width) / s - 2 * kOverlayPadding;
  const float top = float(picture_height) / s + kOverlayPadding;  // font pixels
  layout.boxes.push_back({0, float(picture_height), float(width), float(cost_strip_height(width)), true});
  float label_top = top;
  if (content.bar) {
    layout.bar = OverlayBar{*content.bar, s * kOverlayPadding, s * top, s * text_width, s * kBarHeight};
    label_top = top + kBarHeight + 2;
    float free_from = 0;
    for (const auto& [position, label] : content.bar->ticks) {
      const float label_width = overlay_text_width(label);
      const float x = std::clamp(kOverlayPadding + position * text_width - label_width / 2, kOverlayPadding,
                                 kOverlayPadding + text_width - label_width);
      if (x < free_from) continue;
      layout.texts.push_back({s * x, s * label_top, overlay_printable(label)});
      free_from = x + label_width + kBarLabelGap;
    }
  }
  Block block;
  for (const std::string& line : content.strip_lines)
    for (const std::string& row : wrap_text(line, text_width)) block.pieces.push_back({0, block.rows++, row});
  cut_block(block, kStripTextRows, text_width);
  const float rows_top = label_top + kOverlayLineHeight;
  for (const Piece& piece : block.pieces)
    layout.texts.push_back(
        {s * (kOverlayPadding + piece.x), s * (rows_top + float(piece.row) * kOverlayLineHeight), piece.text});
}

}  // namespace

OverlayFit lay_out_overlay(const OverlayContent& content, int width, int picture_height) {
  OverlayFit fit;
  fit.layout.scale = overlay_scale(width);
  const float s = fit.layout.scale;
  const float text_width = float(width) / s - 2 * kOverlayPadding;
  const int rows_fit = int((float(picture_height) / s - 2 * kOverlayPadding) / kOverlayLineHeight);
  if (content.bar || !content.strip_lines.empty()) lay_out_strip(fit.layout, content, width, picture_height);
  if (rows_fit <= 0 || text_width <= 0) return fit;

  Block top;
  for (const std::string& line : content.lines)
    for (const std::string& row : wrap_text(line, text_width)) top.pieces.push_back({0, top.rows++, row});
  std::vector<Piece> pieces;
  int rows = std::min(top.rows, rows_fit);
  if (!content.help.empty()) {
    // The key list under the settings, or alone where they leave it too little room.
    const bool alone = rows_fit - top.rows - 1 < kMinHelpRows;
    const int first_row = alone ? 0 : top.rows;
    const int help_rows = rows_fit - first_row - 1;
    if (help_rows > 0) {
      const std::vector<std::vector<Piece>> pages = help_pages(content.help, text_width, help_rows);
      fit.help_pages = int(pages.size());
      const int page = std::clamp(content.help_page, 0, fit.help_pages - 1);
      pieces.push_back({0, first_row, shorten_text(page_line(page, fit.help_pages), text_width)});
      int last_row = first_row;
      for (const Piece& piece : pages[std::size_t(page)]) {
        pieces.push_back({piece.x, first_row + 1 + piece.row, piece.text});
        last_row = std::max(last_row, first_row + 1 + piece.row);
      }
      if (alone) top.pieces.clear();
      rows = last_row + 1;
    }
  }
  cut_block(top, rows_fit, text_width);
  pieces.insert(pieces.begin(), top.pieces.begin(), top.pieces.end());
  add_box(fit.layout, pieces, std::max(rows, top.pieces.empty() ? 0 : top.rows));
  return fit;
}

}  // namespace raycast
