// The scenes a benchmark option names: a scene file itself, or every .scn file of a folder (a
// scene set such as scenes/bench/'s), in name order.
#pragma once

#include <string>
#include <vector>

namespace raycast {

// Throws std::runtime_error naming the folder when it holds no .scn file or cannot be read.
std::vector<std::string> scene_files(const std::string& file_or_folder);

}  // namespace raycast
