// libFuzzer target: the .scn reader (load_scene) on a file of the fuzzer's bytes. Properties: no
// crash, hang or leak; either a scene that keeps the reader's promises or a SceneError listing at
// most kPrintedMessages errors, and every message starting with the file's name (FILE:LINE).
//
// Mesh lines that name a small mesh of scenes/ or tests/data/ load it, through the mesh
// loader's child process; the large ones (the bunny, the torus knot) are left out, because an
// input naming them would take a second each; there they are "no such file". tests/data/broken/
// is mesh_file_target.cpp's.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/image_size.h"
#include "fuzz_target.h"
#include "mesh_properties.h"
#include "scene/scene_file.h"
#include "scratch_file.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kLinkedMeshBytes = 64 * 1024;  // meshes up to this size are linked

// The scratch folder, once, with links to the small files beside the scene files of the repository.
std::string scene_path() {
  static const std::string path = [] {
    for (const char* folder : {RAYCAST_SOURCE_DIR "/scenes", RAYCAST_SOURCE_DIR "/tests/data"}) {
      for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
        if (!entry.is_regular_file() || entry.file_size() > kLinkedMeshBytes) continue;
        std::error_code taken;  // a name both folders have (README.md): the first stays
        fs::create_symlink(entry.path(), scratch_folder() / entry.path().filename(), taken);
      }
    }
    return (scratch_folder() / "fuzz.scn").string();
  }();
  return path;
}

bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

void require_sound(const Scene& scene) {
  require_property(
      scene.width >= 1 && scene.width <= kMaxImageSide && scene.height >= 1 && scene.height <= kMaxImageSide,
      "the image size is within 1..kMaxImageSide");
  require_property(scene.camera.ry > 0, "the camera's ry is positive");
  require_property(scene.material_of_shape.size() == scene.shapes.size(), "every shape has a material");
  for (std::size_t material : scene.material_of_shape)
    require_property(material < scene.materials.size(), "a shape's material is one of the scene's");
  require_property(scene.triangle_count <= scene.shapes.size(), "the triangles are among the shapes");
  for (const auto& shape : scene.shapes) {
    const Box3 box = shape->bounds();
    require_property(box.min().allFinite() && box.max().allFinite() && (box.min().array() <= box.max().array()).all(),
                     "every shape's bounds are finite and not inverted");
  }
  for (const auto& mesh : scene.meshes) require_well_formed(*mesh);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = scene_path();
  write_scratch_file(fs::path(path).filename().string(), data, size);
  std::vector<std::string> warnings;
  try {
    require_sound(load_scene(path, warnings));
  } catch (const SceneError& error) {
    require_property(starts_with(error.what(), path + ":"), "a SceneError starts with FILE:LINE");
    require_property(
        !error.listed().empty() && error.listed().size() <= kPrintedMessages && error.count() >= error.listed().size(),
        "a SceneError lists from one to kPrintedMessages errors and counts them all");
    for (const std::string& listed : error.listed())
      require_property(starts_with(listed, path + ":"), "every listed error starts with FILE:LINE");
  }
  for (const std::string& warning : warnings)
    require_property(starts_with(warning, path + ":"), "a warning starts with FILE:LINE");
  return 0;
}
