// The headless factory, and the GLEW set-up both backends share.
#include "app/headless_context.h"

#include <GL/glew.h>

#include "app/headless_glew.h"
#ifdef RAYCAST_HAVE_OSMESA
#include "app/osmesa_context.h"
#endif
#ifdef RAYCAST_HAVE_EGL
#include "app/egl_context.h"
#endif

namespace raycast {

std::vector<std::string> headless_backends() {
  std::vector<std::string> backends;
#ifdef RAYCAST_HAVE_OSMESA
  backends.push_back("osmesa");  // first: the default, as the issue asks
#endif
#ifdef RAYCAST_HAVE_EGL
  backends.push_back("egl");
#endif
  return backends;
}

std::unique_ptr<HeadlessContext> make_headless_context(const std::string& backend, int width, int height) {
  const std::vector<std::string> backends = headless_backends();
  if (width <= 0 || height <= 0)
    throw HeadlessError("a headless context needs a positive size, not " + std::to_string(width) + "x" +
                        std::to_string(height));
  const std::string chosen = backend.empty() && !backends.empty() ? backends.front() : backend;
#ifdef RAYCAST_HAVE_OSMESA
  if (chosen == "osmesa") return make_osmesa_context(width, height);
#endif
#ifdef RAYCAST_HAVE_EGL
  if (chosen == "egl") return make_egl_context(width, height);
#endif
  std::string known;
  for (const std::string& name : backends) known += (known.empty() ? "" : ", ") + name;
  throw HeadlessError("no headless backend '" + chosen + "' in this build (it has: " + known + ")");
}

std::string init_glew_headless(const std::string& backend) {
  glewExperimental = GL_TRUE;  // core profiles hide the extension string GLEW would check first
  const GLenum result = glewInit();
  const std::string message = reinterpret_cast<const char*>(glewGetErrorString(result));
  // GLEW initialises GLX last, after GL itself loaded; headless that step fails, with "GLX 1.2
  // and up are not supported" under OSMesa (no glX* pointers) or "no GLX display" under EGL.
  const bool glx_only = result == GLEW_ERROR_NO_GLX_DISPLAY || result == GLEW_ERROR_GLX_VERSION_11_ONLY;
  if (result != GLEW_OK && !glx_only) throw HeadlessError(backend + ": glewInit failed: " + message);
  const bool loaded = glCreateShader && glShaderSource && glCreateProgram && glGenVertexArrays && glBindVertexArray &&
                      glGenBuffers && glBufferData && glVertexAttribPointer && glUniform1f && glGenFramebuffers &&
                      glRenderbufferStorage;
  if (!loaded) throw HeadlessError(backend + ": glewInit (" + message + ") left OpenGL 3.3 entry points unloaded");
  return message;
}

}  // namespace raycast
