// The neighbouring float or double, by stepping the bit pattern: what std::nextafter gives for
// finite values and +inf, without its library call in the hot loops (the KdBVH's Minimizer
// rounds every box's entry distance with it, the packed loops every closest t, and the BVH's
// builder every shape's bounds).
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>

#include <emmintrin.h>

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

// Three doubles as SSE2 (part of every x86-64) holds them: x and y in one register, z and 0 in
// another.
struct DoubleXyz {
  __m128d xy, z;
};
inline DoubleXyz load_xyz(const double* xyz) { return {_mm_loadu_pd(xyz), _mm_load_sd(xyz + 2)}; }

// float_at_most (up false) or float_at_least (up true) of x, y and z at once, in the first three
// lanes (the fourth 0): the same steps on the same bits, in one sequence of SSE2 instructions
// instead of three scalar ones. For the builders' boxes, whose corners are rounded by the million.
inline __m128 floats_outwards(const DoubleXyz& x, bool up) {
  const __m128 rounded = _mm_movelh_ps(_mm_cvtpd_ps(x.xy), _mm_cvtpd_ps(x.z));
  const __m128d back_xy = _mm_cvtps_pd(rounded), back_z = _mm_cvtps_pd(_mm_movehl_ps(rounded, rounded));
  const __m128d past_xy = up ? _mm_cmplt_pd(back_xy, x.xy) : _mm_cmpgt_pd(back_xy, x.xy);
  const __m128d past_z = up ? _mm_cmplt_pd(back_z, x.z) : _mm_cmpgt_pd(back_z, x.z);
  // The comparisons' 64-bit masks as 32-bit ones, lane by lane.
  const __m128i past =
      _mm_castps_si128(_mm_shuffle_ps(_mm_castpd_ps(past_xy), _mm_castpd_ps(past_z), _MM_SHUFFLE(2, 0, 2, 0)));
  const __m128i bits = _mm_castps_si128(rounded);
  // -1 for a negative float, +1 for a positive one: the step away from zero, where it is taken.
  const __m128i away = _mm_and_si128(past, _mm_or_si128(_mm_srai_epi32(bits, 31), _mm_set1_epi32(1)));
  return _mm_castsi128_ps(up ? _mm_add_epi32(bits, away) : _mm_sub_epi32(bits, away));
}

}  // namespace raycast
