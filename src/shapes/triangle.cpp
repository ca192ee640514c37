#include "shapes/triangle.h"

#include "shapes/triangle_kernel.h"

namespace raycast {

namespace {

// A triangle is degenerate when the sine of its angle at a, |e1 x e2| / (|e1| |e2|), is at
// most this: the face is then a needle narrower than 1e-12 of its own length (or a point),
// which no ray can hit reliably in double precision. Being relative, it keeps tiny triangles.
constexpr double kDegenerateSine = 1e-12;

}  // namespace

Triangle::Triangle(const TriangleMesh& mesh, std::uint32_t face)
    : mesh_(&mesh), face_(face), degenerate_(is_degenerate(vertex(0), vertex(1), vertex(2))) {}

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
  const Vec3& a = vertex(0);
  const Vec3 edge_ab = vertex(1) - a;
  const Vec3 edge_ac = vertex(2) - a;
  TriangleNumerators<double> numerators;
  triangle_numerators(ray.origin.data(), ray.direction.data(), a.data(), edge_ab.data(), edge_ac.data(), numerators);
  double t = 0, u = 0, v = 0;
  if (!triangle_hit(numerators, interval.min, interval.max, t, u, v)) return std::nullopt;
  return hit_record(ray, t, u, v, edge_ab, edge_ac, mesh_->faces[face_], *mesh_, this);
}

Hit Triangle::hit_record(const Ray& ray, double t, double u, double v, const Vec3& edge_ab, const Vec3& edge_ac,
                         const TriangleMesh::Face& face, const TriangleMesh& mesh, const Shape* shape) {
  Hit hit;
  hit.t = t;
  hit.point = ray.at(t);
  // The face normal stands in for a vertex whose file normal was unusable (stored as zero), and
  // for a blend of opposed vertex normals that cancel: it is then the only honest direction.
  const auto face_normal = [&] { return Vec3(edge_ab.cross(edge_ac).normalized()); };
  const auto vertex_normal = [&](int corner) {
    const Vec3& n = mesh.normals[face[std::size_t(corner)]];
    return (n.array() == 0).all() ? face_normal() : n;
  };
  const Vec3 blend = (1 - u - v) * vertex_normal(0) + u * vertex_normal(1) + v * vertex_normal(2);
  hit.normal = blend.squaredNorm() > 0 ? blend.normalized() : face_normal();
  hit.shape = shape;
  return hit;
}

Box3 Triangle::bounds() const {
  const Vec3& a = vertex(0);
  const Vec3& b = vertex(1);
  const Vec3& c = vertex(2);
  return Box3(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c));
}

}  // namespace raycast
