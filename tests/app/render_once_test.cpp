// render_once: the view it is given rendered at the size it is given, its record filled in, and
// a second pass measuring every ray that leaves the timed pass's images as they were.
#include <catch2/catch.hpp>

#include "app/render_once.h"
#include "render/renderer.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

// A unit sphere at the origin; the file's camera looks at it from z = 10.
constexpr const char* kSphere = "screen 9 7\ncamera 0 0 10 0.5\nbrdf 0.2 0.4 0.6 0 0 0 1\nsphere 0 0 0 1\n";

}  // namespace

TEST_CASE("Render once: the camera given is the one rendered, at the size given", "[app][render_once]") {
  const Scene scene = load_text("render_once_camera", kSphere);
  Camera nearer = scene.camera;
  nearer.eye = Vec3(0, 0, 5);
  const RenderedFrame own = render_once(scene, scene.camera, AccelKind::kKdBvh, 9, 7, 1, true);
  const RenderedFrame moved = render_once(scene, nearer, AccelKind::kKdBvh, 15, 11, 1, true);
  REQUIRE((own.frame.width == 9 && own.frame.height == 7));
  REQUIRE((moved.frame.width == 15 && moved.frame.height == 11));
  // The centre pixel's ray runs along the axis to the near pole at z = 1: t = 9, and t = 4.
  CHECK(own.frame.depth[own.frame.index(4, 3)] == Approx(9.0));
  CHECK(moved.frame.depth[moved.frame.index(7, 5)] == Approx(4.0));
  CHECK(moved.record.camera.eye == Vec3(0, 0, 5));
}

TEST_CASE("Render once: the record holds the scene, the accelerator, the pass and the cost pass's summary",
          "[app][render_once]") {
  const Scene scene = load_text("render_once_record", kSmallScene);
  const RenderedFrame result = render_once(scene, scene.camera, AccelKind::kLinear, 16, 12, 2, true);
  const RenderRecord& record = result.record;
  CHECK(record.scene == scene.path);
  CHECK(record.shapes == 3);
  CHECK(record.accel == AccelKind::kLinear);
  CHECK(record.build_ms >= 0);
  CHECK(record.stats.rays == 16 * 12);
  CHECK_FALSE(record.stats.cancelled);
  CHECK(record.stats.threads == 2);
  CHECK(record.stats.render_ms > 0);
  CHECK(record.cost_pass_ms > 0);
  REQUIRE(record.cost);
  // The linear list tests every one of the three shapes on every ray, and no box.
  CHECK(record.cost->shape_tests_mean == 3);
  CHECK(record.cost->box_tests_mean == 0);
  CHECK(record.cost->tests_max == 3);
  CHECK(record.cost_counted);
  CHECK(result.frame.cost.size() == std::size_t(16 * 12));
  CHECK(result.frame.cost_counted);
  REQUIRE(result.built.structure);
  CHECK(result.built.structure->box_levels() == 0);  // the list it was traced with
}

TEST_CASE("Render once: the cost pass leaves the images of the timed pass, a plain render's", "[app][render_once]") {
  const Scene scene = load_text("render_once_images", kSmallScene);
  const RenderedFrame result = render_once(scene, scene.camera, AccelKind::kBvh, 24, 18, 1, true);
  const auto accelerator = make_accelerator(AccelKind::kBvh, scene.shapes);
  Frame plain;
  render(scene, scene.camera, *accelerator, 24, 18, plain);
  CHECK(result.frame.hit == plain.hit);
  CHECK(result.frame.depth == plain.depth);
  CHECK(result.frame.normal == plain.normal);
  CHECK(result.frame.diffuse == plain.diffuse);
  REQUIRE(result.built.structure);
  CHECK(result.built.structure->box_levels() > 0);  // the BVH, kept for --headless's v
}

TEST_CASE("Render once: the cost counts are marked counted exactly for the accelerators that count",
          "[app][render_once]") {
  const Scene scene = load_text("render_once_counted", kSmallScene);
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const RenderedFrame result = render_once(scene, scene.camera, info.kind, 8, 6, 1, true);
    const bool counts = info.kind != AccelKind::kEmbree;  // Embree cannot say what it tested
    CHECK(result.record.cost_counted == counts);
    CHECK(result.frame.cost_counted == counts);
    REQUIRE(result.record.cost);
    CHECK(result.record.cost->ns_mean > 0);  // every kind is timed
    CHECK((result.record.cost->tests_max > 0) == counts);
  }
}
