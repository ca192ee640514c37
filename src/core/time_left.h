// How long a run that has done fraction of its work in elapsed_s seconds still needs, if it
// goes on at the same pace: for the progress bar and the timing's overlay line.
#pragma once

#include <optional>

namespace raycast {

// Nothing until there is enough to go by (1% of the work, or a second).
inline std::optional<double> seconds_left(double fraction, double elapsed_s) {
  if (!(fraction >= 0.01) || elapsed_s < 1.0) return std::nullopt;
  if (fraction >= 1) return 0.0;
  return elapsed_s * (1 - fraction) / fraction;
}

}  // namespace raycast
