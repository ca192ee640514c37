#include "shapes/triangle.h"

namespace raycast {

namespace {

// A triangle is degenerate when the sine of its angle at a, |e1 x e2| / (|e1| |e2|), is at
// most this: the face is then a needle narrower than 1e-12 of its own length (or a point),
// which no ray can hit reliably in double precision. Being relative, it keeps tiny triangles.
constexpr double kDegenerateSine = 1e-12;

}  // namespace

Triangle::Triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal_a, const Vec3& normal_b,
                   const Vec3& normal_c)
    : a_(a),
      b_(b),
      c_(c),
      normal_a_(normal_a),
      normal_b_(normal_b),
      normal_c_(normal_c),
      edge_ab_(b - a),
      edge_ac_(c - a),
      degenerate_(is_degenerate(a, b, c)) {}

bool Triangle::is_degenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  // Squared on both sides, so no square root; coincident points give 0 <= 0.
  const Vec3 e1 = b - a;
  const Vec3 e2 = c - a;
  return e1.cross(e2).squaredNorm() <= kDegenerateSine * kDegenerateSine * e1.squaredNorm() * e2.squaredNorm();
}

// Möller–Trumbore: a point of the face is a + u e1 + v e2 (e1 = b - a, e2 = c - a), so a hit
// solves o + t d = a + u e1 + v e2, a 3x3 linear system [-d e1 e2] (t u v) = o - a. Cramer's
// rule writes each unknown as a triple product over det = e1 . (d x e2), sharing the cross
// products p = d x e2 and q = (o - a) x e1. det's sign only says which side the ray comes
// from, so both sides are hit; det = 0 means a ray in the face's plane, which misses.
// The hit is inside when u >= 0, v >= 0, u + v <= 1, and (1 - u - v, u, v) weight the normals.
std::optional<Hit> Triangle::intersect(const Ray& ray, const Interval& interval) const {
  if (degenerate_) return std::nullopt;
  const Vec3 p = ray.direction.cross(edge_ac_);
  const double det = edge_ab_.dot(p);
  if (det == 0) return std::nullopt;
  const double inv_det = 1.0 / det;

  const Vec3 to_origin = ray.origin - a_;
  const double u = to_origin.dot(p) * inv_det;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 q = to_origin.cross(edge_ab_);
  const double v = ray.direction.dot(q) * inv_det;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double t = edge_ac_.dot(q) * inv_det;
  if (!interval.contains(t)) return std::nullopt;

  Hit hit;
  hit.t = t;
  hit.point = ray.at(t);
  const Vec3 blend = (1 - u - v) * normal_a_ + u * normal_b_ + v * normal_c_;
  // Opposed vertex normals can cancel; the face normal is then the only honest direction.
  hit.normal = blend.squaredNorm() > 0 ? blend.normalized() : edge_ab_.cross(edge_ac_).normalized();
  hit.shape = this;
  return hit;
}

Box3 Triangle::bounds() const { return Box3(a_.cwiseMin(b_).cwiseMin(c_), a_.cwiseMax(b_).cwiseMax(c_)); }

}  // namespace raycast
