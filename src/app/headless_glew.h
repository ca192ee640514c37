// What both headless backends do once their context is current: load GL through GLEW.
#pragma once

#include <string>

namespace raycast {

// Runs glewInit in the current context and checks the entry points the display needs. Accepts
// GLEW's GLX-only complaints (there is no GLX display headless) and throws HeadlessError naming
// backend for anything else. Returns glewInit's message, for diagnostics.
std::string init_glew_headless(const std::string& backend);

}  // namespace raycast
