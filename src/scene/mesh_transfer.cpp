#include "scene/mesh_transfer.h"

#include <cstdint>
#include <cstring>

namespace raycast {
namespace {

template <typename T>
void append(std::string& out, const T* items, std::size_t count) {
  if (count == 0) return;  // items may be null
  out.append(reinterpret_cast<const char*>(items), count * sizeof(T));
}

// Reads count items of T at offset, moving it on; false when the bytes run out first.
template <typename T>
bool take(const std::string& bytes, std::size_t& offset, T* items, std::size_t count) {
  const std::size_t size = count * sizeof(T);
  if (count > bytes.size() / sizeof(T) || bytes.size() - offset < size) return false;
  if (size == 0) return true;  // an empty vector's data() may be null, which memcpy may not be given
  std::memcpy(static_cast<void*>(items), bytes.data() + offset, size);
  offset += size;
  return true;
}

}  // namespace

// Three counts (vertices, faces, faces left out), then positions, normals and faces as they lie
// in memory: the child is a copy of this very process, so layout and byte order are the same.
void encode_mesh(const TriangleMesh& mesh, std::size_t degenerate_skipped, std::string& out) {
  const std::uint64_t counts[3] = {mesh.positions.size(), mesh.faces.size(), degenerate_skipped};
  out.reserve(out.size() + sizeof counts + mesh.positions.size() * 2 * sizeof(Vec3) +
              mesh.faces.size() * sizeof(TriangleMesh::Face));
  append(out, counts, 3);
  append(out, mesh.positions.data(), mesh.positions.size());
  append(out, mesh.normals.data(), mesh.normals.size());
  append(out, mesh.faces.data(), mesh.faces.size());
}

bool decode_mesh(const std::string& bytes, TriangleMesh& mesh, std::size_t& degenerate_skipped) {
  std::size_t offset = 0;
  std::uint64_t counts[3];
  if (!take(bytes, offset, counts, 3)) return false;
  const std::uint64_t vertices = counts[0], faces = counts[1];
  if (vertices > bytes.size() / sizeof(Vec3) || faces > bytes.size() / sizeof(TriangleMesh::Face)) return false;
  mesh.positions.resize(vertices);
  mesh.normals.resize(vertices);
  mesh.faces.resize(faces);
  if (!take(bytes, offset, mesh.positions.data(), vertices) || !take(bytes, offset, mesh.normals.data(), vertices) ||
      !take(bytes, offset, mesh.faces.data(), faces) || offset != bytes.size())
    return false;
  for (const TriangleMesh::Face& face : mesh.faces)
    for (std::uint32_t corner : face)
      if (corner >= vertices) return false;
  degenerate_skipped = std::size_t(counts[2]);
  return true;
}

}  // namespace raycast
