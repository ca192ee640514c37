#include "shapes/triangle_mesh.h"

namespace raycast {

std::uint32_t TriangleMesh::add_face(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal_a,
                                     const Vec3& normal_b, const Vec3& normal_c) {
  const auto first = std::uint32_t(positions.size());
  positions.insert(positions.end(), {a, b, c});
  normals.insert(normals.end(), {normal_a, normal_b, normal_c});
  faces.push_back({first, first + 1, first + 2});
  return std::uint32_t(faces.size() - 1);
}

}  // namespace raycast
