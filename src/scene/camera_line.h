// The camera as a line of a scene file, and back: what `l` prints, what render.json and
// window.json hold, and what --camera reads. The text is exact: reading it gives the very same
// doubles, so a view found by moving renders again bit for bit.
#pragma once

#include <string>

#include "scene/camera.h"
#include "scene/line_reader.h"

namespace raycast {

// "camera X Y Z RY q W X Y Z": the eye, ry and the orientation as its quaternion, each number
// in the fewest digits that read back as the same double.
std::string camera_line(const Camera& camera);

// "screen W H".
std::string screen_line(int width, int height);

// What `l` prints, in the window and with --headless --keys: a heading, then the camera and
// screen lines, each ending in a newline.
std::string view_text(const Camera& camera, int width, int height);

// Reads the values of a `camera` command (X Y Z RY ORIENT...) from reader, after the command
// word; the scene file's reader and parse_camera_values share it. Throws SceneError.
Camera read_camera(LineReader& reader);

// --camera's value: "X Y Z RY ORIENT..." in the scene file's syntax, a leading "camera" word
// allowed (so that `l`'s line can be pasted whole). Stricter than the file: what the file
// tolerates with a warning (trailing text after a number) is an error here, since a command
// line is typed now and can be corrected at once. Throws SceneError "--camera: ...".
Camera parse_camera_values(const std::string& text);

// The same camera to the bit: what decides whether a reload keeps a moved view.
bool same_camera(const Camera& a, const Camera& b);

}  // namespace raycast
