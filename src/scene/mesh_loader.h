// Reads a mesh file with Assimp into one TriangleMesh, and makes a Triangle shape of each face.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "shapes/shape.h"
#include "shapes/triangle_mesh.h"

namespace raycast {

// Thrown when a file is missing, unreadable or holds no triangles; what() says why,
// without a file/line prefix (the scene reader adds that).
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoadedMesh {
  std::unique_ptr<TriangleMesh> mesh;             // what the triangles refer to: keep it while they live
  std::vector<std::unique_ptr<Shape>> triangles;  // one Triangle per face of mesh, in its order
  std::size_t degenerate_skipped = 0;             // zero-area faces left out
};

// Every triangle of the file, each vertex transformed by world_from_file composed with its
// node's own transform (Assimp's node hierarchy is walked from the root). Vertex normals come
// from the file, or are generated smooth when it has none. Assimp runs in a child process with
// a time and a memory limit (isolated_call.h), so its copy of the file is never held here and
// its hangs, crashes and aborts become MeshErrors.
LoadedMesh load_mesh(const std::string& file_path, const Eigen::Affine3d& world_from_file);

}  // namespace raycast
