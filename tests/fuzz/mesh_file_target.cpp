// libFuzzer target: a mesh file of the fuzzer's bytes, read the way a scene's mesh line reads it
// (load_mesh: raycast's own check of the file, then Assimp in a child process with a time and a
// memory limit, then the decoding of the triangles the child sends back). Properties: no crash,
// hang or leak in this process, and either a well-formed mesh with triangles or a MeshError;
// Assimp's crashes, aborts and hangs in the child must come back as MeshErrors.
//
// What libFuzzer's coverage sees: this process only, so the file check (mesh_file_check.cpp),
// the parent's side of the isolated call and the decoding guide the mutations. Assimp and our
// code that runs in the child (the node walk, the vertex sharing, the encoding) run in a copy of
// the process whose counters the fuzzer never reads: there the inputs explore blind, and
// mesh_transfer_target.cpp fuzzes the decoding of whatever a child might send.
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_target.h"
#include "mesh_properties.h"
#include "scene/mesh_loader.h"
#include "scratch_file.h"

using namespace raycast;

namespace {

// Assimp picks its reader by the file's extension, so each input is named after the format of
// the seed it most likely came from: PLY and DirectX by their first bytes, and OBJ, the format
// the course's scenes are written in by hand, for anything else.
std::string file_name_for(const std::uint8_t* data, std::size_t size) {
  const auto begins = [&](const char* magic) {
    return size >= std::strlen(magic) && std::memcmp(data, magic, std::strlen(magic)) == 0;
  };
  if (begins("ply")) return "fuzz.ply";
  if (begins("xof ")) return "fuzz.x";
  return "fuzz.obj";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = write_scratch_file(file_name_for(data, size), data, size);
  try {
    const LoadedMesh loaded = load_mesh(path, Eigen::Affine3d::Identity());
    require_property(loaded.mesh != nullptr, "a loaded mesh has its TriangleMesh");
    require_property(loaded.triangles.size() == loaded.mesh->faces.size(), "one triangle per face");
    require_property(!loaded.triangles.empty() || loaded.degenerate_skipped > 0,
                     "a file without triangles is a MeshError");
    require_well_formed(*loaded.mesh);
  } catch (const MeshError&) {
  }
  return 0;
}
