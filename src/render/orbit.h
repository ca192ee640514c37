// A camera path around a scene, for the --fly benchmark: the same frames every run.
#pragma once

#include "scene/scene.h"

namespace raycast {

// The centre of the box around every shape of the scene (the origin for an empty scene).
Vec3 scene_centre(const Scene& scene);

// start moved to frame `frame` of `frames` on a circle about the vertical (z) axis through
// centre, at start's own distance and height, and turned to look at centre (z stays up).
Camera orbit_camera(const Camera& start, const Vec3& centre, int frame, int frames);

}  // namespace raycast
