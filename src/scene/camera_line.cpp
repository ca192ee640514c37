#include "scene/camera_line.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "scene/orientation.h"
#include "scene/scene_file.h"

namespace raycast {
namespace {

bool reads_back(const char* text, double value) {
  const double read = std::strtod(text, nullptr);
  return read == value && std::signbit(read) == std::signbit(value);
}

// The shortest %g text that strtod reads back as value (17 significant digits always do, but
// 0.32 reads better than 0.32000000000000001), and plain digits rather than an exponent when
// some precision gives them (10, not 1e+01).
std::string exact_number(double value) {
  std::string shortest;
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (!reads_back(text, value)) continue;
    if (std::strchr(text, 'e') == nullptr) return text;
    if (shortest.empty()) shortest = text;
  }
  return shortest;
}

}  // namespace

std::string camera_line(const Camera& camera) {
  const Quat& q = camera.orientation;
  std::string line = "camera";
  for (double value : {camera.eye.x(), camera.eye.y(), camera.eye.z(), camera.ry}) line += " " + exact_number(value);
  line += " q";
  for (double value : {q.w(), q.x(), q.y(), q.z()}) line += " " + exact_number(value);
  return line;
}

std::string screen_line(int width, int height) {
  return "screen " + std::to_string(width) + " " + std::to_string(height);
}

std::string view_text(const Camera& camera, int width, int height) {
  return "l: the view as scene file lines (paste them into the .scn file, or give the camera line to --camera):\n" +
         camera_line(camera) + "\n" + screen_line(width, height) + "\n";
}

Camera read_camera(LineReader& reader) {
  Camera camera;
  const Numbers numbers = read_command_numbers(reader);
  camera.eye = numbers.point(0);
  camera.ry = numbers.number(1);
  if (!(camera.ry > 0)) reader.fail("expected ry (a positive number), found " + quoted(numbers.token(1)));
  camera.orientation = parse_orientation(reader);
  return camera;
}

Camera parse_camera_values(const std::string& text) {
  std::vector<std::string> tokens = split_tokens(text);
  if (tokens.empty() || tokens[0] != "camera") tokens.insert(tokens.begin(), "camera");
  std::vector<std::string> warnings;
  GroupedWarnings grouped(warnings);
  LineReader reader("--camera", 1, std::move(tokens), grouped);
  // The reader says "--camera:1: camera: ..."; a command line has no line numbers.
  const auto without_line = [](const std::string& message) {
    const std::string prefix = "--camera:1: camera: ";
    return message.compare(0, prefix.size(), prefix) == 0 ? "--camera: " + message.substr(prefix.size()) : message;
  };
  const std::string expected = " (expected \"X Y Z RY ORIENT...\", as a scene file's camera line)";
  Camera camera;
  try {
    camera = read_camera(reader);
  } catch (const SceneError& error) {
    throw SceneError(without_line(error.what()) + expected);
  }
  if (!warnings.empty())
    throw SceneError(without_line(warnings.front()) + ": on the command line, trailing text is an error" + expected);
  return camera;
}

bool same_camera(const Camera& a, const Camera& b) {
  const auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  const Quat& p = a.orientation;
  const Quat& q = b.orientation;
  return same(a.eye.x(), b.eye.x()) && same(a.eye.y(), b.eye.y()) && same(a.eye.z(), b.eye.z()) && same(a.ry, b.ry) &&
         same(p.w(), q.w()) && same(p.x(), q.x()) && same(p.y(), q.y()) && same(p.z(), q.z());
}

}  // namespace raycast
