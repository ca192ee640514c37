// The sphere's hit-or-miss question, written once for any arithmetic type T: double for
// sphere_nearest_t, and a vector of doubles for the packed loops, which ask it of four spheres at
// once and settle only the spheres it does not rule out. The same operations in the same order
// (and -ffp-contract=off) give the same bits on either path, so the loops rule out exactly the
// spheres that sphere_nearest_t misses.
#pragma once

namespace raycast {

// (Results go through a reference, not a returned vector, whose passing depends on the SIMD of
// the caller.)
template <typename T>
inline void squared_length(const T v[3], T& length_squared) {
  length_squared = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
}

// The ray o + t d meets the sphere (C, r) where a t^2 + 2 h t + c = 0, with a = d.d, h = (o - C).d
// and c = |o - C|^2 - r^2. Its quarter discriminant h^2 - a c equals a r^2 - |(o - C) x d|^2
// (Lagrange's identity), which needs neither a division nor a square root and does not cancel two
// large numbers for a far ray. Negative: the line passes the sphere by.
template <typename T>
inline void sphere_discriminant(const T to_origin[3], const T d[3], double direction_squared, const T& radius_squared,
                                T& discriminant) {
  const T cross[3] = {to_origin[1] * d[2] - to_origin[2] * d[1], to_origin[2] * d[0] - to_origin[0] * d[2],
                      to_origin[0] * d[1] - to_origin[1] * d[0]};
  T cross_squared;
  squared_length(cross, cross_squared);
  discriminant = direction_squared * radius_squared - cross_squared;
}

}  // namespace raycast
