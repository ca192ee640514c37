// "Did you mean 'bunny.ply'?" for a mesh file that is not there: a misspelt name is the usual
// reason, and the file meant is most often right beside it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace raycast {

constexpr std::size_t kHintedEntries = 1000;   // a folder's entries looked at, at most
constexpr std::size_t kHintedNameLength = 64;  // longer names get no hint

// " (did you mean 'bunny.ply'?)" when the folder that file names (relative to scene_folder
// unless it is absolute) holds a file whose name is a typo away from file's last part
// (option_suggestion.h's nearest_name; written with file's own folder part), otherwise "".
// Each comparison costs the product of the two lengths, so only names up to kHintedNameLength
// get a hint, from the first kHintedEntries entries of the folder: a huge folder or a megabyte
// of junk on a mesh line stays quick.
std::string mesh_name_hint(const std::filesystem::path& scene_folder, const std::string& file);

}  // namespace raycast
