// --headless: the window's controller and drawing path in an offscreen context, written to files.
#pragma once

#include <string>

#include "app/options.h"
#include "scene/scene.h"

namespace raycast {

// Writes everything --write writes, rendered once for the view options.keys leave, and beside
// it window-<mode>.png: the window's controller is fed options.keys through its key method,
// ticked until idle, and its view of each image mode drawn through the window's own drawing
// code. Into options.write_dir (default "out"). Returns the exit status.
int run_headless(Scene scene, const Options& options, const std::string& executable_path);

}  // namespace raycast
