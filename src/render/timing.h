// The course's timing comparison: the same frame rendered with every accelerator kind, the
// linear list first as the reference.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "accel/accel_kinds.h"
#include "render/timing_estimate.h"
#include "scene/scene.h"

namespace raycast {

// One accelerator's column of the table.
struct TimedAccel {
  AccelKind kind = AccelKind::kLinear;
  std::vector<double> pass_ms;  // one wall-clock time per pass
  double build_ms = 0;          // building the structure, apart from the passes

  double average_ms() const;
  double median_ms() const;
};

struct TimingResult {
  std::string scene;                       // scene file
  int width = 0, height = 0;               // pixels
  int threads = 1;                         // render threads of every pass
  std::vector<TimedAccel> columns;         // in accel_table() order: columns[0] is the linear list
  bool cancelled = false;                  // stopped early: columns hold the passes that finished
  std::optional<TimingEstimate> estimate;  // what it was expected to take, once known
  double elapsed_ms = 0;                   // the whole timing: builds, estimate and passes

  int passes_done() const;  // finished passes, of every column together
  const TimedAccel& column(AccelKind kind) const;
  // How many times faster than the linear list, of the averages and of the medians.
  double speedup(AccelKind kind) const;
  double median_speedup(AccelKind kind) const;
  // How many times faster than the course's KdBVH, of the averages.
  double speedup_over_kdbvh(AccelKind kind) const;
};

struct TimingOptions {
  int passes = 5;
  int threads = 1;
  const std::atomic<bool>* cancel = nullptr;
  // Called on the calling thread with the work done so far, in [0, 1], and what is running
  // ("building bvh", "estimating with kdbvh", "pass 2 linear"); once at the start of each pass
  // too. The fraction counts each pass by its estimated time: 0 until the estimate is known.
  std::function<void(double fraction, const std::string& stage)> progress;
  // Called on the calling thread once the estimate is known, before the first timed pass.
  std::function<void(const TimingEstimate& estimate)> estimated;
};

// Builds every kind of accel_table(), estimates the passes (timing_estimate.h), then times each
// pass in turn: pass 1 of each, then pass 2 of each, ... Cancelled, it keeps the passes that
// finished (not the one it stopped in).
TimingResult run_timing(const Scene& scene, int width, int height, const TimingOptions& options);

// The text of a result (timing_table.cpp). The course report's table; for a cancelled timing, the
// passes that finished: each column's count, "not timed" where it has none, and speed-ups only
// between columns that both have passes.
std::string timing_table(const TimingResult& result);
std::string timing_json(const TimingResult& result);  // one JSON object
// One line for the overlay: each kind's average and the speed-ups over the linear list.
std::string timing_summary(const TimingResult& result);

}  // namespace raycast
