// Reads a mesh file with Assimp and turns every face into a Triangle shape.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "shapes/shape.h"

namespace raycast {

// Thrown when a file is missing, unreadable or holds no triangles; what() says why,
// without a file/line prefix (the scene reader adds that).
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoadedMesh {
  std::vector<std::unique_ptr<Shape>> triangles;  // world space
  std::size_t degenerate_skipped = 0;             // zero-area faces left out
};

// Every triangle of the file, each vertex transformed by world_from_file composed with its
// node's own transform (Assimp's node hierarchy is walked from the root). Vertex normals come
// from the file, or are generated smooth when it has none.
LoadedMesh load_mesh(const std::string& file_path, const Eigen::Affine3d& world_from_file);

}  // namespace raycast
