// The course's timing comparison: the same frame rendered with every accelerator kind, the
// linear list first as the reference.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "accel/accel_kinds.h"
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
  std::string scene;               // scene file
  int width = 0, height = 0;       // pixels
  int threads = 1;                 // render threads of every pass
  std::vector<TimedAccel> columns;  // in accel_table() order: columns[0] is the linear list
  bool cancelled = false;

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
  // Called on the calling thread with the work done so far, in [0, 1], and what is running.
  std::function<void(double fraction, const std::string& stage)> progress;
};

// Every kind of accel_table(), each pass in turn: pass 1 of each, then pass 2 of each, ...
TimingResult run_timing(const Scene& scene, int width, int height, const TimingOptions& options);

std::string timing_table(const TimingResult& result);  // the course report's table, as text
std::string timing_json(const TimingResult& result);   // one JSON object
// One line for the overlay: each kind's average and the speed-ups over the linear list.
std::string timing_summary(const TimingResult& result);

}  // namespace raycast
