#include "render/timing.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "core/file_name_text.h"
#include "core/json_text.h"

namespace raycast {
namespace {

constexpr const char* kNotTimed = "not timed";  // a column without a finished pass: no number to show

// One row of the table: a label, then one cell per column (blank_text where it has no value).
std::string table_row(const char* label, const std::vector<std::optional<double>>& values,
                      const char* blank_text = kNotTimed, const char* format = " %13.1f") {
  std::string row;
  char cell[32];
  std::snprintf(cell, sizeof cell, "%-5s", label);
  row += cell;
  for (const std::optional<double>& value : values) {
    if (value)
      std::snprintf(cell, sizeof cell, format, *value);
    else
      std::snprintf(cell, sizeof cell, " %13s", blank_text);
    row += cell;
  }
  return row + "\n";
}

// Each column's value, or nothing for a column without passes when needs_passes.
template <typename Value>
std::vector<std::optional<double>> per_column(const TimingResult& r, bool needs_passes, Value value) {
  std::vector<std::optional<double>> values;
  for (const TimedAccel& column : r.columns) {
    if (needs_passes && column.pass_ms.empty())
      values.push_back(std::nullopt);
    else
      values.push_back(value(column));
  }
  return values;
}

bool timed(const TimingResult& r, AccelKind kind) {
  for (const TimedAccel& column : r.columns)
    if (column.kind == kind) return !column.pass_ms.empty();
  return false;
}

// "bvh speedup factor 50.0 (...); 5.00 times the KdBVH's speed": only the factors whose two
// columns both have passes; "" if none has.
std::string speedup_line(const TimingResult& r, AccelKind kind) {
  if (!timed(r, kind)) return "";
  char part[160];
  std::string line;
  if (timed(r, r.columns.front().kind)) {
    std::snprintf(part, sizeof part, "%s speedup factor %.1f (of the averages; %.1f of the medians)",
                  accel_name(kind).c_str(), r.speedup(kind), r.median_speedup(kind));
    line += part;
  }
  if (kind != AccelKind::kKdBvh && timed(r, AccelKind::kKdBvh)) {
    std::snprintf(part, sizeof part, "%.2f times the KdBVH's speed", r.speedup_over_kdbvh(kind));
    line += (line.empty() ? accel_name(kind) + ": " : std::string("; ")) + part;
  }
  return line.empty() ? "" : line + "\n";
}

}  // namespace

std::string timing_table(const TimingResult& r) {
  std::string text;
  char line[160];
  std::snprintf(line, sizeof line, "%s, %dx%d, %d thread%s\n", r.scene.c_str(), r.width, r.height, r.threads,
                r.threads == 1 ? "" : "s");
  text += line;
  if (r.cancelled) {
    std::snprintf(line, sizeof line, "cancelled after %d pass%s: the passes that finished\n", r.passes_done(),
                  r.passes_done() == 1 ? "" : "es");
    text += line;
  }
  text += "pass ";
  for (const TimedAccel& column : r.columns) {
    std::snprintf(line, sizeof line, " %13s", (accel_name(column.kind) + " ms").c_str());
    text += line;
  }
  text += "\n";
  std::size_t passes = 0;  // of the column with the most: a cancelled timing's columns differ
  for (const TimedAccel& column : r.columns) passes = std::max(passes, column.pass_ms.size());
  for (std::size_t i = 0; i < passes; ++i) {
    std::vector<std::optional<double>> values;
    for (const TimedAccel& column : r.columns)
      values.push_back(i < column.pass_ms.size() ? std::optional<double>(column.pass_ms[i]) : std::nullopt);
    text += table_row(std::to_string(i + 1).c_str(), values, "-");
  }
  if (r.cancelled)
    text += table_row("done", per_column(r, false, [](const TimedAccel& c) { return double(c.pass_ms.size()); }), "",
                      " %13.0f");
  text += table_row("avg", per_column(r, true, [](const TimedAccel& c) { return c.average_ms(); }));
  text += table_row("med", per_column(r, true, [](const TimedAccel& c) { return c.median_ms(); }));
  text += table_row("build", per_column(r, false, [](const TimedAccel& c) { return c.build_ms; }));
  for (std::size_t k = 1; k < r.columns.size(); ++k) text += speedup_line(r, r.columns[k].kind);
  return text;
}

std::string timing_json(const TimingResult& r) {
  Json json;
  json["scene"] = file_name_text(r.scene);
  json["width"] = r.width;
  json["height"] = r.height;
  json["threads"] = r.threads;
  json["passes"] = r.columns.empty() ? std::size_t(0) : r.columns.front().pass_ms.size();
  for (const TimedAccel& column : r.columns) {
    const std::string name = accel_name(column.kind);
    json[name + "_ms"] = column.pass_ms;
    json[name + "_avg_ms"] = column.average_ms();
    json[name + "_median_ms"] = column.median_ms();
    json[name + "_build_ms"] = column.build_ms;
    if (&column != &r.columns.front()) json[name + "_speedup"] = r.speedup(column.kind);
    if (&column != &r.columns.front() && column.kind != AccelKind::kKdBvh)
      json[name + "_vs_kdbvh"] = r.speedup_over_kdbvh(column.kind);
  }
  return json_text(json);
}

std::string timing_summary(const TimingResult& r) {
  std::string text = "timing:";
  char part[96];
  for (const TimedAccel& column : r.columns) {
    if (&column == &r.columns.front())
      std::snprintf(part, sizeof part, " %s %.1f ms", accel_name(column.kind).c_str(), column.average_ms());
    else
      std::snprintf(part, sizeof part, ", %s %.1f ms (%.1fx)", accel_name(column.kind).c_str(), column.average_ms(),
                    r.speedup(column.kind));
    text += part;
  }
  return text;
}

}  // namespace raycast
