// The GLEW loader under OSMesa: OSMesa's entry points while its context is in use, GLX's otherwise,
// so the window and the headless path can share one executable.
#include <catch2/catch.hpp>

#ifdef RAYCAST_HAVE_OSMESA
#include <dlfcn.h>

#define GLAPI extern
#include <GL/osmesa.h>

#include "gl/headless_context.h"

// The program's own definition (app/glew_osmesa.cpp), declared here without GLX's header.
extern "C" void (*glXGetProcAddressARB(const unsigned char* name))();

using namespace raycast;

TEST_CASE("GLEW loader: glXGetProcAddressARB answers from OSMesa only while an OSMesa context is in use",
          "[display][osmesa]") {
  using GetProcAddress = void (*(*)(const unsigned char*))();
  void* glx_library = dlopen("libGLX.so.0", RTLD_NOW | RTLD_NOLOAD);
  REQUIRE(glx_library != nullptr);
  const auto glx = reinterpret_cast<GetProcAddress>(dlsym(glx_library, "glXGetProcAddressARB"));
  REQUIRE(glx != nullptr);
  REQUIRE(glx != &glXGetProcAddressARB);  // the program's definition is a different function

  const auto name = reinterpret_cast<const unsigned char*>("glCreateShader");
  CHECK(glXGetProcAddressARB(name) == glx(name));
  {
    const std::unique_ptr<HeadlessContext> context = make_headless_context("osmesa", 4, 4);
    CHECK(glXGetProcAddressARB(name) == OSMesaGetProcAddress("glCreateShader"));
    CHECK(glXGetProcAddressARB(name) != glx(name));
  }
  CHECK(glXGetProcAddressARB(name) == glx(name));  // the window's GLX context would load these
  dlclose(glx_library);
}
#endif
