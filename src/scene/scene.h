// A loaded scene: image size, camera, materials, the shapes in file order, and the meshes
// their triangles refer to.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scene/camera.h"
#include "scene/material.h"
#include "shapes/shape.h"
#include "shapes/triangle_mesh.h"

namespace raycast {

// One shape command of the scene file (sphere, box, cylinder, mesh) and the shapes it made:
// how a shape is named to the user ("sphere line 12") and how a mesh's triangles are told apart
// from another mesh's. All its shapes have the one material that was current on its line.
struct ShapeSource {
  std::size_t line = 0;         // in the scene file, from 1
  std::size_t first_shape = 0;  // scene index of the first shape it made
  std::size_t shape_count = 0;  // 1, or a mesh's triangles
  std::string command;          // "sphere", "box", "cylinder" or "mesh"
};

struct Scene {
  std::string path;  // the scene file it was read from
  int width = 400;   // image size in pixels (`screen`)
  int height = 300;
  Camera camera;
  Vec3f ambient = Vec3f::Zero();    // kept, unused by the three images
  std::vector<Material> materials;  // every material the file defined (and the default)
  // One per `mesh` command: what its Triangle shapes refer to. Owned here, and declared before
  // shapes so that it is destroyed after them; behind pointers, so moving the Scene moves no mesh.
  std::vector<std::unique_ptr<TriangleMesh>> meshes;
  // The file each mesh was read from, as the reader found it (beside the scene file or in the
  // current directory), one per `mesh` command in file order: what the window watches besides
  // the scene file, to read the scene again when one of them is saved.
  std::vector<std::string> mesh_files;
  std::vector<std::unique_ptr<Shape>> shapes;  // in file order: earlier shapes win exact ties
  std::vector<std::size_t> material_of_shape;  // index into materials, one per shape
  std::size_t triangle_count = 0;              // how many of the shapes are mesh triangles
  // The file's shape commands in file order, each naming the run of shapes it made; empty for a
  // scene built in code rather than read from a file.
  std::vector<ShapeSource> sources;

  const Material& material_of(std::size_t shape_index) const { return materials[material_of_shape[shape_index]]; }

  // Per shape, the index in sources of the command that made it (kNoSource where none did, and
  // past its end): what source_of reads. The reader fills it beside sources; a scene that sets
  // sources itself calls index_sources().
  static constexpr std::uint32_t kNoSource = ~0u;
  std::vector<std::uint32_t> source_index;
  void index_sources();

  // The command that made shape shape_index, or null when none did. One look-up in a table of
  // four bytes a shape: the renderer asks once per run of hits on one command, and on scattered
  // spheres that is nearly every pixel.
  const ShapeSource* source_of(std::size_t shape_index) const {
    if (shape_index >= source_index.size() || source_index[shape_index] == kNoSource) return nullptr;
    return &sources[source_index[shape_index]];
  }
};

}  // namespace raycast
