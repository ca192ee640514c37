// An OpenGL 3.3+ core context without a window, behind one interface with two backends:
// OSMesa (removed from Mesa in 25.1) and EGL surfaceless (rendering into a framebuffer object).
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gl/glew_init.h"

namespace raycast {

class HeadlessError : public GlError {
 public:
  using GlError::GlError;
};

class HeadlessContext {
 public:
  virtual ~HeadlessContext() = default;
  virtual std::string name() const = 0;  // "osmesa" or "egl"
};

// The backends this build was configured with, the default first.
std::vector<std::string> headless_backends();

// A current context with a width x height default framebuffer (OSMesa's buffer, or a bound
// FBO for EGL) and GLEW initialised. Throws HeadlessError saying what failed.
std::unique_ptr<HeadlessContext> make_headless_context(const std::string& backend, int width, int height);

}  // namespace raycast
