// The speed-up from one thread to every core, with the CPU time that shows whether the machine
// let the benchmark have its cores: a speed-up short of the thread count means little when
// other programs were running.
#pragma once

#include <vector>

namespace raycast {

struct ThreadScaling {
  double speedup = 0;  // median one-thread wall ms / median all-threads wall ms
  int threads = 0;     // of the all-threads passes
  // CPU time the passes got over the time they could have had: 1 when every thread ran all the
  // time, less when they waited for a core (or, all threads, for work at the end of the frame).
  double one_thread_cpu_share = 0;   // median thread CPU ms / median wall ms
  double all_threads_cpu_share = 0;  // median process CPU ms / (median wall ms x threads)
};

// Below this share of the cores the machine was too loaded to tell the scaling: a 1.85x on two
// threads needs at least 0.925 of both cores.
constexpr double kIdleCpuShare = 0.9;

ThreadScaling thread_scaling(const std::vector<double>& one_thread_ms, const std::vector<double>& one_thread_cpu_ms,
                             const std::vector<double>& all_threads_ms, const std::vector<double>& all_threads_cpu_ms,
                             int threads);

bool too_loaded_to_tell(const ThreadScaling& scaling);

}  // namespace raycast
