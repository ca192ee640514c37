// The processor's cycle counter, for timing one ray: a steady_clock read costs about 20 ns
// through the vDSO, as much as a whole ray through a tree, while rdtsc costs a few.
#pragma once

#include <chrono>
#include <cstdint>
#include <thread>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace raycast {

// Cycles of the invariant time-stamp counter on x86 (constant rate, whatever the core's clock
// does), nanoseconds of steady_clock elsewhere.
inline std::uint64_t read_cycle_counter() {
#if defined(__x86_64__) || defined(__i386__)
  return __rdtsc();
#else
  return std::uint64_t(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
          .count());
#endif
}

// Nanoseconds per cycle, measured once per process by reading both clocks 5 ms apart (the
// counter's rate is constant): a few hundred nanoseconds of jitter in 5 ms is 0.01%, far below
// the spread of the rays' own times. The first call takes those 5 ms.
inline double ns_per_cycle() {
  static const double rate = [] {
    const std::uint64_t cycles = read_cycle_counter();
    const auto start = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const std::uint64_t elapsed_cycles = read_cycle_counter() - cycles;
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
    return elapsed_cycles > 0 ? ns / double(elapsed_cycles) : 1.0;
  }();
  return rate;
}

}  // namespace raycast
