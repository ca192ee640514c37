// The vertices one mesh's triangles share, and its faces as indices into them (pbrt-v4's
// TriangleMesh). A Triangle shape is then only a reference to its mesh and face: a closed mesh
// has about half as many vertices as faces, so this holds each position and normal once where
// per-triangle copies held it six times.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/math.h"

namespace raycast {

struct TriangleMesh {
  using Face = std::array<std::uint32_t, 3>;  // indices into positions and normals

  std::vector<Vec3> positions;  // world space
  // World space, one per position: unit, or zero where the file's normal was unusable, in
  // which case the face normal of each face that uses the vertex stands in.
  std::vector<Vec3> normals;
  std::vector<Face> faces;

  // Appends three vertices of their own and a face over them; returns the face's index. For
  // triangles that share nothing (tests, the benchmark's random scenes).
  std::uint32_t add_face(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& normal_a, const Vec3& normal_b,
                         const Vec3& normal_c);
};

}  // namespace raycast
