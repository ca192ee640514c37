#include <cstdio>
#include <string>

#include "core/file_name_text.h"
#include "core/json_text.h"
#include "render/timing.h"
#include "render/timing_cells.h"

namespace raycast {
namespace {

constexpr int kLabelWidth = 6;    // "sample", the longest row label
constexpr int kColumnWidth = 13;  // "not timed", "embree ms" and any number below ten million ms

std::string padded(const std::string& text, int width, bool left) {
  const std::string blanks(text.size() < std::size_t(width) ? std::size_t(width) - text.size() : 0, ' ');
  return left ? text + blanks : blanks + text;
}

std::string plain_row(const std::vector<std::string>& cells) {
  std::string line = padded(cells.front(), kLabelWidth, true);
  for (std::size_t i = 1; i < cells.size(); ++i) line += " " + padded(cells[i], kColumnWidth, false);
  return line + "\n";
}

// Backslash before each character Markdown could read as markup, so that a scene named
// "my_scene*2.scn" shows as it is.
std::string markdown_escaped(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (std::string("\\`*_[]<>|#").find(c) != std::string::npos) escaped += '\\';
    escaped += c;
  }
  return escaped;
}

std::string markdown_row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& cell : cells) line += " " + cell + " |";
  return line + "\n";
}

}  // namespace

std::string timing_table(const TimingResult& r) {
  const TimingCells cells = timing_cells(r, r.scene);
  std::string text;
  for (const std::string& line : cells.heading) text += line + "\n";
  if (cells.header.empty()) return text;
  text += plain_row(cells.header);
  for (const std::vector<std::string>& row : cells.rows) text += plain_row(row);
  for (const std::string& line : cells.notes) text += line + "\n";
  return text;
}

// Paragraphs, then the table (numbers right-aligned), then the notes as a list: pasted into a
// report, each part stays apart.
std::string timing_markdown(const TimingResult& r) {
  const TimingCells cells = timing_cells(r, markdown_escaped(file_name_text(r.scene)));
  std::string text;
  for (const std::string& line : cells.heading) text += (text.empty() ? "" : "\n") + line + "\n";
  if (cells.header.empty()) return text;
  text += "\n" + markdown_row(cells.header) + "|---|";
  for (std::size_t i = 1; i < cells.header.size(); ++i) text += "---:|";
  text += "\n";
  for (const std::vector<std::string>& row : cells.rows) text += markdown_row(row);
  if (!cells.notes.empty()) text += "\n";
  for (const std::string& line : cells.notes) text += "- " + line + "\n";
  return text;
}

std::string timing_json(const TimingResult& r) {
  Json json;
  json["scene"] = file_name_text(r.scene);
  json["width"] = r.width;
  json["height"] = r.height;
  json["threads"] = r.threads;
  json["passes"] = r.columns.empty() ? std::size_t(0) : r.columns.front().pass_ms.size();
  const bool has_linear = r.find_column(AccelKind::kLinear), has_kdbvh = r.find_column(AccelKind::kKdBvh);
  for (const TimedAccel& column : r.columns) {
    const std::string name = accel_name(column.kind);
    json[name + "_ms"] = column.pass_ms;
    json[name + "_avg_ms"] = column.average_ms();
    json[name + "_median_ms"] = column.median_ms();
    json[name + "_build_ms"] = column.build_ms;
    if (has_linear && column.kind != AccelKind::kLinear) json[name + "_speedup"] = r.speedup(column.kind);
    if (has_kdbvh && column.kind != AccelKind::kLinear && column.kind != AccelKind::kKdBvh)
      json[name + "_vs_kdbvh"] = r.speedup_over_kdbvh(column.kind);
  }
  return json_text(json);
}

std::string timing_summary(const TimingResult& r) {
  std::string text = "timing:";
  char part[96];
  for (const TimedAccel& column : r.columns) {
    if (column.skipped) continue;
    const char* separator = text.back() == ':' ? " " : ", ";
    if (column.kind != AccelKind::kLinear && r.timed(AccelKind::kLinear))
      std::snprintf(part, sizeof part, "%s%s %.1f ms (%.1fx)", separator, accel_name(column.kind).c_str(),
                    column.average_ms(), r.speedup(column.kind));
    else
      std::snprintf(part, sizeof part, "%s%s %.1f ms", separator, accel_name(column.kind).c_str(), column.average_ms());
    text += part;
  }
  return text;
}

}  // namespace raycast
