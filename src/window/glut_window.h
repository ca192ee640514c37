// The GLUT window.
#pragma once

#include <string>

#include "scene/scene.h"
#include "viewer/viewer_settings.h"

namespace raycast {

// Opens the window on scene and runs until the user quits. Without a display, prints how to
// write images instead and returns 2. Returns the exit status.
int run_window(Scene scene, const ViewerSettings& settings, const std::string& executable_path, int argc, char* argv[]);

}  // namespace raycast
