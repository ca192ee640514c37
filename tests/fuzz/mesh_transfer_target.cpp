// libFuzzer target: decode_mesh on any bytes, as if a mesh loader's child had sent them (a child
// killed half-way, or one whose memory a bug in Assimp overwrote, sends what it sends). Properties:
// no crash, no allocation out of proportion to the input (libFuzzer's memory limit), and a
// decoding accepted only when it is whole: encoding what came out gives back the same bytes, and
// every face indexes the positions.
#include <cstdint>
#include <string>

#include "fuzz_target.h"
#include "scene/mesh_transfer.h"

using namespace raycast;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  TriangleMesh mesh;
  std::size_t degenerate_skipped = 0;
  if (!decode_mesh(bytes, mesh, degenerate_skipped)) return 0;
  for (const TriangleMesh::Face& face : mesh.faces)
    for (std::uint32_t corner : face) require_property(corner < mesh.positions.size(), "faces index the positions");
  std::string again;
  encode_mesh(mesh, degenerate_skipped, again);
  require_property(again == bytes, "an accepted decoding encodes back to the same bytes");
  return 0;
}
