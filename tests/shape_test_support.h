// Comparisons the shape tests share: hand-computed values are exact up to rounding.
#pragma once

#include <catch2/catch.hpp>

#include "core/math.h"

namespace raycast {

inline Approx exactly(double x) { return Approx(x).epsilon(1e-12).margin(1e-12); }

inline void check_vec(const Vec3& actual, const Vec3& expected) {
  INFO("actual " << actual.transpose() << ", expected " << expected.transpose());
  for (int i = 0; i < 3; ++i) CHECK(actual[i] == exactly(expected[i]));
}

}  // namespace raycast
