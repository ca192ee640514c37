// The id image's colours: one per shape (per mesh for its triangles), the same in every run.
#pragma once

#include <cstdint>

#include "render/colour_map.h"

namespace raycast {

// The colour of the shapes whose colour key is key (Frame::shape_group: a shape's scene index,
// a mesh's first triangle's). A hash of the key, not an order of discovery, so that the colour
// of a shape does not depend on the view, the accelerator or what else is in the picture; every
// channel is at least 64, so that no shape looks like the black of a miss.
Rgb8 shape_colour(std::uint32_t key);

}  // namespace raycast
