// Writing one rendered frame as the files of `--write DIR` (and of the window's `p` key).
#pragma once

#include <string>
#include <vector>

#include "render/frame.h"

namespace raycast {

// Creates dir if missing and writes diffuse/depth/normal .png and .pfm and render.json (whose
// text is render_json), each atomically. Returns the paths written. Throws FileError.
std::vector<std::string> write_frame_files(const std::string& dir, const Frame& frame, const DepthRange& depth_range,
                                           const std::string& render_json);

}  // namespace raycast
