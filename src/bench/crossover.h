// Where a tree starts to beat the linear list in a sweep.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bench/sweep.h"

namespace raycast {

struct Crossover {
  AccelKind tree = AccelKind::kKdBvh;  // the structure compared with the linear list
  // "between": the tree is slower at below_n and faster at above_n and every larger N measured;
  // "at_first": faster at every N measured; "not_reached": not faster at the largest N timed.
  std::string status;
  std::optional<double> n;             // the interpolated N ("between"), or the first N ("at_first")
  std::optional<std::size_t> below_n;  // the sweep points around it ("between")
  std::optional<std::size_t> above_n;
};

// The smallest N from which tree is faster than linear at every larger N where both were
// timed. Between the two sweep points around it, log(linear / tree) is interpolated linearly
// in log N to where it is 0.
Crossover find_crossover(const std::vector<SweepPoint>& points, AccelKind tree);

}  // namespace raycast
