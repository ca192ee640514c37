// A TriangleMesh as bytes and back: how the child process that runs Assimp hands its result to
// raycast through a pipe (mesh_loader.cpp).
#pragma once

#include <cstddef>
#include <string>

#include "shapes/triangle_mesh.h"

namespace raycast {

// Appends mesh and the count of faces left out to out.
void encode_mesh(const TriangleMesh& mesh, std::size_t degenerate_skipped, std::string& out);

// Reads what encode_mesh wrote into mesh and degenerate_skipped; false when bytes is not a whole
// encoding (cut short, or with face indices outside the vertices).
bool decode_mesh(const std::string& bytes, TriangleMesh& mesh, std::size_t& degenerate_skipped);

}  // namespace raycast
