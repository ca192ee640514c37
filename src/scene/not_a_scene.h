// Telling at once a file that is clearly not a scene file (a mesh, a binary file) from a course
// file with oddities: read as a scene, a mesh draws one warning per line and buries the one
// error that matters, "no camera command", under tens of thousands of them.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace raycast {

// How much of the file's start the guess reads.
constexpr std::size_t kSceneHeadBytes = 64 * 1024;

// Why the file at path, whose first bytes are head (at most kSceneHeadBytes), is not a scene
// file, as the whole message "PATH: this looks like ..., not a scene: WHY", or nothing when it
// may be one. is_scene_command says whether a word is one of the format's commands. A file is
// refused when its first line is a PLY or DirectX header, when it holds a NUL byte, or when
// none of its first lines is a scene command and most of them are OBJ statements or do not
// start with a word at all. For a mesh the message suggests the scene line that draws it.
std::optional<std::string> not_a_scene(const std::string& path, const std::string& head,
                                       const std::function<bool(const std::string&)>& is_scene_command);

}  // namespace raycast
