// A one-line progress bar on stderr, for runs long enough to need one.
#pragma once

#include <string>

#include "core/stopwatch.h"

namespace raycast {

class ProgressBar {
 public:
  // Draws nothing unless enabled and stderr is a terminal; then only once a second has passed,
  // so quick renders stay silent.
  explicit ProgressBar(bool enabled);
  ~ProgressBar() { finish(); }

  void update(double fraction, const std::string& label);  // fraction in [0, 1]
  void finish();                                           // clears the line if one was drawn

 private:
  bool enabled_;
  bool drawn_ = false;
  Stopwatch started_;  // when the run began
};

}  // namespace raycast
