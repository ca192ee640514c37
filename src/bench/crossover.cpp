#include "bench/crossover.h"

#include <cmath>

namespace raycast {

Crossover find_crossover(const std::vector<SweepPoint>& points) {
  std::vector<const SweepPoint*> timed;
  for (const SweepPoint& point : points)
    if (point.linear_ms) timed.push_back(&point);

  Crossover crossover;
  std::size_t first_faster = timed.size();  // start of the run of "kdbvh faster" points at the end
  while (first_faster > 0 && timed[first_faster - 1]->kdbvh_ms < *timed[first_faster - 1]->linear_ms) --first_faster;
  if (first_faster == timed.size()) {
    crossover.status = "not_reached";
    return crossover;
  }
  if (first_faster == 0) {
    crossover.status = "at_first";
    crossover.n = double(timed[0]->n);
    return crossover;
  }
  const SweepPoint& below = *timed[first_faster - 1];
  const SweepPoint& above = *timed[first_faster];
  const double log_ratio_below = std::log(*below.linear_ms / below.kdbvh_ms);  // <= 0: kdbvh not faster
  const double log_ratio_above = std::log(*above.linear_ms / above.kdbvh_ms);  // > 0
  const double log_n_below = std::log(double(below.n));
  const double log_n_above = std::log(double(above.n));
  const double fraction = -log_ratio_below / (log_ratio_above - log_ratio_below);
  crossover.status = "between";
  crossover.n = std::exp(log_n_below + fraction * (log_n_above - log_n_below));
  crossover.below_n = below.n;
  crossover.above_n = above.n;
  return crossover;
}

}  // namespace raycast
