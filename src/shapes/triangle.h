// A triangle with a normal at each vertex, interpolated across its face.
#pragma once

#include "shapes/shape.h"

namespace raycast {

class Triangle final : public Shape {
 public:
  // Vertices and their unit normals, world space. Zero-area triangles are skipped by the
  // mesh loader (see is_degenerate).
  Triangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal_a, const Vec3& normal_b,
           const Vec3& normal_c);

  // True when the three points span no area, so no ray can hit the face.
  static bool is_degenerate(const Vec3& a, const Vec3& b, const Vec3& c);

  std::optional<Hit> intersect(const Ray& ray, const Interval& interval) const override;
  Box3 bounds() const override;

  // What the packed accelerators copy: the first vertex and the two edges from it.
  const Vec3& vertex_a() const { return a_; }
  const Vec3& edge_ab() const { return edge_ab_; }
  const Vec3& edge_ac() const { return edge_ac_; }
  bool degenerate() const { return degenerate_; }

 private:
  Vec3 a_, b_, c_;                       // vertices, world space
  Vec3 normal_a_, normal_b_, normal_c_;  // unit vertex normals, world space
  Vec3 edge_ab_, edge_ac_;               // world space, b - a and c - a
  bool degenerate_;                      // is_degenerate(a, b, c): intersect never divides
};

}  // namespace raycast
