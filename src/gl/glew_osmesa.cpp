#include "gl/glew_osmesa.h"

#include <dlfcn.h>

#include <atomic>

// GLEW's header undefines GLAPI, which osmesa.h needs; set it here in case glew.h came first.
#ifndef GLAPI
#define GLAPI extern
#endif
#include <GL/osmesa.h>

namespace {

std::atomic<bool> loads_from_osmesa{false};  // an OSMesa context is current

using ProcAddress = void (*)();
using GetProcAddress = ProcAddress (*)(const unsigned char* name);

}  // namespace

namespace raycast {

void set_glew_loads_from_osmesa(bool on) { loads_from_osmesa = on; }

}  // namespace raycast

// GLX's signature, in C linkage so that libGLEW's (and freeglut's) calls bind to it.
extern "C" __attribute__((visibility("default"))) ProcAddress glXGetProcAddressARB(const unsigned char* name) {
  if (loads_from_osmesa) return OSMesaGetProcAddress(reinterpret_cast<const char*>(name));
  // RTLD_NEXT skips this definition and finds GLX's own (libGLX, through libGL), for GLX contexts.
  static const GetProcAddress glx = reinterpret_cast<GetProcAddress>(dlsym(RTLD_NEXT, "glXGetProcAddressARB"));
  return glx != nullptr ? glx(name) : nullptr;
}
