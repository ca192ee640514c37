// What the mesh loader promises of every mesh it returns (mesh_loader.cpp, triangle_mesh.h),
// checked by the fuzz targets that load meshes.
#pragma once

#include <cmath>

#include "fuzz_target.h"
#include "shapes/triangle.h"
#include "shapes/triangle_mesh.h"

namespace raycast {

inline void require_well_formed(const TriangleMesh& mesh) {
  require_property(mesh.normals.size() == mesh.positions.size(), "a mesh has one normal per position");
  for (const Vec3& normal : mesh.normals) {
    const double length = normal.norm();
    require_property(length == 0 || std::abs(length - 1) < 1e-9, "a mesh's normals are unit or zero");
  }
  for (const TriangleMesh::Face& face : mesh.faces) {
    for (std::uint32_t corner : face) require_property(corner < mesh.positions.size(), "faces index the positions");
    const Vec3& a = mesh.positions[face[0]];
    const Vec3& b = mesh.positions[face[1]];
    const Vec3& c = mesh.positions[face[2]];
    require_property(a.allFinite() && b.allFinite() && c.allFinite(), "a face's corners are finite");
    require_property(!Triangle::is_degenerate(a, b, c), "zero-area faces are left out");
  }
}

}  // namespace raycast
