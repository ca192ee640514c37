// A timing's table as cells: the one layout that the plain table and the Markdown table both
// print, so that the two cannot disagree on a column or a row.
#pragma once

#include <string>
#include <vector>

#include "render/timing.h"

namespace raycast {

struct TimingCells {
  std::vector<std::string> heading;            // lines above the table: scene and size, then partial
  std::vector<std::string> header;             // "pass", then one "NAME ms" per column
  std::vector<std::vector<std::string>> rows;  // each: its label, then one cell per column
  std::vector<std::string> notes;              // lines below: what the estimate rows are, skips, speed-ups
};

// scene_name: the scene as the caller prints it (the plain table keeps its bytes, Markdown
// escapes it). Empty rows and header for a timing that measured nothing.
TimingCells timing_cells(const TimingResult& result, const std::string& scene_name);

}  // namespace raycast
