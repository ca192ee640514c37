// --fly N: N frames along a fixed orbit around the scene, rendered through the window's own
// pipeline (the background render job) without a window, like Embree tutorials' --benchmark.
#pragma once

#include "app/options.h"
#include "scene/scene.h"

namespace raycast {

// Prints the median and 95th-percentile frame time and frames per second (or, with --json,
// one JSON object with every frame's time), with a progress bar and the time left on a terminal
// meanwhile (not with --quiet). Ctrl-C stops it after the frame in progress: it prints the
// statistics of the frames done and returns kExitInterrupted; else 0.
int run_fly(const Scene& scene, const Options& options);

}  // namespace raycast
