// The neighbouring float or double, by stepping the bit pattern: what std::nextafter gives for
// finite values and +inf, without its library call in the hot loops (the KdBVH's Minimizer
// rounds every box's entry distance with it, and the packed loops every closest t).
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>

namespace raycast {

namespace detail {

template <typename Real, typename Bits>
Real step(Real x, bool up) {
  if (x == 0) return up ? std::numeric_limits<Real>::denorm_min() : -std::numeric_limits<Real>::denorm_min();
  Bits bits;
  std::memcpy(&bits, &x, sizeof bits);
  // IEEE magnitudes are ordered like their bit patterns: away from zero is one more.
  const bool away_from_zero = (x > 0) == up;
  bits = away_from_zero ? bits + 1 : bits - 1;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

}  // namespace detail

// x finite or infinite, not NaN. next_up(max) is +inf; next_down(+inf) is the largest finite.
inline float next_float_up(float x) {
  return x == std::numeric_limits<float>::infinity() ? x : detail::step<float, std::uint32_t>(x, true);
}
inline float next_float_down(float x) {
  return x == -std::numeric_limits<float>::infinity() ? x : detail::step<float, std::uint32_t>(x, false);
}
inline double next_double_up(double x) {
  return x == std::numeric_limits<double>::infinity() ? x : detail::step<double, std::uint64_t>(x, true);
}

}  // namespace raycast
