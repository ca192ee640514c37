// The slab test of a box, written once for any arithmetic type T: double for box_nearest_t, and a
// vector of doubles for the packed loops, which run it on four boxes at once and settle only the
// boxes it does not rule out. The same operations and comparisons in the same order (and
// -ffp-contract=off) give the same bits on either path.
#pragma once

#include <limits>

namespace raycast {

// Where the ray o + t d enters and leaves the box [lo, hi], and through which axis' faces.
template <typename T>
struct BoxCrossing {
  T t_enter, t_exit;
  T enter_axis, exit_axis;  // 0, 1 or 2; -1 while no axis bounds the range
};

// The box is the intersection of three slabs lo_i <= x_i <= hi_i; along the ray each slab is the
// t-range between its two planes, and the box is the overlap of the three ranges: it starts at the
// largest entry and ends at the smallest exit (pbrt's slab test). inverse_direction is 1 / d per
// axis. A zero direction component gives +-inf, or NaN (0 * inf) when the origin lies on that
// plane; entries and exits are ordered by the sign of 1/d, not by comparing them (-0 gives -inf,
// so the sign of zero is honoured), and updated only by "is strictly better" comparisons, which are
// false for NaN, so such an axis never wins.
template <typename T>
inline void box_crossing(const T lo[3], const T hi[3], const T o[3], const T inverse_direction[3], BoxCrossing<T>& k) {
  k.t_enter = T{} - std::numeric_limits<double>::infinity();
  k.t_exit = T{} + std::numeric_limits<double>::infinity();
  k.enter_axis = T{} - 1.0;
  k.exit_axis = T{} - 1.0;
  for (int i = 0; i < 3; ++i) {
    const T to_lo = (lo[i] - o[i]) * inverse_direction[i];
    const T to_hi = (hi[i] - o[i]) * inverse_direction[i];
    const auto backwards = inverse_direction[i] < 0.0;
    const T t_near = backwards ? to_hi : to_lo;
    const T t_far = backwards ? to_lo : to_hi;
    const auto later_entry = t_near > k.t_enter;
    k.t_enter = later_entry ? t_near : k.t_enter;
    k.enter_axis = later_entry ? T{} + double(i) : k.enter_axis;
    const auto earlier_exit = t_far < k.t_exit;
    k.t_exit = earlier_exit ? t_far : k.t_exit;
    k.exit_axis = earlier_exit ? T{} + double(i) : k.exit_axis;
  }
}

}  // namespace raycast
