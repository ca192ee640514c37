// The headless factory: the backends this build has, and the one asked for.
#include "gl/headless_context.h"

#ifdef RAYCAST_HAVE_OSMESA
#include "gl/osmesa_context.h"
#endif
#ifdef RAYCAST_HAVE_EGL
#include "gl/egl_context.h"
#endif

namespace raycast {

std::vector<std::string> headless_backends() {
  std::vector<std::string> backends;
#ifdef RAYCAST_HAVE_OSMESA
  backends.push_back("osmesa");  // first: the default, since every Debian 12 Mesa has it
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

}  // namespace raycast
