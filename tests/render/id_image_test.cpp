// The id image and Frame::shape: each pixel holds the scene index of the shape its ray hit (the
// linear list's answer), -1 for a miss; every accelerator gives the same indices; the colours are
// one per shape and one per mesh, and the scene knows which file line made each shape.
#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "accel/accel_kinds.h"
#include "render/renderer.h"
#include "render/shape_colour.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

// Two spheres, a box and two meshes of the unit cube (12 triangles each), placed off the pixel
// grid so that no ray runs along an edge where Embree's float and our double could part.
// Lines: 4 and 5 the spheres, 6 the box, 7 and 8 the meshes.
const char* const kIdScene =
    "screen 48 36\ncamera 0.05 0.03 6.1 0.5 x 3\nbrdf 0.7 0.5 0.3 0 0 0 1\n"
    "sphere -1.07 0.02 0.1 0.93\nsphere 1.11 -0.04 -0.2 1.02\n"
    "box -3.1 -2.9 -2.03 6.3 5.7 0.47\n"
    "mesh " RAYCAST_TEST_DATA_DIR
    "/cube.ply 0.13 1.37 0.21 0.53 z 17\n"
    "mesh " RAYCAST_TEST_DATA_DIR "/cube.ply -1.93 -1.71 0.31 0.61 y 23\n";

Frame rendered_with(const Scene& scene, AccelKind kind) {
  const BuiltAccelerator built = build_accelerator(kind, scene.shapes);
  Frame frame;
  render(scene, scene.camera, *built.structure, scene.width, scene.height, frame);
  return frame;
}

}  // namespace

TEST_CASE("Id image: the scene names each shape command's line and the run of shapes it made", "[render][id]") {
  const Scene scene = load_text("id_sources", kIdScene);
  REQUIRE(scene.shapes.size() == 3 + 12 + 12);
  REQUIRE(scene.sources.size() == 5);
  const std::size_t lines[] = {4, 5, 6, 7, 8}, firsts[] = {0, 1, 2, 3, 15}, counts[] = {1, 1, 1, 12, 12};
  const char* commands[] = {"sphere", "sphere", "box", "mesh", "mesh"};
  for (std::size_t i = 0; i < 5; ++i) {
    INFO("source " << i);
    CHECK(scene.sources[i].line == lines[i]);
    CHECK(scene.sources[i].first_shape == firsts[i]);
    CHECK(scene.sources[i].shape_count == counts[i]);
    CHECK(scene.sources[i].command == commands[i]);
  }
  CHECK(scene.source_of(0)->line == 4);
  CHECK(scene.source_of(14)->line == 7);  // the first mesh's last triangle
  CHECK(scene.source_of(15)->line == 8);
  CHECK(scene.source_of(26)->line == 8);
  CHECK(scene.source_of(27) == nullptr);  // past the last shape
  for (std::size_t shape = 0; shape < scene.shapes.size(); ++shape) {
    std::size_t source = 0;
    while (shape - firsts[source] >= counts[source]) ++source;
    INFO("shape " << shape);
    CHECK(scene.source_of(shape) == &scene.sources[source]);
  }
}

TEST_CASE("Id image: each pixel holds the linear list's closest shape, -1 where nothing is hit", "[render][id]") {
  const Scene scene = load_text("id_linear", kIdScene);
  const Frame frame = rendered_with(scene, AccelKind::kKdBvh);
  const std::unique_ptr<Accelerator> linear = make_accelerator(AccelKind::kLinear, scene.shapes);
  const ImageRays rays = scene.camera.image_rays(scene.width, scene.height);
  int hits = 0, misses = 0;
  std::set<std::int32_t> seen;
  for (int y = 0; y < scene.height; y += 3) {
    for (int x = 0; x < scene.width; x += 3) {
      INFO("pixel " << x << ", " << y);
      const std::optional<SceneHit> hit = linear->closest_hit(rays.ray(x, y), Interval{});
      const std::int32_t shape = frame.shape[frame.index(x, y)];
      if (hit) {
        CHECK(shape == std::int32_t(hit->shape_index));
        ++hits;
      } else {
        CHECK(shape == -1);
        ++misses;
      }
      seen.insert(shape);
    }
  }
  CHECK(hits > 50);
  CHECK(misses > 10);
  CHECK(seen.size() >= 5);  // the samples see several shapes, not one
}

