// The renderer's output: the images of one pass, as floats and shape indices, bottom row first.
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.h"
#include "render/image_mode.h"

namespace raycast {

// The work one pixel's ray took: what the cost image shows (render/cost_image.h).
struct RayCost {
  std::uint32_t box_tests = 0;    // bounding boxes tested (a tree's; 0 for the linear list)
  std::uint32_t shape_tests = 0;  // shapes tested
  float ns = 0;                   // the uncounted query's time, by the cycle counter
};

struct Frame {
  int width = 0;                    // pixels
  int height = 0;                   // pixels
  std::vector<Vec3f> diffuse;       // KD (or clamped light colour) of the closest shape; 0 on a miss
  std::vector<float> depth;         // t of the closest hit (world units); 0 on a miss
  std::vector<Vec3f> normal;        // unit world-space normal at the hit; 0 on a miss
  std::vector<std::uint8_t> hit;    // 1 where the pixel's ray hit something
  std::vector<std::int32_t> shape;  // scene index of the closest shape (Scene::shapes); -1 on a miss
  // The id image's colour key: the scene index of the first shape of the closest shape's scene
  // file line (Scene::source_of), so that a mesh's triangles share one; its own index for a
  // shape no line names; -1 on a miss.
  std::vector<std::int32_t> shape_group;
  std::vector<RayCost> cost;  // per pixel from a cost pass (RenderOptions::cost), else empty
  bool cost_counted = false;  // cost holds test counts (false: the accelerator cannot count)

  // Every image zeroed at the new size; cost sized too if with_cost, else emptied.
  void resize(int new_width, int new_height, bool with_cost = false);
  // For a pass that writes every pixel: the images are kept as they are when they have the size
  // already (zeroing them would cost a store per pixel and image, every frame), made as resize
  // makes them otherwise. cost is sized, or emptied, as by resize.
  void prepare_for_pass(int new_width, int new_height, bool with_cost);
  std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }  // y = 0 is the bottom row
};

// One image of the frame as 8-bit RGB, top row first (as PNG files and textures want it).
// Depth is grey (t - near) / (far - near) clamped to [0, 1], near and far from
// depth_range_in_use (depth_span.h); normals map N to (N + 1) / 2; the id image is each shape's
// shape_colour (shape_colour.h); pixels whose ray hit nothing are black in every mode.
std::vector<std::uint8_t> to_rgb8(const Frame& frame, ImageMode mode, const DepthRange& depth_range);

}  // namespace raycast
