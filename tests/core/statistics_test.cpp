// The summaries timings are reported with, against values worked out by hand.
#include <catch2/catch.hpp>

#include <vector>

#include "core/statistics.h"

using namespace raycast;

TEST_CASE("Statistics: no values average and median to 0, one value to itself", "[core][statistics]") {
  CHECK(average({}) == 0.0);
  CHECK(median({}) == 0.0);
  CHECK(average({7.25}) == 7.25);
  CHECK(median({7.25}) == 7.25);
  CHECK(median({-3.0}) == -3.0);
}

TEST_CASE("Statistics: the average is the sum over the count", "[core][statistics]") {
  CHECK(average({1, 2, 3, 4}) == 2.5);  // 10 / 4
  CHECK(average({-1, 1}) == 0.0);
  CHECK(average({0.5, 0.25, 0.25}) == Approx(1.0 / 3));
  CHECK(average({1e6, 1e6, 1e6, 1e6, 1e6}) == 1e6);
}

TEST_CASE("Statistics: the median of an odd count is the middle value of the sorted values", "[core][statistics]") {
  CHECK(median({5, 1, 3}) == 3.0);
  CHECK(median({9, 2, 7, 4, 5}) == 5.0);  // sorted: 2 4 5 7 9
  CHECK(median({-1, -5, -3}) == -3.0);
  CHECK(median({2, 2, 9}) == 2.0);
}

TEST_CASE("Statistics: the median of an even count is the mean of the middle two", "[core][statistics]") {
  CHECK(median({4, 1, 3, 2}) == 2.5);  // sorted: 1 2 | 3 4
  CHECK(median({1, 100}) == 50.5);
  CHECK(median({-3, -1}) == -2.0);
  CHECK(median({2, 2, 2, 9}) == 2.0);               // 2 2 | 2 9
  CHECK(median({10, 40, 20, 30, 60, 50}) == 35.0);  // 30 and 40
}

TEST_CASE("Statistics: one slow outlier moves the average but not the median", "[core][statistics]") {
  const std::vector<double> frame_ms = {10, 11, 9, 1000, 10};
  CHECK(average(frame_ms) == Approx(208.0));  // 1040 / 5
  CHECK(median(frame_ms) == 10.0);            // sorted: 9 10 10 11 1000
}

TEST_CASE("Statistics: the median of the numbers 1 to n in any order is (n + 1) / 2", "[core][statistics]") {
  for (const int n : {100, 101}) {
    std::vector<double> values;
    for (int i = 0; i < n; ++i) values.push_back(double((i * 37) % n + 1));  // 37 is prime to both: a shuffle
    INFO(n << " values");
    CHECK(median(values) == (n + 1) / 2.0);
    CHECK(average(values) == (n + 1) / 2.0);
  }
}