TEST_CASE("Id image: every accelerator gives the very same shape indices and id image", "[render][id][accel]") {
  const Scene scene = load_text("id_accels", kIdScene);
  const Frame reference = rendered_with(scene, AccelKind::kLinear);
  const std::vector<std::uint8_t> reference_rgb = to_rgb8(reference, ImageMode::kId, DepthRange{});
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const Frame frame = rendered_with(scene, info.kind);
    CHECK(frame.shape == reference.shape);
    CHECK(frame.shape_group == reference.shape_group);
    CHECK(to_rgb8(frame, ImageMode::kId, DepthRange{}) == reference_rgb);
  }
  // And a second run, a new scene read of the same text, gives it again.
  const Scene again = load_text("id_accels_again", kIdScene);
  CHECK(to_rgb8(rendered_with(again, AccelKind::kBvh), ImageMode::kId, DepthRange{}) == reference_rgb);
}

TEST_CASE("Id image: one colour per shape, one per mesh, black for a miss", "[render][id]") {
  const Scene scene = load_text("id_colours", kIdScene);
  const Frame frame = rendered_with(scene, AccelKind::kKdBvh);
  const std::vector<std::uint8_t> rgb = to_rgb8(frame, ImageMode::kId, DepthRange{});
  std::map<std::size_t, Rgb8> colour_of_line;  // each source line's colour, from the pixels
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const std::size_t i = frame.index(x, y);
      const std::uint8_t* c = &rgb[(std::size_t(frame.height - 1 - y) * frame.width + x) * 3];
      const Rgb8 colour{c[0], c[1], c[2]};
      if (frame.shape[i] < 0) {
        CHECK(colour == Rgb8{0, 0, 0});
        continue;
      }
      const std::size_t line = scene.source_of(std::size_t(frame.shape[i]))->line;
      const auto [entry, first] = colour_of_line.emplace(line, colour);
      CHECK(entry->second == colour);                            // every pixel of a line (all a mesh's triangles) alike
      CHECK(std::min({colour[0], colour[1], colour[2]}) >= 64);  // never near a miss's black
    }
  }
  REQUIRE(colour_of_line.size() == 5);
  std::set<Rgb8> distinct;
  for (const auto& [line, colour] : colour_of_line) distinct.insert(colour);
  CHECK(distinct.size() == 5);
}

TEST_CASE("Id image: a shape's colour is a function of its key alone, and neighbours differ", "[render][id]") {
  CHECK(shape_colour(7) == shape_colour(7));
  std::set<Rgb8> colours;
  for (std::uint32_t key = 0; key < 64; ++key) colours.insert(shape_colour(key));
  CHECK(colours.size() == 64);
}

TEST_CASE("Id image: each hit pixel's colour is its own shape's material, and its group its line's first shape",
          "[render][id]") {
  // Each shape command under a material of its own, so that a colour taken from the wrong line
  // shows; rendered twice into one frame, the second pass over the first's buffers.
  const Scene scene =
      load_text("id_materials",
                "screen 48 36\ncamera 0.05 0.03 6.1 0.5 x 3\n"
                "brdf 0.9 0.1 0.1 0 0 0 1\nsphere -1.07 0.02 0.1 0.93\n"
                "brdf 0.1 0.9 0.1 0 0 0 1\nsphere 1.11 -0.04 -0.2 1.02\n"
                "brdf 0.1 0.1 0.9 0 0 0 1\nbox -3.1 -2.9 -2.03 6.3 5.7 0.47\n"
                "brdf 0.5 0.5 0.1 0 0 0 1\nmesh " RAYCAST_TEST_DATA_DIR
                "/cube.ply 0.13 1.37 0.21 0.53 z 17\n"
                "brdf 0.1 0.5 0.5 0 0 0 1\nmesh " RAYCAST_TEST_DATA_DIR "/cube.ply -1.93 -1.71 0.31 0.61 y 23\n");
  const BuiltAccelerator built = build_accelerator(AccelKind::kBvh, scene.shapes);
  Frame frame;
  std::set<std::size_t> materials_seen;
  for (int pass = 0; pass < 2; ++pass) {
    render(scene, scene.camera, *built.structure, scene.width, scene.height, frame);
    for (std::size_t i = 0; i < frame.shape.size(); ++i) {
      if (!frame.hit[i]) continue;
      const std::size_t shape = std::size_t(frame.shape[i]);
      INFO("pass " << pass << " pixel " << i << " shape " << shape);
      CHECK(frame.diffuse[i] == scene.material_of(shape).display_color());
      CHECK(frame.shape_group[i] == std::int32_t(scene.source_of(shape)->first_shape));
      materials_seen.insert(scene.material_of_shape[shape]);
    }
  }
  CHECK(materials_seen.size() == 5);
}
