// Loading OpenGL's entry points through GLEW, the same way for the window and both headless
// backends.
#pragma once

#include <stdexcept>
#include <string>

namespace raycast {

// A GL context or its entry points could not be had; the message says which and why.
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Runs glewInit in the current context and checks the entry points the display needs.
// Accepts GLEW's GLX-only complaints: GLEW sets up GLX last, after GL itself has loaded, and
// headless that step fails ("GLX 1.2 and up are not supported" under OSMesa, which has no glX*
// pointers, "no GLX display" under EGL). Throws GlError naming who for anything else.
void init_glew(const std::string& who);

}  // namespace raycast
