#include "app/progress_bar.h"

#include <algorithm>
#include <cstdio>

#include <unistd.h>

namespace raycast {

ProgressBar::ProgressBar(bool enabled)
    : enabled_(enabled && isatty(STDERR_FILENO)) {}

void ProgressBar::update(double fraction, const std::string& label) {
  if (!enabled_) return;
  const double elapsed_s = started_.elapsed_ms() / 1000.0;
  if (elapsed_s < 1.0) return;
  constexpr int kWidth = 30;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int filled = int(fraction * kWidth + 0.5);
  std::fprintf(stderr, "\r[%s%s] %3d%%  %-24s %5.1f s", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, ' ').c_str(), int(fraction * 100 + 0.5), label.c_str(), elapsed_s);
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
