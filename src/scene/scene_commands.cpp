// What each command of a scene file does with its line: one SceneReader method per command.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <utility>

#include "core/image_size.h"
#include "scene/camera_line.h"
#include "scene/mesh_loader.h"
#include "scene/mesh_name_hint.h"
#include "scene/orientation.h"
#include "scene/scene_file.h"
#include "scene/scene_reader.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"

namespace raycast {

namespace fs = std::filesystem;

namespace {

// Room for `extra` more elements: exactly that, when it is more than doubling would give (one
// big mesh then leaves no spare capacity), else doubled, so that many small meshes stay linear.
template <typename T>
void reserve_more(std::vector<T>& list, std::size_t extra) {
  const std::size_t needed = list.size() + extra;
  if (needed > list.capacity()) list.reserve(std::max(needed, 2 * list.capacity()));
}

int image_side(const Numbers& numbers, std::size_t field, const std::string& what, const LineReader& reader) {
  const double side = numbers.number(field);
  if (!(side >= 1 && side <= kMaxImageSide) || side != std::floor(side)) {
    reader.fail("expected " + what + " (a whole number of pixels from 1 to " + std::to_string(kMaxImageSide) +
                "), found " + quoted(numbers.token(field)));
  }
  return static_cast<int>(side);
}

}  // namespace

void SceneReader::screen(LineReader& reader) {
  const Numbers numbers = read_command_numbers(reader);
  scene_.width = image_side(numbers, 0, "width", reader);
  scene_.height = image_side(numbers, 1, "height", reader);
  reader.ignore_rest();
}

void SceneReader::camera(LineReader& reader) {
  scene_.camera = read_camera(reader);
  has_camera_ = true;
}

void SceneReader::ambient(LineReader& reader) {
  scene_.ambient = read_command_numbers(reader).colour(0);
  reader.ignore_rest();
}

void SceneReader::brdf(LineReader& reader) {
  const Numbers numbers = read_command_numbers(reader);
  Material material;
  material.kd = numbers.colour(0);
  material.ks = numbers.colour(1);
  material.alpha = numbers.real(2);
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
  const Numbers numbers = read_command_numbers(reader);
  Material material;
  material.is_light = true;
  material.emission = numbers.colour(0);
  reader.ignore_rest();
  material_ = scene_.materials.size();
  scene_.materials.push_back(material);
}

void SceneReader::sphere(LineReader& reader) {
  const Numbers numbers = read_command_numbers(reader);
  const Vec3 center = numbers.point(0);
  const double radius = numbers.number(1);
  reader.ignore_rest();
  if (!(radius > 0)) {
    skip_degenerate("spheres with radius <= 0", 1, reader.line());
    return;
  }
  add_shape(std::make_unique<Sphere>(center, radius), reader);
}

void SceneReader::box(LineReader& reader) {
  const Numbers numbers = read_command_numbers(reader);
  const Vec3 corner = numbers.point(0);
  const Vec3 diagonal = numbers.point(1);
  reader.ignore_rest();
  if ((diagonal.array() == 0).any()) {
    skip_degenerate("boxes with zero volume", 1, reader.line());
    return;
  }
  add_shape(std::make_unique<Box>(corner, diagonal), reader);
}

void SceneReader::cylinder(LineReader& reader) {
  const Numbers numbers = read_command_numbers(reader);
  const Vec3 base = numbers.point(0);
  const Vec3 axis = numbers.point(1);
  const double radius = numbers.number(2);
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
  const Numbers numbers = read_command_numbers(reader);
  // A NUL byte would silently cut the name short when it reaches the file system.
  if (file.find('\0') != std::string::npos) reader.fail("expected a file name, found " + quoted(file));
  const Vec3 translation = numbers.point(0);
  const double scale = numbers.number(1);
  const Quat orientation = parse_orientation(reader);

  // world_from_file = Translate(T) * Scale(S) * Rotate(ORIENT); each call multiplies on the right.
  Eigen::Affine3d world_from_file = Eigen::Affine3d::Identity();
  world_from_file.translate(translation);
  world_from_file.scale(scale);
  world_from_file.rotate(orientation.toRotationMatrix());

  const std::optional<fs::path> found = resolve(file, reader);
  if (!found) {
    reader.fail("expected a mesh file, found no " + quoted(file) +
                " beside the scene file or in the current directory" + mesh_name_hint(folder_, file));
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

namespace {

// The command a shape comes from, by its type: the line's own word may be a misspelling read as it.
const char* command_of(const Shape* shape) {
  if (exactly<Sphere>(shape)) return "sphere";
  if (exactly<Box>(shape)) return "box";
  if (exactly<Cylinder>(shape)) return "cylinder";
  return "mesh";
}

}  // namespace

void SceneReader::add_shape(std::unique_ptr<Shape> shape, const LineReader& reader) {
  if (scene_.sources.empty() || scene_.sources.back().line != reader.line())
    scene_.sources.push_back({reader.line(), scene_.shapes.size(), 0, command_of(shape.get())});
  ++scene_.sources.back().shape_count;
  scene_.source_index.push_back(std::uint32_t(scene_.sources.size() - 1));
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
}  // namespace raycast
