// One face of a TriangleMesh, with a normal at each vertex interpolated across it.
#pragma once

#include <cstdint>

#include "shapes/shape.h"
#include "shapes/triangle_mesh.h"

namespace raycast {

class Triangle final : public Shape {
 public:
  // Face `face` of mesh, which must outlive the triangle and keep that face and its vertices
  // unchanged (the Scene owns its meshes for as long as its shapes). Zero-area faces are
  // skipped by the mesh loader (see is_degenerate).
  Triangle(const TriangleMesh& mesh, std::uint32_t face);

  // True when the three points span no area, so no ray can hit the face.
  static bool is_degenerate(const Vec3& a, const Vec3& b, const Vec3& c);

  std::optional<Hit> intersect(const Ray& ray, const Interval& interval) const override;
  Box3 bounds() const override;

  // The hit record intersect makes from the hit's t, u and v on the face with edges edge_ab and
  // edge_ac and vertex normals n0, n1, n2 (zero where unusable) of mesh: the packed structures
  // make it from their own copy of the edges, with the same arithmetic, so the same bits.
  static Hit hit_record(const Ray& ray, double t, double u, double v, const Vec3& edge_ab, const Vec3& edge_ac,
                        const TriangleMesh::Face& face, const TriangleMesh& mesh, const Shape* shape);

  // What the packed accelerators copy: the first vertex and the two edges from it. The edges
  // are worked out on each call, with the very subtraction a stored copy was made with.
  const Vec3& vertex_a() const { return vertex(0); }
  Vec3 edge_ab() const { return vertex(1) - vertex(0); }
  Vec3 edge_ac() const { return vertex(2) - vertex(0); }
  bool degenerate() const { return degenerate_; }

  const TriangleMesh& mesh() const { return *mesh_; }
  std::uint32_t face() const { return face_; }

 private:
  const Vec3& vertex(int corner) const { return mesh_->positions[mesh_->faces[face_][corner]]; }

  // A pointer, an index and a flag: 24 bytes with the vtable pointer, where copies of three
  // vertices, three normals and two edges took 208.
  const TriangleMesh* mesh_;  // not owned
  std::uint32_t face_;        // index into mesh_->faces
  bool degenerate_;           // is_degenerate of the face's vertices: intersect never divides
};

}  // namespace raycast
