// The EGL backend of HeadlessContext: a surfaceless Mesa display, drawing into an FBO.
#pragma once

#include <memory>

#include "gl/headless_context.h"

namespace raycast {

// A current EGL OpenGL 3.3 core context with a width x height RGBA8 framebuffer object bound.
std::unique_ptr<HeadlessContext> make_egl_context(int width, int height);

}  // namespace raycast
