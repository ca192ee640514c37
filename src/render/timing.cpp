#include "render/timing.h"

#include <algorithm>

#include "core/statistics.h"
#include "core/stopwatch.h"
#include "render/renderer.h"

namespace raycast {

double TimedAccel::average_ms() const { return average(pass_ms); }
double TimedAccel::median_ms() const { return median(pass_ms); }

int TimingResult::passes_done() const {
  int done = 0;
  for (const TimedAccel& column : columns) done += int(column.pass_ms.size());
  return done;
}

bool TimingResult::measured_anything() const { return !columns.empty(); }

bool TimingResult::estimate_complete() const { return estimate && estimate->accels.size() == columns.size(); }

const TimedAccel* TimingResult::find_column(AccelKind kind) const {
  for (const TimedAccel& column : columns)
    if (column.kind == kind) return &column;
  return nullptr;
}

bool TimingResult::timed(AccelKind kind) const {
  const TimedAccel* column = find_column(kind);
  return column && !column->pass_ms.empty();
}

double TimingResult::speedup(AccelKind kind) const {
  return find_column(AccelKind::kLinear)->average_ms() / find_column(kind)->average_ms();
}

double TimingResult::median_speedup(AccelKind kind) const {
  return find_column(AccelKind::kLinear)->median_ms() / find_column(kind)->median_ms();
}

double TimingResult::speedup_over_kdbvh(AccelKind kind) const {
  return find_column(AccelKind::kKdBvh)->average_ms() / find_column(kind)->average_ms();
}

std::vector<AccelKind> timed_kinds(const std::vector<AccelKind>& asked) {
  std::vector<AccelKind> kinds;
  for (const AccelInfo& info : accel_table())
    if (asked.empty() || std::find(asked.begin(), asked.end(), info.kind) != asked.end()) kinds.push_back(info.kind);
  return kinds;
}

namespace {

bool cancel_requested(const TimingOptions& options) { return options.cancel && options.cancel->load(); }

void report(const TimingOptions& options, double fraction, const std::string& stage) {
  if (options.progress) options.progress(fraction, stage);
}

// Builds each kind into structures and result's columns; false if cancelled on the way.
bool build_all(const Scene& scene, const TimingOptions& options, std::vector<std::unique_ptr<Accelerator>>& structures,
               TimingResult& result) {
  for (const AccelKind kind : timed_kinds(options.kinds)) {
    result.stopped_in = "building " + accel_name(kind);
    if (cancel_requested(options)) return false;
    report(options, 0, result.stopped_in);
    BuiltAccelerator built = build_accelerator(kind, scene.shapes);
    structures.push_back(std::move(built.structure));
    result.columns.push_back(TimedAccel{kind, {}, built.build_ms, false});
  }
  return true;
}

// Traces each structure's sample into result's estimate; false if cancelled on the way (the
// estimate then holds the samples that ended). The samples are not passes and count in no
// column. They leave the caches warm for the first timed pass, which is fine: the passes measure
// tracing in the steady state, and the kinds take turns between passes anyway.
bool estimate_all(const Scene& scene, int width, int height, const TimingOptions& options,
                  const std::vector<std::unique_ptr<Accelerator>>& structures, TimingResult& result) {
  TimingEstimate& estimate = result.estimate.emplace();
  estimate.passes = options.passes;
  estimate.sample_width = sample_extent(width);
  estimate.sample_height = sample_extent(height);
  for (std::size_t k = 0; k < structures.size(); ++k) {
    const TimedAccel& column = result.columns[k];
    result.stopped_in = "estimating with " + accel_name(column.kind);
    report(options, 0, result.stopped_in);
    const std::optional<double> sample_ms = trace_sample_ms(scene, *structures[k], width, height, options.cancel);
    if (!sample_ms) return false;
    estimate.accels.push_back(AccelEstimate{column.kind, column.build_ms, *sample_ms,
                                            frame_ms_from_sample(*sample_ms, width, height, result.threads), false});
  }
  return true;
}

// Asks options.skip of each structure, marking its column and its estimate.
void choose_skipped(const TimingOptions& options, TimingResult& result) {
  if (!options.skip) return;
  for (std::size_t k = 0; k < result.columns.size(); ++k) {
    AccelEstimate& accel = result.estimate->accels[k];
    accel.skipped = options.skip(accel, *result.estimate);
    result.columns[k].skipped = accel.skipped;
  }
}

// Where in the whole timing a pass is, in estimated milliseconds: so that "N s left" counts a
// linear-list pass as the hundred tree passes it may be worth.
struct ProgressWeights {
  std::vector<double> pass_ms;  // per kind
  double before_ms = 0;         // builds and samples, done before the first pass
  double total_ms = 0;

