// CPU time, beside the wall clock of core/stopwatch.h: a pass whose CPU time falls short of its
// wall time was waiting for a core, which is how a loaded machine shows in the benchmark.
#pragma once

#include <ctime>

namespace raycast {

namespace cpu_clock_detail {
inline double clock_ms(clockid_t clock) {
  timespec now{};
  clock_gettime(clock, &now);
  return double(now.tv_sec) * 1e3 + double(now.tv_nsec) / 1e6;
}
}  // namespace cpu_clock_detail

// CPU time the calling thread has used, ms.
inline double thread_cpu_ms() { return cpu_clock_detail::clock_ms(CLOCK_THREAD_CPUTIME_ID); }

// CPU time every thread of the process has used, ms: the sum over the render workers.
inline double process_cpu_ms() { return cpu_clock_detail::clock_ms(CLOCK_PROCESS_CPUTIME_ID); }

}  // namespace raycast
