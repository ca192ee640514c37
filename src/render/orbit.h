// A camera path around a scene, for the --fly benchmark: the same frames every run.
#pragma once

#include "scene/scene.h"

namespace raycast {

// The scene's camera moved to frame `frame` of `frames` on a circle about the vertical (z) axis
// through the centre of the scene's bounds, at the scene camera's own distance and height, and
// turned to look at that centre (z stays up).
Camera orbit_camera(const Scene& scene, int frame, int frames);

}  // namespace raycast
