// The speed-up from one thread to all and the CPU shares that tell a loaded machine, from
// hand-computed medians.
#include <catch2/catch.hpp>

#include "bench/thread_scaling.h"

using namespace raycast;

TEST_CASE("Thread scaling: medians of the wall times, CPU shares of the time the threads could have had",
          "[bench][scaling]") {
  // One thread: wall median 11, CPU median 10. Two threads: wall median 6, CPU median 11.
  const ThreadScaling s = thread_scaling({10, 12, 11}, {10, 11, 9}, {6, 5.5, 7}, {11, 12, 10}, 2);
  CHECK(s.speedup == Approx(11.0 / 6.0));
  CHECK(s.threads == 2);
  CHECK(s.one_thread_cpu_share == Approx(10.0 / 11.0));
  CHECK(s.all_threads_cpu_share == Approx(11.0 / 12.0));
  CHECK_FALSE(too_loaded_to_tell(s));
}

TEST_CASE("Thread scaling: threads that got half the cores mean the machine was too loaded", "[bench][scaling]") {
  const ThreadScaling s = thread_scaling({10}, {9.8}, {10}, {10}, 2);  // two threads, one core's worth of CPU
  CHECK(s.speedup == Approx(1.0));
  CHECK(s.all_threads_cpu_share == Approx(0.5));
  CHECK(too_loaded_to_tell(s));
}

TEST_CASE("Thread scaling: no passes give zeros, not a division by zero", "[bench][scaling]") {
  const ThreadScaling s = thread_scaling({}, {}, {}, {}, 2);
  CHECK(s.speedup == 0);
  CHECK(s.one_thread_cpu_share == 0);
  CHECK(s.all_threads_cpu_share == 0);
}
