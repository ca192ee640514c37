#include "render/timing.h"

#include <algorithm>
#include <cstdio>

#include "core/json_text.h"
#include "core/statistics.h"
#include "render/renderer.h"

namespace raycast {

double TimedAccel::average_ms() const { return average(pass_ms); }
double TimedAccel::median_ms() const { return median(pass_ms); }

const TimedAccel& TimingResult::column(AccelKind kind) const {
  return *std::find_if(columns.begin(), columns.end(), [kind](const TimedAccel& c) { return c.kind == kind; });
}

double TimingResult::speedup(AccelKind kind) const {
  return columns.front().average_ms() / column(kind).average_ms();
}

double TimingResult::speedup_over_kdbvh(AccelKind kind) const {
  return column(AccelKind::kKdBvh).average_ms() / column(kind).average_ms();
}

double TimingResult::median_speedup(AccelKind kind) const {
  return columns.front().median_ms() / column(kind).median_ms();
}

TimingResult run_timing(const Scene& scene, int width, int height, const TimingOptions& options) {
  TimingResult result;
  result.scene = scene.path;
  result.width = width;
  result.height = height;
  result.threads = resolve_thread_count(options.threads);

  std::vector<std::unique_ptr<Accelerator>> structures;
  for (const AccelInfo& info : accel_table()) {
    BuiltAccelerator built = build_accelerator(info.kind, scene.shapes);
    structures.push_back(std::move(built.structure));
    result.columns.push_back(TimedAccel{info.kind, {}, built.build_ms});
  }

  // Passes take turns between the kinds, so that a slow spell on a shared machine hits every
  // column rather than one.
  Frame frame;
  const int kinds = int(structures.size());
  const int total = kinds * options.passes;
  for (int pass = 0; pass < options.passes; ++pass) {
    for (int k = 0; k < kinds; ++k) {
      const int done = kinds * pass + k;
      RenderOptions render_options;
      render_options.threads = options.threads;
      render_options.cancel = options.cancel;
      if (options.progress) {
        const std::string stage = "pass " + std::to_string(pass + 1) + " " + accel_name(result.columns[k].kind);
        render_options.progress = [&, stage, done](int rows_done, int rows_total) {
          options.progress((done + double(rows_done) / rows_total) / total, stage);
        };
      }
      const RenderStats stats = render(scene, scene.camera, *structures[k], width, height, frame, render_options);
      if (stats.cancelled) {
        result.cancelled = true;
        return result;
      }
      result.columns[k].pass_ms.push_back(stats.render_ms);
    }
  }
  return result;
}

namespace {

// One row of the table: a label, then one number per column.
std::string table_row(const char* label, const std::vector<double>& values) {
  std::string row;
  char cell[32];
  std::snprintf(cell, sizeof cell, "%-5s", label);
  row += cell;
  for (double value : values) {
    std::snprintf(cell, sizeof cell, " %13.1f", value);
    row += cell;
  }
  return row + "\n";
}

template <typename Value>
std::vector<double> per_column(const TimingResult& r, Value value) {
  std::vector<double> values;
  for (const TimedAccel& column : r.columns) values.push_back(value(column));
  return values;
}

}  // namespace

std::string timing_table(const TimingResult& r) {
  std::string text;
  char line[160];
  std::snprintf(line, sizeof line, "%s, %dx%d, %d thread%s\n", r.scene.c_str(), r.width, r.height, r.threads,
                r.threads == 1 ? "" : "s");
  text += line;
  text += "pass ";
  for (const TimedAccel& column : r.columns) {
    std::snprintf(line, sizeof line, " %13s", (accel_name(column.kind) + " ms").c_str());
    text += line;
  }
  text += "\n";
  const std::size_t passes = r.columns.empty() ? 0 : r.columns.front().pass_ms.size();
  for (std::size_t i = 0; i < passes; ++i)
    text += table_row(std::to_string(i + 1).c_str(), per_column(r, [i](const TimedAccel& c) { return c.pass_ms[i]; }));
  text += table_row("avg", per_column(r, [](const TimedAccel& c) { return c.average_ms(); }));
  text += table_row("med", per_column(r, [](const TimedAccel& c) { return c.median_ms(); }));
  text += table_row("build", per_column(r, [](const TimedAccel& c) { return c.build_ms; }));
  for (std::size_t k = 1; k < r.columns.size(); ++k) {
    const AccelKind kind = r.columns[k].kind;
    std::snprintf(line, sizeof line, "%s speedup factor %.1f (of the averages; %.1f of the medians)",
                  accel_name(kind).c_str(), r.speedup(kind), r.median_speedup(kind));
    text += line;
    if (kind != AccelKind::kKdBvh) {
      std::snprintf(line, sizeof line, "; %.2f times the KdBVH's speed", r.speedup_over_kdbvh(kind));
      text += line;
    }
    text += "\n";
  }
  return text;
}

std::string timing_json(const TimingResult& r) {
  Json json;
  json["scene"] = r.scene;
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
