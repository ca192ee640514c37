// Wall-clock time since a start, in milliseconds: every build and pass time the program reports.
#pragma once

#include <chrono>

namespace raycast {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}

  double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;  // steady_clock: never jumps with the wall clock
};

}  // namespace raycast
