#include "gl/osmesa_context.h"

#include <GL/glew.h>

#include <vector>

// GLEW's header undefines GLAPI, which osmesa.h needs.
#ifndef GLAPI
#define GLAPI extern
#endif
#include <GL/osmesa.h>

#include "gl/glew_init.h"
#include "gl/glew_osmesa.h"

namespace raycast {
namespace {

class OsMesaHeadlessContext : public HeadlessContext {
 public:
  OsMesaHeadlessContext(int width, int height);
  ~OsMesaHeadlessContext() override;
  OsMesaHeadlessContext(const OsMesaHeadlessContext&) = delete;
  OsMesaHeadlessContext& operator=(const OsMesaHeadlessContext&) = delete;

  std::string name() const override { return "osmesa"; }

 private:
  void release();

  OSMesaContext context_ = nullptr;
  std::vector<GLubyte> buffer_;  // width x height RGBA: the context's default framebuffer
};

OsMesaHeadlessContext::OsMesaHeadlessContext(int width, int height) : buffer_(std::size_t(width) * height * 4) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) throw HeadlessError("osmesa: OSMesaCreateContextAttribs gave no OpenGL 3.3 core context");
  try {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
      throw HeadlessError("osmesa: OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
                          std::to_string(height) + " buffer");
    set_glew_loads_from_osmesa(true);
    init_glew(name());
  } catch (...) {
    release();
    throw;
  }
}

OsMesaHeadlessContext::~OsMesaHeadlessContext() { release(); }

void OsMesaHeadlessContext::release() {
  set_glew_loads_from_osmesa(false);
  if (context_ == nullptr) return;
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(context_);
  context_ = nullptr;
}

}  // namespace

std::unique_ptr<HeadlessContext> make_osmesa_context(int width, int height) {
  return std::make_unique<OsMesaHeadlessContext>(width, height);
}

}  // namespace raycast
