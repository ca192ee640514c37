// How long a run that has done fraction of its work in elapsed_s seconds still needs, if it
// goes on at the same pace: for the progress bar and the overlay's render and timing lines.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

namespace raycast {

// Nothing until there is enough to go by (1% of the work, or a second).
inline std::optional<double> seconds_left(double fraction, double elapsed_s) {
  if (!(fraction >= 0.01) || elapsed_s < 1.0) return std::nullopt;
  if (fraction >= 1) return 0.0;
  return elapsed_s * (1 - fraction) / fraction;
}

// "42 s", "1.5 s", "350 ms", "12 min": as precise as a person waiting needs.
inline std::string duration_text(double seconds) {
  char text[32];
  if (seconds >= 120)
    std::snprintf(text, sizeof text, "%.0f min", seconds / 60);
  else if (seconds >= 10)
    std::snprintf(text, sizeof text, "%.0f s", seconds);
  else if (seconds >= 1)
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  else
    std::snprintf(text, sizeof text, "%.0f ms", seconds * 1000);
  return text;
}

// "3 s left" (whole seconds, minutes from two on), or "" while seconds_left has nothing to go by.
inline std::string time_left_text(double fraction, double elapsed_s) {
  const std::optional<double> left_s = seconds_left(fraction, elapsed_s);
  if (!left_s) return "";
  char text[32];
  if (*left_s >= 120)
    std::snprintf(text, sizeof text, "%.0f min left", *left_s / 60);
  else
    std::snprintf(text, sizeof text, "%.0f s left", *left_s);
  return text;
}

// "rendering 40%, 3 s left": what is running, how much of it is done, and how long the rest takes.
inline std::string progress_text(const std::string& what, double fraction, double elapsed_s) {
  char text[96];
  std::snprintf(text, sizeof text, "%s %d%%", what.c_str(), int(100 * fraction + 1e-9));  // floor: 100% only when done
  const std::string left = time_left_text(fraction, elapsed_s);
  return left.empty() ? text : text + (", " + left);
}

}  // namespace raycast
