// The course's timing comparison: the same frame rendered with each accelerator kind asked for
// (every kind by default), in the accelerator table's order: the linear list, when timed, first
// as the reference.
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
  bool skipped = false;         // left out after the estimate (TimingOptions::skip): no passes by design

  double average_ms() const;
  double median_ms() const;
};

struct TimingResult {
  std::string scene;                // scene file
  int width = 0, height = 0;        // pixels
  int threads = 1;                  // render threads of every pass
  std::vector<TimedAccel> columns;  // the structures built, in accel_table() order
  bool cancelled = false;           // stopped early: columns hold the passes that finished
  std::string stopped_in;           // cancelled: the stage it stopped in ("building bvh", "pass 2 kdbvh")
  // What it was expected to take: each structure's sample, from the first one traced on; a
  // timing cancelled while estimating has the samples that finished.
  std::optional<TimingEstimate> estimate;
  double elapsed_ms = 0;  // the whole timing: builds, estimate and passes

  int passes_done() const;                              // finished passes, of every column together
  bool measured_anything() const;                       // a build at least ended: something to show
  bool estimate_complete() const;                       // every column has its sample
  const TimedAccel* find_column(AccelKind kind) const;  // null if kind was not built
  bool timed(AccelKind kind) const;                     // its column has a pass
  // How many times faster than the linear list, of the averages and of the medians; only when
  // both are timed().
  double speedup(AccelKind kind) const;
  double median_speedup(AccelKind kind) const;
  // How many times faster than the course's KdBVH, of the averages; only when both are timed().
  double speedup_over_kdbvh(AccelKind kind) const;
};

struct TimingOptions {
  int passes = 5;
  int threads = 1;
  std::vector<AccelKind> kinds;  // the structures to time, each once (empty: every kind of accel_table())
  const std::atomic<bool>* cancel = nullptr;
  // Called on the calling thread with the work done so far, in [0, 1], and what is running
  // ("building bvh", "estimating with kdbvh", "pass 2 linear"); once at the start of each pass
  // too. The fraction counts each pass by its estimated time: 0 until the estimate is known.
  std::function<void(double fraction, const std::string& stage)> progress;
  // Called on the calling thread once the estimate is known (its skipped marks set), before the
  // first timed pass.
  std::function<void(const TimingEstimate& estimate)> estimated;
  // Asked of each structure once the estimate is known: true leaves it out of the passes (the
  // window's `t` leaves out a linear list that would take many minutes). Its column stays, marked.
  std::function<bool(const AccelEstimate& accel, const TimingEstimate& estimate)> skip;
};

// Builds each kind of options.kinds, estimates the passes (timing_estimate.h), then times each
// pass in turn: pass 1 of each, then pass 2 of each, ... Cancelled, it keeps what was measured:
// the builds and samples that ended and the passes that finished (not the one it stopped in).
TimingResult run_timing(const Scene& scene, int width, int height, const TimingOptions& options);

// The kinds of a list, each once, in accel_table() order; every kind for an empty list.
std::vector<AccelKind> timed_kinds(const std::vector<AccelKind>& asked);

// The text of a result (timing_table.cpp): the course report's table, as plain text or as a
// GitHub Markdown table with the same columns and rows. A cancelled timing's is labelled
// partial: the passes that finished, each column's count, "not timed" where it has none, and
// the estimate's sample and extrapolated pass per structure; speed-ups only between columns that
// both have passes. A timing that measured nothing says so in one line.
std::string timing_table(const TimingResult& result);
std::string timing_markdown(const TimingResult& result);
std::string timing_json(const TimingResult& result);  // one JSON object
// One line for the overlay: each timed kind's average and its speed-up over the linear list (the
// skipped ones are not in it).
std::string timing_summary(const TimingResult& result);

}  // namespace raycast
