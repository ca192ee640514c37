// The capped cylinder's hit-or-miss question, written once for any arithmetic type T: double for
// cylinder_nearest_t, and a vector of doubles for the packed loops, which ask it of four cylinders
// at once and settle only the cylinders it does not rule out. The same operations in the same
// order (and -ffp-contract=off) give the same bits on either path.
#pragma once

#include <cmath>

#include "shapes/sphere_kernel.h"

namespace raycast {

// Below this value of |d_perp|^2 / |d|^2 (an angle of 1e-10 rad) the ray is treated as
// parallel to the axis: its side hits, if any, lie ~1e10 radii away, beyond any scene.
constexpr double kCylinderParallelTolerance = 1e-20;

// The cylinder's height |A| and unit axis w = A / |A|, which the packing works out once.
inline void cylinder_frame(const double axis[3], double& height, double axis_unit[3]) {
  double axis_squared = 0;
  squared_length(axis, axis_squared);
  height = std::sqrt(axis_squared);
  for (int i = 0; i < 3; ++i) axis_unit[i] = axis[i] / height;
}

// The ray split into its parts along the unit axis w and perpendicular to it, from the base B.
template <typename T>
struct CylinderSide {
  T origin_axial, direction_axial;        // (o - B).w and d.w
  T origin_perp[3], direction_perp[3];    // perp(o - B) and perp(d)
  T a;                                    // |perp(d)|^2
  T discriminant;                         // the side's quadratic's, as sphere_discriminant's
};

// The infinite side is |perp(o - B) + t perp(d)| = r, a quadratic a t^2 + 2 h t + c = 0 like the
// sphere's, whose quarter discriminant is a r^2 - |perp(o - B) x perp(d)|^2 (Lagrange's identity).
template <typename T>
inline void cylinder_side(const T base[3], const T axis_unit[3], const T& radius_squared, const T o[3], const T d[3],
                          CylinderSide<T>& k) {
  const T to_origin[3] = {o[0] - base[0], o[1] - base[1], o[2] - base[2]};
  k.origin_axial = to_origin[0] * axis_unit[0] + to_origin[1] * axis_unit[1] + to_origin[2] * axis_unit[2];
  k.direction_axial = d[0] * axis_unit[0] + d[1] * axis_unit[1] + d[2] * axis_unit[2];
  for (int i = 0; i < 3; ++i) {
    k.origin_perp[i] = to_origin[i] - k.origin_axial * axis_unit[i];
    k.direction_perp[i] = d[i] - k.direction_axial * axis_unit[i];
  }
  squared_length(k.direction_perp, k.a);
  const T* p = k.origin_perp;
  const T* q = k.direction_perp;
  const T cross[3] = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
  T cross_squared;
  squared_length(cross, cross_squared);
  k.discriminant = k.a * radius_squared - cross_squared;
}

}  // namespace raycast
