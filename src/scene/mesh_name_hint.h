// "Did you mean 'bunny.ply'?" for a mesh file that is not there: a misspelt name is the usual
// reason, and the file meant is most often right beside it.
#pragma once

#include <filesystem>
#include <string>

namespace raycast {

// " (did you mean 'bunny.ply'?)" when the folder that file names (relative to scene_folder
// unless it is absolute) holds a file whose name is a typo away from file's last part
// (option_suggestion.h's nearest_name; written with file's own folder part), otherwise "".
// Only the first kHintedEntries entries of the folder are looked at, so a huge folder stays quick.
std::string mesh_name_hint(const std::filesystem::path& scene_folder, const std::string& file);

constexpr std::size_t kHintedEntries = 10000;

}  // namespace raycast
