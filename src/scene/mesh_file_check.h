// What can be told of a mesh file before a reader sees it. Assimp hangs forever on a PLY file
// whose header has no end_header line (an interrupted download), and reads past the end of
// a binary one that promises more elements than it holds; these are refused here by name.
#pragma once

#include <cstdint>
#include <string>

namespace raycast {

// The file's size in bytes; throws MeshError (mesh_loader.h) when it is empty, or a PLY file
// whose header is not whole or whose elements cannot fit in the bytes after it.
std::uintmax_t check_mesh_file(const std::string& file_path);

}  // namespace raycast
