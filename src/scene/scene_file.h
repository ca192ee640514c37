// The reader of the course's .scn scene files.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scene/number_fields.h"
#include "scene/scene.h"
#include "scene/scene_error.h"

namespace raycast {

class LineReader;

// Reads the scene at path. Tolerated oddities of real course files (see scenes/README.md)
// add one line each to warnings, each starting with "FILE:LINE: ". An error on a line does not
// end the reading: the next lines are read too, and at the end a SceneError lists every error
// (the first kPrintedMessages of them) in the file's order. A file that cannot be opened or is
// clearly not a scene (not_a_scene.h) is a SceneError of that one message at once.
Scene load_scene(const std::string& path, std::vector<std::string>& warnings);

// The numbers that a line of reader's command starts with, read under the names the command
// table gives them (LineReader::next_numbers). For camera_line.h's --camera, which reads a
// camera line without a file.
Numbers read_command_numbers(LineReader& reader);

// The line printed after a scene's warnings, so that they are not lost among other output:
// "N warnings in FILE: the picture may not be what the file means".
std::string warnings_summary(const std::string& path, std::size_t warning_count);

// "1 warning", "3 warnings": the count as the summary and the window's overlay say it.
std::string warning_count_text(std::size_t warning_count);

// The warnings as raycast prints them on stderr, one line each: "warning: FILE:LINE: ...", or
// with --strict, where they are errors, "raycast: error (--strict): FILE:LINE: ...". Past the
// first kPrintedMessages, one more line counts the rest: "warning: ... and 35319 more warnings".
std::string warning_lines(const std::vector<std::string>& warnings, bool strict);

}  // namespace raycast
