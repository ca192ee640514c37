// The OSMesa backend of HeadlessContext: Mesa renders into a buffer in our memory.
#pragma once

#include <memory>

#include "gl/headless_context.h"

namespace raycast {

// A current OSMesa OpenGL 3.3 core context drawing into a width x height RGBA buffer.
std::unique_ptr<HeadlessContext> make_osmesa_context(int width, int height);

}  // namespace raycast
