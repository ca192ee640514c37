#include "scene/scene_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <utility>

#include "core/image_size.h"
#include "scene/camera_line.h"
#include "scene/line_reader.h"
#include "scene/mesh_loader.h"
#include "scene/not_a_scene.h"
#include "scene/orientation.h"
#include "scene/warning_tally.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"

namespace raycast {

namespace {

namespace fs = std::filesystem;

class SceneReader {
 public:
  SceneReader(const std::string& path, std::vector<std::string>& warnings)
      : warnings_(warnings), grouped_(warnings), folder_(fs::path(path).parent_path()) {
    scene_.path = path;
  }

  Scene read();

 private:
  using Command = void (SceneReader::*)(LineReader&);
  static const std::map<std::string, Command>& commands();  // the format's commands by name

  void read_line(const std::string& text, std::size_t line);
  void note_unknown(const std::string& name, std::size_t line);
  void finish(std::size_t last_line);

  void screen(LineReader& reader);
  void camera(LineReader& reader);
  void ambient(LineReader& reader);
  void brdf(LineReader& reader);
  void light(LineReader& reader);
  void sphere(LineReader& reader);
  void box(LineReader& reader);
  void cylinder(LineReader& reader);
  void mesh(LineReader& reader);

  std::size_t current_material(const LineReader& reader);
  void add_shape(std::unique_ptr<Shape> shape, const LineReader& reader);
  void skip_degenerate(const std::string& kind, std::size_t count, std::size_t line);
  std::optional<fs::path> resolve(const std::string& file, const LineReader& reader) const;