  explicit ProgressWeights(const TimingEstimate& estimate) {
    for (const AccelEstimate& accel : estimate.accels) {
      pass_ms.push_back(accel.skipped ? 0 : accel.frame_ms);
      before_ms += accel.build_ms + accel.sample_ms;
    }
    total_ms = estimate.total_ms();
    if (total_ms > 0) return;
    // Nothing measurable (a clock too coarse for an empty scene): count the passes instead.
    before_ms = 0;
    total_ms = 0;
    for (std::size_t k = 0; k < pass_ms.size(); ++k) {
      pass_ms[k] = estimate.accels[k].skipped ? 0 : 1.0;
      total_ms += pass_ms[k] * estimate.passes;
    }
    if (total_ms == 0) total_ms = 1;  // every structure skipped: no passes to count
  }
};

}  // namespace

TimingResult run_timing(const Scene& scene, int width, int height, const TimingOptions& options) {
  const Stopwatch whole;
  TimingResult result;
  result.scene = scene.path;
  result.width = width;
  result.height = height;
  result.threads = resolve_thread_count(options.threads);
  const auto stop = [&](bool cancelled) {
    result.cancelled = cancelled;
    result.elapsed_ms = whole.elapsed_ms();
    return result;
  };

  std::vector<std::unique_ptr<Accelerator>> structures;
  if (!build_all(scene, options, structures, result)) return stop(true);
  if (!estimate_all(scene, width, height, options, structures, result)) return stop(true);
  choose_skipped(options, result);
  if (options.estimated) options.estimated(*result.estimate);

  // Passes take turns between the kinds, so that a slow spell on a shared machine hits every
  // column rather than one.
  const ProgressWeights weights(*result.estimate);
  double done_ms = weights.before_ms;  // estimated, of the work finished
  Frame frame;
  for (int pass = 0; pass < options.passes; ++pass) {
    for (std::size_t k = 0; k < structures.size(); ++k) {
      if (result.columns[k].skipped) continue;
      const std::string stage = "pass " + std::to_string(pass + 1) + " " + accel_name(result.columns[k].kind);
      result.stopped_in = stage;
      report(options, done_ms / weights.total_ms, stage);
      RenderOptions render_options;
      render_options.threads = options.threads;
      render_options.cancel = options.cancel;
      if (options.progress) {
        render_options.progress = [&, stage, k](int rows_done, int rows_total) {
          // The pass's share first: at its end, done_ms + pass_ms * 1.0 is exactly the next pass's start.
          const double pass_fraction = double(rows_done) / rows_total;
          options.progress((done_ms + weights.pass_ms[k] * pass_fraction) / weights.total_ms, stage);
        };
      }
      const RenderStats stats = render(scene, scene.camera, *structures[k], width, height, frame, render_options);
      if (stats.cancelled) return stop(true);
      result.columns[k].pass_ms.push_back(stats.render_ms);
      done_ms += weights.pass_ms[k];
    }
  }
  result.stopped_in.clear();
  return stop(false);
}

}  // namespace raycast
