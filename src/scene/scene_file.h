// The reader of the course's .scn scene files.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace raycast {

// A scene file that cannot be used. what() is "FILE:LINE: what was expected, what was found".
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads the scene at path. Tolerated oddities of real course files (see scenes/README.md)
// add one line each to warnings, each starting with "FILE:LINE: ". Throws SceneError.
Scene load_scene(const std::string& path, std::vector<std::string>& warnings);

// The line printed after a scene's warnings, so that they are not lost among other output:
// "N warnings in FILE: the picture may not be what the file means".
std::string warnings_summary(const std::string& path, std::size_t warning_count);

// "1 warning", "3 warnings": the count as the summary and the window's overlay say it.
std::string warning_count_text(std::size_t warning_count);

// At most this many warnings are printed one by one: a file that is not a scene at all can
// draw thousands, and the error or summary after them must stay on the screen.
constexpr std::size_t kPrintedWarnings = 20;

// The warnings as raycast prints them on stderr, one line each: "warning: FILE:LINE: ...", or
// with --strict, where they are errors, "raycast: error (--strict): FILE:LINE: ...". Past the
// first kPrintedWarnings, one more line counts the rest: "warning: ... and 35319 more warnings".
std::string warning_lines(const std::vector<std::string>& warnings, bool strict);

}  // namespace raycast
