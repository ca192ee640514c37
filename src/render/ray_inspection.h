// One pixel's ray inspected: the camera's ray through it, exactly as the renderer makes it, and
// the structure's walk along it (accel/ray_walk.h), told for a person: a line per step for the
// window's overlay, a table for the terminal, and inspect.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "accel/ray_walk.h"
#include "core/json_text.h"
#include "scene/scene.h"

namespace raycast {

struct PixelInspection {
  int x = 0, y = 0;           // the pixel, counted from the top left as in the PNG
  int width = 0, height = 0;  // the image it is a pixel of
  std::string accel;          // the structure's name
  Ray ray;
  RayWalk walk;
  std::optional<SceneHit> hit;  // the structure's answer, what the render shows at the pixel
};

// The ray through pixel (x, y) of a width x height image (x, y counted from the top left) and
// accelerator's walk along it. x and y must lie inside the image.
PixelInspection inspect_pixel(const Scene& scene, const Camera& camera, int width, int height,
                              const Accelerator& accelerator, const std::string& accel_name, int x, int y);

// How a shape is named: "sphere 3 (line 12)", "triangle 40,121 (bunny.ply triangle 17,002)", the
// mesh's triangles counted from 0 in the order they were loaded; "shape 3" for a scene built in code.
std::string shape_label(const Scene& scene, std::size_t shape_index);

// The overlay's line for a step, e.g. "box 12 of 31, level 5: entered at t 6.31, best so far
// 7.02: opened" or "triangle 40,121 (bunny.ply triangle 17,002): hit at t 6.91, the new best".
std::string describe_step(const Scene& scene, const PixelInspection& inspection, std::size_t step);

// What the walk came to, one line: "bvh, pixel 212, 140: 31 boxes and 17 shapes tested, hit
// triangle 40,121 (...) at t 6.91". The linear list's says how many shapes the ray hits and
// which is the nearest; Embree's that it cannot tell its steps.
std::string walk_summary(const Scene& scene, const PixelInspection& inspection);

// The steps a person steps through: every step of a tree's walk, and of the linear list's only
// the shapes the ray hits (tens of thousands of misses tell nothing one by one).
std::vector<std::size_t> steps_to_show(const PixelInspection& inspection);

// The terminal's table: step, kind, id, level, entry t or hit t, outcome, best so far; at most
// max_rows rows of steps_to_show, then how many more there are.
std::string walk_table(const Scene& scene, const PixelInspection& inspection, std::size_t max_rows = 2000);

// inspect.json's content (src/app/README.md describes it).
Json inspection_json(const PixelInspection& inspection);

// A pixel as --inspect gives it, "X,Y": two integers inside a width x height image; otherwise
// why not, naming what was expected.
struct PixelChoice {
  int x = 0, y = 0;
};
std::optional<PixelChoice> parse_pixel(const std::string& text, std::string& error);
bool pixel_inside(const PixelChoice& pixel, int width, int height, std::string& error);

}  // namespace raycast