  Scene scene_;
  std::vector<std::string>& warnings_;
  GroupedWarnings grouped_;              // the line reader's warnings, one per kind
  fs::path folder_;                      // the scene file's folder, where meshes are looked for first
  std::optional<std::size_t> material_;  // index of the current material, none before brdf/light
  bool has_camera_ = false;
  std::map<std::string, LineTally> unknown_;                     // unknown command name -> where it appeared
  std::vector<std::pair<std::string, std::size_t>> degenerate_;  // kind -> how many skipped
  LineTally degenerate_lines_;
};

// Room for `extra` more elements: exactly that, when it is more than doubling would give (one
// big mesh then leaves no spare capacity), else doubled, so that many small meshes stay linear.
template <typename T>
void reserve_more(std::vector<T>& list, std::size_t extra) {
  const std::size_t needed = list.size() + extra;
  if (needed > list.capacity()) list.reserve(std::max(needed, 2 * list.capacity()));
}

int read_image_side(LineReader& reader, const std::string& what) {
  const std::string token = reader.at_end() ? std::string() : reader.peek();
  const double side = reader.next_number(what);
  if (!(side >= 1 && side <= kMaxImageSide) || side != std::floor(side)) {
    reader.fail("expected " + what + " (a whole number of pixels from 1 to " + std::to_string(kMaxImageSide) +
                "), found " + quoted(token));
  }
  return static_cast<int>(side);
}

Scene SceneReader::read() {
  const std::string& path = scene_.path;
  // No line to name yet: "FILE: ..." and the system's reason.
  std::error_code error;
  if (!fs::exists(path, error))
    throw SceneError(path + ": cannot open the scene file: " + (error ? error.message() : std::strerror(ENOENT)));
  if (!fs::is_regular_file(path, error)) throw SceneError(path + ": cannot open the scene file: not a regular file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw SceneError(path +
                     ": cannot open the scene file: " + (errno != 0 ? std::strerror(errno) : "it cannot be read"));

  // A mesh or a binary file is refused before its lines draw thousands of warnings.
  std::string head(kSceneHeadBytes, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  const auto is_command = [](const std::string& word) { return commands().count(word) > 0; };
  if (const std::optional<std::string> refused = not_a_scene(path, head, is_command)) throw SceneError(*refused);
  in.clear();
  in.seekg(0);

  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) read_line(text, ++line);
  if (in.bad()) throw SceneError(path + ":" + std::to_string(line) + ": read error in the scene file");
  finish(line);
  return std::move(scene_);
}

const std::map<std::string, SceneReader::Command>& SceneReader::commands() {
  static const std::map<std::string, Command> kCommands = {
      {"screen", &SceneReader::screen}, {"camera", &SceneReader::camera},     {"ambient", &SceneReader::ambient},
      {"brdf", &SceneReader::brdf},     {"light", &SceneReader::light},       {"sphere", &SceneReader::sphere},
      {"box", &SceneReader::box},       {"cylinder", &SceneReader::cylinder}, {"mesh", &SceneReader::mesh},
  };
  return kCommands;
}

void SceneReader::read_line(const std::string& text, std::size_t line) {
  std::vector<std::string> tokens = split_tokens(text);
  if (tokens.empty() || tokens[0][0] == '#') return;
  const auto command = commands().find(tokens[0]);
  if (command == commands().end()) {
    note_unknown(tokens[0], line);
    return;
  }
  LineReader reader(scene_.path, line, std::move(tokens), grouped_);
  (this->*command->second)(reader);
}

// Course files carry commands of later projects; one warning per name keeps the list short.
void SceneReader::note_unknown(const std::string& name, std::size_t line) {
  LineTally& tally = unknown_[name];
  if (tally.count == 0) {
    tally.warning = warnings_.size();
    warnings_.emplace_back();
  }
  tally.add(line);
  warnings_[tally.warning] = scene_.path + ":" + tally.line_list() + ": unknown command " + quoted(name) + " skipped";
}

void SceneReader::finish(std::size_t last_line) {
  if (!has_camera_) {
    throw SceneError(scene_.path + ":" + std::to_string(last_line) +
                     ": no camera command (expected 'camera X Y Z RY ORIENT...' in the file)");
  }
  if (degenerate_.empty()) return;
  std::size_t total = 0;
  std::string kinds;
  for (const auto& [kind, count] : degenerate_) {
    total += count;
    kinds += (kinds.empty() ? "" : ", ") + kind + ": " + std::to_string(count);
  }
  warnings_.push_back(scene_.path + ":" + degenerate_lines_.line_list() + ": skipped " + std::to_string(total) +
                      " degenerate shapes (" + kinds + ")");
}

void SceneReader::screen(LineReader& reader) {
  reader.require(2, "2 numbers");
  scene_.width = read_image_side(reader, "width");
  scene_.height = read_image_side(reader, "height");
  reader.ignore_rest();
}

void SceneReader::camera(LineReader& reader) {
  scene_.camera = read_camera(reader);
  has_camera_ = true;
}

void SceneReader::ambient(LineReader& reader) {
  reader.require(3, "3 numbers");
  scene_.ambient = reader.next_color("ambient");
  reader.ignore_rest();
}

void SceneReader::brdf(LineReader& reader) {
  reader.require(7, "at least 7 numbers");
  Material material;
  material.kd = reader.next_color("kd");
  material.ks = reader.next_color("ks");
  material.alpha = reader.next_float("alpha");
  if (reader.numbers_ahead() >= 4) {
    material.kt = reader.next_color("kt");
    material.ior = reader.next_float("ior");
  }
  // A file name may start with a digit ("8ball.png"); only a token that is all number is not one.
  if (!reader.at_end() && !reader.next_is_whole_number()) material.texture = reader.next_file_name();
  reader.ignore_rest();
  material_ = scene_.materials.size();
  scene_.materials.push_back(material);
}

void SceneReader::light(LineReader& reader) {
  reader.require(3, "3 numbers");
  Material material;
  material.is_light = true;
  material.emission = reader.next_color("light");
  reader.ignore_rest();
  material_ = scene_.materials.size();
  scene_.materials.push_back(material);
}

void SceneReader::sphere(LineReader& reader) {
  reader.require(4, "4 numbers");
  const Vec3 center = reader.next_vec3("centre");
  const double radius = reader.next_number("radius");
  reader.ignore_rest();
  if (!(radius > 0)) {
    skip_degenerate("spheres with radius <= 0", 1, reader.line());
    return;
  }
  add_shape(std::make_unique<Sphere>(center, radius), reader);
}

void SceneReader::box(LineReader& reader) {
  reader.require(6, "6 numbers");
  const Vec3 corner = reader.next_vec3("corner");
  const Vec3 diagonal = reader.next_vec3("diagonal");
  reader.ignore_rest();
  if ((diagonal.array() == 0).any()) {
    skip_degenerate("boxes with zero volume", 1, reader.line());
    return;
  }
  add_shape(std::make_unique<Box>(corner, diagonal), reader);
}

void SceneReader::cylinder(LineReader& reader) {
  reader.require(7, "7 numbers");
  const Vec3 base = reader.next_vec3("base");
  const Vec3 axis = reader.next_vec3("axis");
  const double radius = reader.next_number("radius");
  reader.ignore_rest();
  if (!(radius > 0) || !(axis.stableNorm() > 0)) {
    skip_degenerate("cylinders with radius <= 0 or a zero axis", 1, reader.line());
    return;
  }
  add_shape(std::make_unique<Cylinder>(base, axis, radius), reader);
}

void SceneReader::mesh(LineReader& reader) {
  reader.require(1, "a file name and 4 numbers");
  // The name first: an unclosed quote takes the rest of the line, and saying so is clearer than a count.
  const std::string file = reader.next_file_name();
  if (reader.remaining() < 4)
    reader.fail("expected a file name and 4 numbers, found " + std::to_string(reader.remaining() + 1));
  // A NUL byte would silently cut the name short when it reaches the file system.
  if (file.find('\0') != std::string::npos) reader.fail("expected a file name, found " + quoted(file));
  const Vec3 translation = reader.next_vec3("translation");
  const double scale = reader.next_number("scale");
  const Quat orientation = parse_orientation(reader);

  // world_from_file = Translate(T) * Scale(S) * Rotate(ORIENT); each call multiplies on the right.
  Eigen::Affine3d world_from_file = Eigen::Affine3d::Identity();
  world_from_file.translate(translation);
  world_from_file.scale(scale);
  world_from_file.rotate(orientation.toRotationMatrix());

  const std::optional<fs::path> found = resolve(file, reader);
  if (!found) {
    reader.fail("expected a mesh file, found no " + quoted(file) +
                " beside the scene file or in the current directory");
  }
  LoadedMesh loaded;
  try {
    loaded = load_mesh(found->string(), world_from_file);
  } catch (const MeshError& error) {
    reader.fail(error.what());
  }
  if (loaded.degenerate_skipped > 0) {
    skip_degenerate("zero-area mesh triangles", loaded.degenerate_skipped, reader.line());
  }
  reserve_more(scene_.shapes, loaded.triangles.size());
  reserve_more(scene_.material_of_shape, loaded.triangles.size());
  for (auto& triangle : loaded.triangles) add_shape(std::move(triangle), reader);
  scene_.triangle_count += loaded.triangles.size();
  scene_.meshes.push_back(std::move(loaded.mesh));
  scene_.mesh_files.push_back(found->string());
}

std::size_t SceneReader::current_material(const LineReader& reader) {
  if (!material_) {
    reader.warn("default material", "shapes before any brdf or light get the default grey material");
    material_ = scene_.materials.size();
    scene_.materials.emplace_back();
  }
  return *material_;
}

void SceneReader::add_shape(std::unique_ptr<Shape> shape, const LineReader& reader) {
  if (scene_.sources.empty() || scene_.sources.back().line != reader.line()) {
    std::string command = reader.command();
    std::transform(command.begin(), command.end(), command.begin(), [](unsigned char c) { return std::tolower(c); });
    scene_.sources.push_back({reader.line(), scene_.shapes.size(), 0, command});
  }
  ++scene_.sources.back().shape_count;
  scene_.material_of_shape.push_back(current_material(reader));
  scene_.shapes.push_back(std::move(shape));
}

void SceneReader::skip_degenerate(const std::string& kind, std::size_t count, std::size_t line) {
  auto entry = degenerate_.begin();
  while (entry != degenerate_.end() && entry->first != kind) ++entry;
  if (entry == degenerate_.end()) entry = degenerate_.insert(entry, {kind, 0});
  entry->second += count;
  degenerate_lines_.add(line);
}

// Beside the scene file first, so a scene folder can be run from anywhere; then the
// current directory, which older course files assume. A place whose status cannot be read for
// another reason than its absence (a loop of symbolic links, a folder without permission) is an
// error naming that reason: "found no FILE" would send the user looking in the wrong place.
std::optional<fs::path> SceneReader::resolve(const std::string& file, const LineReader& reader) const {
  const fs::path given(file);
  const auto there = [&](const fs::path& place) {
    std::error_code error;
    if (fs::exists(place, error)) return true;
    if (error && error != std::errc::no_such_file_or_directory && error != std::errc::not_a_directory)
      reader.fail("cannot read mesh '" + place.string() + "': " + error.message());
    return false;
  };
  if (!given.is_absolute() && there(folder_ / given)) return folder_ / given;
  if (there(given)) return given;
  return std::nullopt;
}

}  // namespace

std::string warnings_summary(const std::string& path, std::size_t warning_count) {
  return warning_count_text(warning_count) + " in " + path + ": the picture may not be what the file means";
}

std::string warning_count_text(std::size_t warning_count) {
  return std::to_string(warning_count) + (warning_count == 1 ? " warning" : " warnings");
}

std::string warning_lines(const std::vector<std::string>& warnings, bool strict) {
  const std::string prefix = strict ? "raycast: error (--strict): " : "warning: ";
  const std::size_t shown = std::min(warnings.size(), kPrintedWarnings);
  std::string text;
  for (std::size_t i = 0; i < shown; ++i) text += prefix + warnings[i] + "\n";
  const std::size_t more = warnings.size() - shown;
  if (more > 0)
    text += prefix + "... and " + std::to_string(more) + (more == 1 ? " more warning\n" : " more warnings\n");
  return text;
}

Scene load_scene(const std::string& path, std::vector<std::string>& warnings) {
  return SceneReader(path, warnings).read();
}

}  // namespace raycast
