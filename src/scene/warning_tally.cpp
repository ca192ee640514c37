#include "scene/warning_tally.h"

namespace raycast {

void LineTally::add(std::size_t line) {
  if (line != last_line) {
    last_line = line;
    ++line_count;
    if (lines.size() < kListedLines) lines.push_back(line);
  }
  ++count;
}

std::string LineTally::line_list() const {
  std::string text;
  for (std::size_t i = 0; i < lines.size(); ++i) text += (i ? "," : "") + std::to_string(lines[i]);
  return line_count > lines.size() ? text + ",..." : text;
}

void GroupedWarnings::add(const std::string& file, std::size_t line, const std::string& kind,
                          const std::string& message) {
  Group& group = groups_[kind];
  if (group.tally.count == 0) {
    group.tally.warning = out_.size();
    out_.emplace_back();
    group.first = message;
  }
  group.tally.add(line);
  const std::size_t more = group.tally.line_count - 1;
  out_[group.tally.warning] =
      file + ":" + group.tally.line_list() + ": " + group.first +
      (more == 0 ? "" : " (and the like on " + std::to_string(more) + (more == 1 ? " more line)" : " more lines)"));
}

}  // namespace raycast
