// The neighbouring float or double, by stepping the bit pattern: what std::nextafter gives for
// finite values and +inf, without its library call in the hot loops (the KdBVH's Minimizer
// rounds every box's entry distance with it, the packed loops every closest t, and the BVH's
// builder every shape's bounds).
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

// x rounded to a float outwards: the largest float at most x, and the smallest at least x. No
// branch on which way float() rounded: for a scene's coordinates that is a coin toss, and a
// branch on it is mispredicted half the time. The step is taken on the bits, where a float's
// magnitude grows with its pattern: one more away from zero (from -0, the least negative), one
// less toward it (from +inf, the largest float). x may be infinite; a NaN stays one.
inline float float_at_most(double x) {
  const float rounded = static_cast<float>(x);
  std::uint32_t bits;
  std::memcpy(&bits, &rounded, sizeof bits);
  const std::uint32_t negative = bits >> 31, step_down = double(rounded) > x;
  bits += step_down * (2 * negative - 1);  // +1 for a negative float, -1 (mod 2^32) for a positive one
  float stepped;
  std::memcpy(&stepped, &bits, sizeof stepped);
  return stepped;
}
inline float float_at_least(double x) {
  const float rounded = static_cast<float>(x);
  std::uint32_t bits;
  std::memcpy(&bits, &rounded, sizeof bits);
  const std::uint32_t negative = bits >> 31, step_up = double(rounded) < x;
  bits += step_up * (1 - 2 * negative);  // +1 for a positive float, -1 (mod 2^32) for a negative one
  float stepped;
  std::memcpy(&stepped, &bits, sizeof stepped);
  return stepped;
}

}  // namespace raycast
