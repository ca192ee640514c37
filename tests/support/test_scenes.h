// Small scenes written as text, shared by the tests of the window's jobs and session.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "scene/scene_file.h"

namespace raycast {

// A few shapes with their own colours in front of a camera looking down -z.
inline constexpr const char* kSmallScene =
    "screen 64 48\n"
    "camera 0 0 10 0.5\n"
    "brdf 0.9 0.1 0.1 0 0 0 1\n"
    "sphere -1.5 0 0 1\n"
    "brdf 0.1 0.8 0.1 0 0 0 1\n"
    "sphere 1.5 0 0 1\n"
    "brdf 0.2 0.3 0.9 0 0 0 1\n"
    "box -3 -3 -2 6 1 1\n";

// Many spheres in a grid, so that the linear list is slow (every ray tests all of them): a
// 200 x 800 image of 50 x 50 spheres is 4e8 ray-sphere tests, yet one row is only 5e5, so a
// cancelled pass stops soon after the flag is set. The view (half-height 40 * 0.1 = 4,
// half-width 1) lies inside the grid (+-7.5), so every row has hits.
inline constexpr int kManyWidth = 200, kManyHeight = 800, kManySpheres = 50 * 50;
inline std::string many_spheres_scene() {
  std::ostringstream text;
  text << "screen 200 800\ncamera 0 0 40 0.1\nbrdf 0.5 0.5 0.5 0 0 0 1\n";
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) text << "sphere " << (i - 25) * 0.3 << ' ' << (j - 25) * 0.3 << " 0 0.12\n";
  return text.str();
}

// Reads text as a scene file (written to a scratch file named after name and this process).
inline Scene load_text(const std::string& name, const std::string& text) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("raycast_scene_" + name + "_" + std::to_string(::getpid()) + ".scn");
  std::ofstream(path) << text;
  std::vector<std::string> warnings;
  Scene scene = load_scene(path.string(), warnings);
  std::filesystem::remove(path);
  return scene;
}

}  // namespace raycast
