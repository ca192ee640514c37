#include "render/timing_cells.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "core/time_left.h"

namespace raycast {
namespace {

constexpr const char* kNotTimed = "not timed";  // a column without a finished pass: no number to show
constexpr const char* kSkipped = "skipped";     // a column left out after the estimate

std::string number_text(double value, const char* format = "%.1f") {
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string plural(int count, const char* one, const char* many) {
  return std::to_string(count) + " " + (count == 1 ? one : many);
}

// label, then per column value(column) where it has passes, else "not timed" or "skipped".
template <typename Value>
std::vector<std::string> timed_row(const TimingResult& r, const char* label, Value value) {
  std::vector<std::string> row{label};
  for (const TimedAccel& column : r.columns)
    row.push_back(!column.pass_ms.empty() ? number_text(value(column)) : column.skipped ? kSkipped : kNotTimed);
  return row;
}

// The estimate's figures of each column: its sample's ms, or its extrapolated pass's; "-" for a
// column whose sample a cancel stopped.
template <typename Value>
std::vector<std::string> estimate_row(const TimingResult& r, const char* label, Value value) {
  std::vector<std::string> row{label};
  for (const TimedAccel& column : r.columns) {
    const AccelEstimate* accel = r.estimate ? r.estimate->find(column.kind) : nullptr;
    row.push_back(accel ? number_text(value(*accel)) : "-");
  }
  return row;
}

bool any_skipped(const TimingResult& r) {
  return std::any_of(r.columns.begin(), r.columns.end(), [](const TimedAccel& c) { return c.skipped; });
}

void add_pass_rows(const TimingResult& r, TimingCells& cells) {
  std::size_t passes = 0;  // of the column with the most: a cancelled timing's columns differ
  for (const TimedAccel& column : r.columns) passes = std::max(passes, column.pass_ms.size());
  for (std::size_t i = 0; i < passes; ++i) {
    std::vector<std::string> row{std::to_string(i + 1)};
    for (const TimedAccel& column : r.columns)
      row.push_back(i < column.pass_ms.size() ? number_text(column.pass_ms[i]) : "-");
    cells.rows.push_back(row);
  }
  if (r.cancelled) {
    std::vector<std::string> done{"done"};
    for (const TimedAccel& column : r.columns) done.push_back(std::to_string(column.pass_ms.size()));
    cells.rows.push_back(done);
  }
}

// The sample and est rows, and the note saying what they are: for a timing whose passes are not
// all there, where they are the best figures known.
void add_estimate_rows(const TimingResult& r, TimingCells& cells) {
  if (!r.estimate || r.estimate->accels.empty() || (!r.cancelled && !any_skipped(r))) return;
  const TimingEstimate& e = *r.estimate;
  cells.rows.push_back(estimate_row(r, "sample", [](const AccelEstimate& a) { return a.sample_ms; }));
  cells.rows.push_back(estimate_row(r, "est", [](const AccelEstimate& a) { return a.frame_ms; }));
  char note[160];
  std::snprintf(note, sizeof note,
                "sample: the estimate's sample, every %dth pixel of every %dth row (%dx%d of %dx%d pixels), traced "
                "once (ms)",
                kSampleStep, kSampleStep, e.sample_width, e.sample_height, r.width, r.height);
  cells.notes.push_back(note);
  cells.notes.push_back("est: one pass extrapolated from the sample (ms): an estimate, not a timed pass");
  for (const AccelEstimate& accel : e.accels)
    if (accel.skipped)
      cells.notes.push_back(accel_name(accel.kind) + " skipped: expected about " +
                            duration_text(e.planned_ms(accel) / 1000) + " (build, sample and " +
                            plural(e.passes, "pass", "passes") + ")");
}

// "bvh speedup factor 50.0 (...); 5.00 times the KdBVH's speed": only the factors whose two
// columns both have passes; "" if none has.
std::string speedup_line(const TimingResult& r, AccelKind kind) {
  if (!r.timed(kind)) return "";
  char part[160];
  std::string line;
  if (kind != AccelKind::kLinear && r.timed(AccelKind::kLinear)) {
    std::snprintf(part, sizeof part, "%s speedup factor %.1f (of the averages; %.1f of the medians)",
                  accel_name(kind).c_str(), r.speedup(kind), r.median_speedup(kind));
    line += part;
  }
  if (kind != AccelKind::kLinear && kind != AccelKind::kKdBvh && r.timed(AccelKind::kKdBvh)) {
    std::snprintf(part, sizeof part, "%.2f times the KdBVH's speed", r.speedup_over_kdbvh(kind));
    line += (line.empty() ? accel_name(kind) + ": " : std::string("; ")) + part;
  }
  return line;
}

std::string partial_line(const TimingResult& r) {
  const std::string passes = plural(r.passes_done(), "pass", "passes");
  if (!r.estimate_complete())
    return "partial: cancelled after " + passes + ", while " + r.stopped_in + "; builds and samples that ended";
  return "partial: cancelled after " + passes + ", in " + r.stopped_in + "; the passes that finished";
}

}  // namespace

TimingCells timing_cells(const TimingResult& r, const std::string& scene_name) {
  TimingCells cells;
  cells.heading.push_back(scene_name + ", " + std::to_string(r.width) + "x" + std::to_string(r.height) + ", " +
                          plural(r.threads, "thread", "threads"));
  if (!r.measured_anything()) {
    cells.heading.push_back("cancelled while " + r.stopped_in + ": nothing was measured yet");
    return cells;
  }
  if (r.cancelled) cells.heading.push_back(partial_line(r));
  cells.header.push_back("pass");
  for (const TimedAccel& column : r.columns) cells.header.push_back(accel_name(column.kind) + " ms");
  add_pass_rows(r, cells);
  cells.rows.push_back(timed_row(r, "avg", [](const TimedAccel& c) { return c.average_ms(); }));
  cells.rows.push_back(timed_row(r, "med", [](const TimedAccel& c) { return c.median_ms(); }));
  std::vector<std::string> build{"build"};
  for (const TimedAccel& column : r.columns) build.push_back(number_text(column.build_ms));
  cells.rows.push_back(build);
  add_estimate_rows(r, cells);
  for (const TimedAccel& column : r.columns)
    if (const std::string line = speedup_line(r, column.kind); !line.empty()) cells.notes.push_back(line);
  return cells;
}

}  // namespace raycast
