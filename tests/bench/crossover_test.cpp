// find_crossover on synthetic sweeps built so that the answer is known: ratios that meet half-way
// in log N at a round number, a tree that wins, loses and wins again, equal times, and points that
// were not timed or lack the tree. sweep_test.cpp has the plain between / at_first / not_reached.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <vector>

#include "bench/crossover.h"

using namespace raycast;

namespace {

// A sweep point with the median ms of the linear list and of the KdBVH (none: not timed).
SweepPoint point(std::size_t n, std::optional<double> linear_ms, std::optional<double> kdbvh_ms) {
  SweepPoint p;
  p.n = n;
  SweepAccel linear;
  linear.kind = AccelKind::kLinear;
  linear.ms = linear_ms;
  SweepAccel kdbvh;
  kdbvh.kind = AccelKind::kKdBvh;
  kdbvh.ms = kdbvh_ms;
  p.accels = {linear, kdbvh};
  return p;
}

}  // namespace

TEST_CASE("Crossover: ratios of 1/2 and 2 at N = 100 and 10000 meet at their geometric mean, N = 1000",
          "[bench][crossover]") {
  // log(linear / tree) is -log 2 at log 100 and +log 2 at log 10000: zero half-way, at log 1000.
  const Crossover c = find_crossover({point(10, 1, 8), point(100, 1, 2), point(10000, 4, 2)}, AccelKind::kKdBvh);
  CHECK(c.tree == AccelKind::kKdBvh);
  CHECK(c.status == "between");
  REQUIRE(c.n);
  CHECK(*c.n == Approx(1000).epsilon(1e-9));
  CHECK(c.below_n == std::size_t(100));
  CHECK(c.above_n == std::size_t(10000));
}

TEST_CASE("Crossover: a ratio of 1/8 below and 2 above puts it three quarters of the way in log N",
          "[bench][crossover]") {
  // -3 log 2 at N = 1, +log 2 at N = 10^5: zero at 3/4 of the way, N = 10^(15/4).
  const Crossover c = find_crossover({point(1, 1, 8), point(100000, 2, 1)}, AccelKind::kKdBvh);
  CHECK(c.status == "between");
  CHECK(*c.n == Approx(std::pow(10.0, 15.0 / 4.0)));
}

TEST_CASE("Crossover: a tree that wins, loses again, then wins, crosses over after its last loss",
          "[bench][crossover]") {
  const Crossover c =
      find_crossover({point(10, 4, 1), point(100, 1, 2), point(1000, 2, 1), point(10000, 8, 1)}, AccelKind::kKdBvh);
  CHECK(c.status == "between");
  CHECK(c.below_n == std::size_t(100));  // not 10: it must be faster at every larger N
  CHECK(c.above_n == std::size_t(1000));
  // 1/2 at 100 and 2 at 1000: half-way in log N.
  CHECK(*c.n == Approx(std::sqrt(100.0 * 1000.0)));
}

TEST_CASE("Crossover: equal times are not faster, and the crossover then sits on that point", "[bench][crossover]") {
  // log ratio 0 at N = 10 exactly: the interpolation ends where it starts.
  const Crossover c = find_crossover({point(10, 3, 3), point(100, 6, 3)}, AccelKind::kKdBvh);
  CHECK(c.status == "between");
  CHECK(*c.n == Approx(10.0));
  CHECK(c.below_n == std::size_t(10));
  // Equal at the largest N: not reached.
  const Crossover tie = find_crossover({point(10, 1, 2), point(100, 3, 3)}, AccelKind::kKdBvh);
  CHECK(tie.status == "not_reached");
  CHECK_FALSE(tie.n);
  CHECK_FALSE(tie.below_n);
  CHECK_FALSE(tie.above_n);
}

TEST_CASE("Crossover: points where either was not timed, or the tree is missing, are left out", "[bench][crossover]") {
  // The linear list not timed at 1000 (above --linear-max-n): the answer is from 10 and 100 alone.
  const Crossover untimed =
      find_crossover({point(10, 1, 2), point(100, 4, 2), point(1000, std::nullopt, 1)}, AccelKind::kKdBvh);
  CHECK(untimed.status == "between");
  CHECK(untimed.above_n == std::size_t(100));
  CHECK(*untimed.n == Approx(std::sqrt(10.0 * 100.0)));
  // Asked about the BVH, which these points lack: nothing to go by.
  const Crossover missing = find_crossover({point(10, 1, 2), point(100, 4, 2)}, AccelKind::kBvh);
  CHECK(missing.tree == AccelKind::kBvh);
  CHECK(missing.status == "not_reached");
  CHECK_FALSE(missing.n);
  // No points at all.
  CHECK(find_crossover({}, AccelKind::kKdBvh).status == "not_reached");
}

TEST_CASE("Crossover: faster at every N means at the first N, with no points around it", "[bench][crossover]") {
  const Crossover c = find_crossover({point(3, 1.0001, 1), point(30, 5, 1)}, AccelKind::kKdBvh);
  CHECK(c.status == "at_first");
  CHECK(c.n == 3.0);
  CHECK_FALSE(c.below_n);
  CHECK_FALSE(c.above_n);
}
