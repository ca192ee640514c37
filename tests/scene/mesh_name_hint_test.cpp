// "Did you mean 'bunny.ply'?" for a mesh name that is not there, from the files beside it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "scene/mesh_name_hint.h"
#include "temp_dir.h"

namespace fs = std::filesystem;

TEST_CASE("Mesh name hint: a name a typo away from a file in its folder names that file", "[scene][mesh_name_hint]") {
  const fs::path folder = raycast::fresh_temp_dir("raycast_mesh_hint", "typo");
  fs::create_directories(folder / "meshes");
  for (const fs::path& file : {folder / "bunny.ply", folder / "cube.x", folder / "meshes" / "tetrahedron.obj"})
    std::ofstream(file) << "x";
  fs::create_directories(folder / "bunyy.ply");  // nearer than bunny.ply, but a folder is no mesh file
  CHECK(raycast::mesh_name_hint(folder, "bunyn.ply") == " (did you mean 'bunny.ply'?)");
  CHECK(raycast::mesh_name_hint(folder, "cube.X") == " (did you mean 'cube.x'?)");
  CHECK(raycast::mesh_name_hint(folder, "meshes/tetrahedrn.obj") == " (did you mean 'meshes/tetrahedron.obj'?)");
  const std::string absolute = (folder / "meshes" / "tetrahedon.obj").string();
  CHECK(raycast::mesh_name_hint("/elsewhere", absolute) ==
        " (did you mean '" + (folder / "meshes" / "tetrahedron.obj").string() + "'?)");
  // Nothing near, or no such folder: no hint.
  CHECK(raycast::mesh_name_hint(folder, "dragon.obj").empty());
  CHECK(raycast::mesh_name_hint(folder, "missing/bunny.ply").empty());
  fs::remove_all(folder);
}

TEST_CASE("Mesh name hint: a name longer than any worth comparing gets none", "[scene][mesh_name_hint]") {
  const fs::path folder = raycast::fresh_temp_dir("raycast_mesh_hint", "long");
  const std::string name(raycast::kHintedNameLength, 'a');
  std::ofstream(folder / name) << "x";
  CHECK(raycast::mesh_name_hint(folder, name + "b").empty());
  CHECK(raycast::mesh_name_hint(folder, name.substr(1) + "b") == " (did you mean '" + name + "'?)");
  fs::remove_all(folder);
}
