#include "bench/crossover.h"

#include <cmath>

namespace raycast {
namespace {

// Median ms per frame of the linear list and of the tree at one sweep point.
struct TimedPair {
  std::size_t n = 0;
  double linear_ms = 0, tree_ms = 0;
};

std::vector<TimedPair> timed_pairs(const std::vector<SweepPoint>& points, AccelKind tree) {
  std::vector<TimedPair> timed;
  for (const SweepPoint& point : points) {
    const SweepAccel* linear = find_accel(point, AccelKind::kLinear);
    const SweepAccel* other = find_accel(point, tree);
    if (linear && other && linear->ms && other->ms) timed.push_back({point.n, *linear->ms, *other->ms});
  }
  return timed;
}

}  // namespace

Crossover find_crossover(const std::vector<SweepPoint>& points, AccelKind tree) {
  const std::vector<TimedPair> timed = timed_pairs(points, tree);
  Crossover crossover;
  crossover.tree = tree;
  std::size_t first_faster = timed.size();  // start of the run of "tree faster" points at the end
  while (first_faster > 0 && timed[first_faster - 1].tree_ms < timed[first_faster - 1].linear_ms) --first_faster;
  if (first_faster == timed.size()) {
    crossover.status = "not_reached";
    return crossover;
  }
  if (first_faster == 0) {
    crossover.status = "at_first";
    crossover.n = double(timed[0].n);
    return crossover;
  }
  const TimedPair& below = timed[first_faster - 1];
  const TimedPair& above = timed[first_faster];
  const double log_ratio_below = std::log(below.linear_ms / below.tree_ms);  // <= 0: the tree not faster
  const double log_ratio_above = std::log(above.linear_ms / above.tree_ms);  // > 0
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
