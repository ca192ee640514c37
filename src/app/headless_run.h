// --headless: the window's drawing path in an offscreen context, written to files.
#pragma once

#include <string>

#include "app/options.h"
#include "scene/scene.h"

namespace raycast {

// Renders scene once, applies options.keys through the viewer's key handler, draws each image
// mode through the Display exactly as the window would, and writes window-<mode>.png beside
// everything --write writes, into options.write_dir (default "out"). Returns the exit status.
int run_headless(const Scene& scene, const Options& options, const std::string& executable_path);

}  // namespace raycast
