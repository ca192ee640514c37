// The two runs without a window: --write (render once into files) and --time (the table).
#pragma once

#include "app/options.h"
#include "scene/scene.h"

namespace raycast {

// Each returns the process exit status.
int write_images(const Scene& scene, const Options& options);
int print_timing(const Scene& scene, const Options& options);

}  // namespace raycast
