#include "app/progress_bar.h"

#include "core/time_left.h"

#include <algorithm>
#include <cstdio>
#include <optional>

#include <unistd.h>

namespace raycast {

ProgressBar::ProgressBar(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}

void ProgressBar::update(double fraction, const std::string& label) {
  if (!enabled_) return;
  const double elapsed_s = started_.elapsed_ms() / 1000.0;
  if (elapsed_s < 1.0) return;
  constexpr int kWidth = 30;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int filled = int(fraction * kWidth + 0.5);
  const std::optional<double> left_s = seconds_left(fraction, elapsed_s);
  char left[32] = "";
  if (left_s) std::snprintf(left, sizeof left, ", %.0f s left", *left_s);
  std::fprintf(stderr, "\r[%s%s] %3d%%  %-24s %5.1f s%-14s", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, ' ').c_str(), int(fraction * 100 + 0.5), label.c_str(), elapsed_s, left);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r%*s\r", 78, "");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace raycast
