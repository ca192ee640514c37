#include "shapes/triangle.h"

#include "shapes/triangle_kernel.h"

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

// Möller–Trumbore (triangle_kernel.h, shared with the packed loops); (1 - u - v, u, v) weight
// the vertex normals.
std::optional<Hit> Triangle::intersect(const Ray& ray, const Interval& interval) const {
  if (degenerate_) return std::nullopt;
  TriangleNumerators<double> numerators;
  triangle_numerators(ray.origin.data(), ray.direction.data(), a_.data(), edge_ab_.data(), edge_ac_.data(),
                      numerators);
  double t = 0, u = 0, v = 0;
  if (!triangle_hit(numerators, interval.min, interval.max, t, u, v)) return std::nullopt;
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
