#include "gl/glew_init.h"

#include <GL/glew.h>

namespace raycast {

void init_glew(const std::string& who) {
  glewExperimental = GL_TRUE;  // core profiles hide the extension string GLEW would check first
  const GLenum result = glewInit();
  const std::string message = reinterpret_cast<const char*>(glewGetErrorString(result));
  const bool glx_only = result == GLEW_ERROR_NO_GLX_DISPLAY || result == GLEW_ERROR_GLX_VERSION_11_ONLY;
  if (result != GLEW_OK && !glx_only) throw GlError(who + ": glewInit failed: " + message);
  const bool loaded = glCreateShader && glShaderSource && glCreateProgram && glGenVertexArrays && glBindVertexArray &&
                      glGenBuffers && glBufferData && glVertexAttribPointer && glUniform1f && glGenFramebuffers &&
                      glRenderbufferStorage && glBlendColor;
  if (!loaded) throw GlError(who + ": glewInit (" + message + ") left OpenGL 3.3 entry points unloaded");
  glGetError();  // glewInit's core-profile probe leaves GL_INVALID_ENUM behind
}

}  // namespace raycast
