// Möller–Trumbore written once, for any arithmetic type T: double for Triangle::intersect, and
// a vector of doubles (GCC's vector extensions) for the packed loops that test several
// triangles at once. Both run the same operations in the same order, so a triangle's numbers
// are bit for bit the same whichever path computed them; the build keeps -ffp-contract=off so
// that no multiply-add is fused on one path and not on the other.
#pragma once

#include <cmath>

namespace raycast {

// The ray o + t d against the triangle a + u e1 + v e2 (e1 = b - a, e2 = c - a): a point of
// the face solves the 3x3 system [-d e1 e2] (t u v) = o - a, and Cramer's rule writes each
// unknown as a triple product over det = e1 . (d x e2), sharing p = d x e2 and q = (o - a) x e1:
// u = u_num / det, v = v_num / det, t = t_num / det. This first stage computes the numerators
// and det, and needs no division.
template <typename T>
struct TriangleNumerators {
  T det, u_num, v_num, t_num;
};

// The numerators' terms that do not depend on the ray's direction: s = o - a, q = s x e1 and
// t_num = e2 . q. Rays from one eye (a frame's primary rays) share them, so a packet computes
// them once per triangle.
template <typename T>
struct TriangleOriginTerms {
  T s[3], q[3], t_num;
};

template <typename T>
inline void triangle_origin_terms(const T o[3], const T a[3], const T e1[3], const T e2[3], TriangleOriginTerms<T>& k) {
  for (int axis = 0; axis < 3; ++axis) k.s[axis] = o[axis] - a[axis];
  k.q[0] = k.s[1] * e1[2] - k.s[2] * e1[1];
  k.q[1] = k.s[2] * e1[0] - k.s[0] * e1[2];
  k.q[2] = k.s[0] * e1[1] - k.s[1] * e1[0];
  k.t_num = e2[0] * k.q[0] + e2[1] * k.q[1] + e2[2] * k.q[2];
}

// The rest, from the direction: p = d x e2, det, u_num and v_num.
template <typename T>
inline void triangle_direction_terms(const T d[3], const T e1[3], const T e2[3], const TriangleOriginTerms<T>& k,
                                     TriangleNumerators<T>& n) {
  const T p[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]};
  n.det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
  n.u_num = k.s[0] * p[0] + k.s[1] * p[1] + k.s[2] * p[2];
  n.v_num = d[0] * k.q[0] + d[1] * k.q[1] + d[2] * k.q[2];
  n.t_num = k.t_num;
}

template <typename T>
inline void triangle_numerators(const T o[3], const T d[3], const T a[3], const T e1[3], const T e2[3],
                                TriangleNumerators<T>& n) {
  TriangleOriginTerms<T> k;
  triangle_origin_terms(o, a, e1, e2, k);
  triangle_direction_terms(d, e1, e2, k, n);
}

// The second stage, the decision: det's sign only says which side the ray comes from, so both
// sides count; det = 0 (a ray in the face's plane) misses. Inside the face u >= 0, v >= 0 and
// u + v <= 1, and the hit must lie in t_min < t < t_max. True with t, u, v when it hits.
inline bool triangle_hit(const TriangleNumerators<double>& n, double t_min, double t_max, double& t, double& u,
                         double& v) {
  if (n.det == 0) return false;
  const double inv_det = 1.0 / n.det;
  u = n.u_num * inv_det;
  v = n.v_num * inv_det;
  t = n.t_num * inv_det;
  return u >= 0 && u <= 1 && v >= 0 && u + v <= 1 && t > t_min && t < t_max;
}

// The same decision without dividing, for many triangles at once: may_hit is true (in each
// lane) where triangle_hit may say yes, false only where it certainly says no. (Results go
// through a reference, not a returned vector, whose passing depends on the SIMD of the caller.) Multiplying by the sign
// of det turns each test into one on numerators; the margins cover the two roundings (1 / det, then the product) that
// triangle_hit adds, and a product that underflows to -0.
template <typename T, typename Mask>
inline void triangle_may_hit(const TriangleNumerators<T>& n, double t_min, double t_max, Mask& may_hit) {
  constexpr double kRounding = 1e-12;    // relative, far above the few ulps at stake
  constexpr double kUnderflow = 1e-300;  // relative to |det|: u_num / det below this rounds to 0
  const T sign = (n.det < 0.0) ? T{} - 1.0 : T{} + 1.0;
  const T abs_det = n.det * sign;
  const T u = n.u_num * sign, v = n.v_num * sign, t = n.t_num * sign;
  const T slack = abs_det * kUnderflow;
  may_hit = (n.det != 0.0) & (u >= -slack) & (v >= -slack) & (u + v <= abs_det * (1 + 4 * kRounding)) &
            (t > abs_det * (t_min - std::abs(t_min) * kRounding)) &
            (t < abs_det * (t_max + std::abs(t_max) * kRounding));
}

}  // namespace raycast
