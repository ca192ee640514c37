// --fly N: N frames along a fixed orbit around the scene, rendered through the window's own
// pipeline (the background render job) without a window, like Embree tutorials' --benchmark.
#pragma once

#include "app/options.h"
#include "scene/scene.h"

namespace raycast {

// Prints the median and 95th-percentile frame time and frames per second (or, with --json,
// one JSON object with every frame's time). Returns the exit status.
int run_fly(const Scene& scene, const Options& options);

}  // namespace raycast
