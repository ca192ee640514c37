#include "gl/egl_context.h"

// GLEW must come before every other GL header, and clang-format must not sort it after them.
#include <GL/glew.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <string>

#include "gl/glew_init.h"

namespace raycast {
namespace {

class EglHeadlessContext : public HeadlessContext {
 public:
  EglHeadlessContext(int width, int height);
  ~EglHeadlessContext() override;
  EglHeadlessContext(const EglHeadlessContext&) = delete;
  EglHeadlessContext& operator=(const EglHeadlessContext&) = delete;

  std::string name() const override { return "egl"; }

 private:
  void create_context();
  void create_framebuffer(int width, int height);
  void release();

  EGLDisplay display_ = EGL_NO_DISPLAY;  // Mesa's surfaceless platform: no window system at all
  EGLContext context_ = EGL_NO_CONTEXT;
  GLuint framebuffer_ = 0;  // bound for drawing and reading, in place of a window
  GLuint colour_ = 0;       // its RGBA8 renderbuffer, width x height
};

std::string egl_error(const std::string& call) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", unsigned(eglGetError()));
  return "egl: " + call + " failed (EGL error " + code + ")";
}

EglHeadlessContext::EglHeadlessContext(int width, int height) {
  try {
    create_context();
    init_glew(name());
    create_framebuffer(width, height);
  } catch (...) {
    release();
    throw;
  }
}

EglHeadlessContext::~EglHeadlessContext() { release(); }

void EglHeadlessContext::create_context() {
  // The platform-display entry point is an extension on EGL 1.4 client libraries.
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) throw HeadlessError("egl: no eglGetPlatformDisplayEXT");
  display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display_ == EGL_NO_DISPLAY) throw HeadlessError(egl_error("eglGetPlatformDisplayEXT(surfaceless)"));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display_, &major, &minor)) {
    display_ = EGL_NO_DISPLAY;  // nothing to terminate
    throw HeadlessError(egl_error("eglInitialize"));
  }
  if (!eglBindAPI(EGL_OPENGL_API)) throw HeadlessError(egl_error("eglBindAPI(EGL_OPENGL_API)"));

  // Any desktop-GL config will do, since drawing goes to our FBO: pbuffer-capable first.
  EGLConfig config = nullptr;
  EGLint config_count = 0;
  for (EGLint surface_type : {EGL_PBUFFER_BIT, 0}) {
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, surface_type, EGL_NONE};
    if (eglChooseConfig(display_, config_attributes, &config, 1, &config_count) && config_count > 0) break;
  }
  if (config_count == 0) throw HeadlessError("egl: no config renders desktop OpenGL");

  const EGLint context_attributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
  if (context_ == EGL_NO_CONTEXT) throw HeadlessError(egl_error("eglCreateContext(OpenGL 3.3 core)"));
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    throw HeadlessError(egl_error("eglMakeCurrent(no surface)"));
}

void EglHeadlessContext::create_framebuffer(int width, int height) {
  glGenRenderbuffers(1, &colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw HeadlessError("egl: the " + std::to_string(width) + "x" + std::to_string(height) +
                        " framebuffer object is incomplete (status " + std::to_string(status) + ")");
}

void EglHeadlessContext::release() {
  if (context_ != EGL_NO_CONTEXT && eglGetCurrentContext() == context_) {
    if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
    if (colour_ != 0) glDeleteRenderbuffers(1, &colour_);
  }
  framebuffer_ = colour_ = 0;
  if (display_ == EGL_NO_DISPLAY) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
  context_ = EGL_NO_CONTEXT;
  // No eglTerminate: the display is one per process, shared with any other context on it, and
  // terminating it unloads Mesa's driver (whose allocations LeakSanitizer then reports).
  display_ = EGL_NO_DISPLAY;
}

}  // namespace

std::unique_ptr<HeadlessContext> make_egl_context(int width, int height) {
  return std::make_unique<EglHeadlessContext>(width, height);
}

}  // namespace raycast
