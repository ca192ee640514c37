// The course's timing comparison: the same frame rendered with the linear list and the KdBVH.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace raycast {

struct TimingResult {
  std::string scene;              // scene file
  int width = 0, height = 0;      // pixels
  int threads = 1;                // render threads of every pass
  std::vector<double> linear_ms;  // one wall-clock time per pass
  std::vector<double> kdbvh_ms;
  double kdbvh_build_ms = 0;  // building the tree, apart from the passes
  bool cancelled = false;

  double linear_avg_ms() const;
  double kdbvh_avg_ms() const;
  double linear_median_ms() const;
  double kdbvh_median_ms() const;
  double speedup() const { return linear_avg_ms() / kdbvh_avg_ms(); }
};

struct TimingOptions {
  int passes = 5;
  int threads = 1;
  const std::atomic<bool>* cancel = nullptr;
  // Called on the calling thread with the work done so far, in [0, 1], and what is running.
  std::function<void(double fraction, const std::string& stage)> progress;
};

TimingResult run_timing(const Scene& scene, int width, int height, const TimingOptions& options);

std::string timing_table(const TimingResult& result);  // the course report's table, as text
std::string timing_json(const TimingResult& result);   // one JSON object

}  // namespace raycast
