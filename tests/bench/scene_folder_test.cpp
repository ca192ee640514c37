// A benchmark option's scenes: a file stands for itself, a folder for its .scn files in name order.
#include <catch2/catch.hpp>

#include <fstream>

#include "bench/scene_folder.h"
#include "temp_dir.h"

using namespace raycast;

TEST_CASE("Scene folder: a folder stands for its .scn files in name order, nothing else", "[bench][scenes]") {
  const std::filesystem::path dir = fresh_temp_dir("raycast_scene_folder", "set");
  for (const char* name : {"b.scn", "a.scn", "notes.txt", "c.scn.bak"}) std::ofstream(dir / name) << "x\n";
  std::filesystem::create_directories(dir / "d.scn");  // a folder named like a scene is not one
  const std::vector<std::string> files = scene_files(dir.string());
  CHECK(files == std::vector<std::string>{(dir / "a.scn").string(), (dir / "b.scn").string()});
  // A file, or a path that is not there, is passed on for the scene reader to judge.
  CHECK(scene_files((dir / "b.scn").string()) == std::vector<std::string>{(dir / "b.scn").string()});
  CHECK(scene_files((dir / "gone.scn").string()) == std::vector<std::string>{(dir / "gone.scn").string()});
  std::filesystem::remove_all(dir);
}

TEST_CASE("Scene folder: a folder without a scene file is an error naming it", "[bench][scenes]") {
  const std::filesystem::path dir = fresh_temp_dir("raycast_scene_folder", "empty");
  std::ofstream(dir / "readme.md") << "no scenes\n";
  CHECK_THROWS_WITH(scene_files(dir.string()), Catch::Contains(dir.string()) && Catch::Contains("no .scn file"));
  std::filesystem::remove_all(dir);
}
