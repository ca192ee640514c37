// --check DIR: the student's own images of the scene against this program's, with a report.
#pragma once

#include <optional>
#include <string>

#include "app/options.h"
#include "render/frame_check.h"
#include "scene/scene.h"

namespace raycast {

constexpr int kCheckDiffers = 1;   // the exit status when something differs
constexpr int kCheckBadInput = 2;  // no images, a wrong size, a malformed file, an unwritable result

// The student's images in dir at width x height: depth.pfm or depth.png, normal.pfm or
// normal.png, whichever are there. Throws FileError naming the file and what was expected.
TheirImages read_their_images(const std::string& dir, int width, int height, const std::string& size_origin);

// Returns the process exit status: 0 when everything agrees, kCheckDiffers, or kCheckBadInput.
int run_check(const Scene& scene, const Options& options);

}  // namespace raycast
