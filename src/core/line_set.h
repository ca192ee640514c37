// Lines in world space to draw over the image (a tree's boxes), with the matrix that projects
// them exactly as the ray caster's camera does: plain data between the viewer and the display.
#pragma once

#include <array>
#include <vector>

namespace raycast {

struct LineSet {
  std::vector<float> world_xyz;                   // x y z of each line's two ends, world space
  std::array<float, 16> clip_from_world{};        // column-major, as OpenGL reads it
  std::array<float, 3> colour{1.0f, 1.0f, 0.0f};  // RGB, 0..1
};

}  // namespace raycast
