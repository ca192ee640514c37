#include "bench/thread_scaling.h"

#include "core/statistics.h"

namespace raycast {
namespace {

double ratio(double numerator, double denominator) { return denominator > 0 ? numerator / denominator : 0; }

}  // namespace

ThreadScaling thread_scaling(const std::vector<double>& one_thread_ms, const std::vector<double>& one_thread_cpu_ms,
                             const std::vector<double>& all_threads_ms, const std::vector<double>& all_threads_cpu_ms,
                             int threads) {
  ThreadScaling scaling;
  const double one = median(one_thread_ms), all = median(all_threads_ms);
  scaling.speedup = ratio(one, all);
  scaling.threads = threads;
  scaling.one_thread_cpu_share = ratio(median(one_thread_cpu_ms), one);
  scaling.all_threads_cpu_share = ratio(median(all_threads_cpu_ms), all * threads);
  return scaling;
}

bool too_loaded_to_tell(const ThreadScaling& scaling) {
  return scaling.one_thread_cpu_share < kIdleCpuShare || scaling.all_threads_cpu_share < kIdleCpuShare;
}

}  // namespace raycast
