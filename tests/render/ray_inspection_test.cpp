// The inspector's walk against the other ways of knowing a ray: its tests are the cost image's at
// that pixel and its hit is the render's (same shape, same t, bit for bit), for every structure
// and every pixel of a small scene; its steps against walks worked out by hand; inspect.json's
// form; and --inspect's pixel.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "accel/accel_kinds.h"
#include "accel/kdbvh.h"
#include "render/ray_inspection.h"
#include "render/renderer.h"
#include "shapes/sphere.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

// Spheres, boxes, cylinders and a mesh, so that both trees have several levels, leaves of mixed
// shapes, rays that miss everything and rays that graze.
std::string mixed_scene() {
  std::ostringstream text;
  text << "screen 48 36\ncamera 0 0 14 0.5\nbrdf 0.5 0.5 0.5 0 0 0 1\n";
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 6; ++j)
      text << "sphere " << (i - 3.5) * 1.3 << ' ' << (j - 2.5) * 1.3 << ' ' << (i + j) % 3 << " 0.45\n";
  text
      << "box -5 -4 -3 10 8 0.5\nbox -1 -1 1 0.7 0.7 0.7\ncylinder 2 -2 0 0.5 0.5 2 0.3\ncylinder -3 2 1 0 0 1.5 0.4\n";
  text << "mesh " << RAYCAST_SOURCE_DIR << "/scenes/octahedron.obj 1 1 2 1.5\n";
  text << "mesh " << RAYCAST_SOURCE_DIR << "/scenes/octahedron.obj -2 -1 2.5 1 x 30\n";
  return text.str();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<std::unique_ptr<Shape>> spheres_along_z(int count) {
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < count; ++i) shapes.push_back(std::make_unique<Sphere>(Vec3(0, 0, -3.0 * i), 1.0));
  return shapes;
}

PixelInspection walk_of(const Accelerator& accelerator, const std::string& name, const Ray& ray,
                        const std::vector<std::unique_ptr<Shape>>& shapes) {
  PixelInspection inspection;
  inspection.accel = name;
  inspection.ray = ray;
  inspection.hit = accelerator.closest_hit_walked(ray, Interval{}, inspection.walk);
  label_beyond_best(inspection.walk, shapes, ray, Interval{});
  return inspection;
}

}  // namespace

TEST_CASE("Inspector: every pixel's walk tests what the cost image counts and hits what the render shows",
          "[render][inspect]") {
  const Scene scene = load_text("inspect_mixed", mixed_scene());
  REQUIRE(scene.shapes.size() > 60);
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const BuiltAccelerator built = build_accelerator(info.kind, scene.shapes);
    Frame costed, plain;
    RenderOptions cost_options;
    cost_options.cost = true;
    render(scene, scene.camera, *built.structure, scene.width, scene.height, costed, cost_options);
    render(scene, scene.camera, *built.structure, scene.width, scene.height, plain);
    std::size_t hits = 0, boxes_skipped = 0, farther = 0;
    for (int y = 0; y < scene.height; ++y) {
      for (int x = 0; x < scene.width; ++x) {
        INFO("pixel " << x << ',' << y);
        const PixelInspection inspection =
            inspect_pixel(scene, scene.camera, scene.width, scene.height, *built.structure, info.name, x, y);
        const std::size_t i = plain.index(x, scene.height - 1 - y);
        // The hit: the render's shape and depth, and the uncounted query's t bit for bit.
        const std::optional<SceneHit> query = built.structure->closest_hit(inspection.ray, Interval{});
        REQUIRE(bool(inspection.hit) == bool(query));
        REQUIRE(bool(inspection.hit) == bool(plain.hit[i]));
        if (inspection.hit) {
          ++hits;
          CHECK(inspection.hit->shape_index == query->shape_index);
          CHECK(same_bits(inspection.hit->hit.t, query->hit.t));
          CHECK(std::int32_t(inspection.hit->shape_index) == plain.shape[i]);
          CHECK(float(inspection.hit->hit.t) == plain.depth[i]);
        }
        if (!info.exact) {  // Embree cannot tell its steps
          CHECK_FALSE(inspection.walk.steps_known);
          CHECK(inspection.walk.steps.empty());
          continue;
        }
        // The tests: the cost image's, and one step for each.
        REQUIRE(inspection.walk.steps_known);
        CHECK(inspection.walk.counts.box_tests == costed.cost[i].box_tests);
        CHECK(inspection.walk.counts.shape_tests == costed.cost[i].shape_tests);
        CHECK(inspection.walk.box_steps() == std::size_t(costed.cost[i].box_tests));
        CHECK(inspection.walk.shape_steps() == std::size_t(costed.cost[i].shape_tests));
        // The last shape that became the best is the hit.
        std::optional<std::size_t> last_best;
        for (const WalkStep& step : inspection.walk.steps) {
          if (step.is_box) {
            boxes_skipped += step.outcome == WalkOutcome::kSkipped;
            CHECK((step.outcome == WalkOutcome::kOpened || step.outcome == WalkOutcome::kSkipped ||
                   step.outcome == WalkOutcome::kMissed));
            CHECK(std::isnan(step.t) == (step.outcome == WalkOutcome::kMissed));
            // A skipped box lies beyond the best hit as it stood then.
            if (step.outcome == WalkOutcome::kSkipped)
              CHECK((std::isnan(step.bound) ? step.t : step.bound) >= float(step.best_when_skipped));
            continue;
          }
          if (step.outcome == WalkOutcome::kHit) {
            last_best = step.shape;
            CHECK(step.t <= step.best);
          }
          if (step.outcome == WalkOutcome::kFarther) {
            ++farther;
            CHECK(step.t >= step.best);
          }
        }
        CHECK(bool(last_best) == bool(inspection.hit));
        if (last_best && inspection.hit) CHECK(*last_best == inspection.hit->shape_index);
      }
    }
    // The scene exercises what the checks are about.
    CHECK(hits > std::size_t(scene.width * scene.height / 4));
    if (info.exact) CHECK(farther > 0);
    if (info.kind == AccelKind::kBvh || info.kind == AccelKind::kKdBvh) CHECK(boxes_skipped > 0);
  }
}

TEST_CASE("Inspector: the linear list's walk is every shape in scene order, each hit, farther or missed",
          "[render][inspect]") {
  // Three spheres along the ray, met nearest first in scene order, and one beside it.
  auto shapes = spheres_along_z(3);
  shapes.push_back(std::make_unique<Sphere>(Vec3(5, 0, 0), 1.0));
  const auto linear = make_accelerator(AccelKind::kLinear, shapes);
  const PixelInspection walk = walk_of(*linear, "linear", Ray{Vec3(0, 0, 10), Vec3(0, 0, -1)}, shapes);
  REQUIRE(walk.walk.steps.size() == 4);
  const WalkOutcome expected[] = {WalkOutcome::kHit, WalkOutcome::kFarther, WalkOutcome::kFarther, WalkOutcome::kMiss};
  const double expected_t[] = {9, 12, 15};
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("step " << i);
    CHECK_FALSE(walk.walk.steps[i].is_box);
    CHECK(walk.walk.steps[i].shape == i);
    CHECK(walk.walk.steps[i].outcome == expected[i]);
    if (i < 3) CHECK(walk.walk.steps[i].t == Approx(expected_t[i]));
  }
  CHECK(std::isinf(walk.walk.steps[0].best));  // nothing found before it
  CHECK(walk.walk.steps[1].best == Approx(9));
  CHECK(std::isnan(walk.walk.steps[3].t));
  // Stepping goes from hit to hit; the summary counts the shapes the ray hits.
  CHECK(steps_to_show(walk) == std::vector<std::size_t>{0, 1, 2});
  const Scene none;
  // A scene without sources names a shape by its index alone.
  CHECK(walk_summary(none, walk).find(": 4 shapes tested, 3 hit, the nearest is shape 0 at t 9") != std::string::npos);

  // Met farthest first: each is the new best in turn.
  std::vector<std::unique_ptr<Shape>> reversed;
  for (int i = 2; i >= 0; --i) reversed.push_back(std::make_unique<Sphere>(Vec3(0, 0, -3.0 * i), 1.0));
  const auto list = make_accelerator(AccelKind::kLinear, reversed);
  const PixelInspection back = walk_of(*list, "linear", Ray{Vec3(0, 0, 10), Vec3(0, 0, -1)}, reversed);
  for (const WalkStep& step : back.walk.steps) CHECK(step.outcome == WalkOutcome::kHit);
  CHECK(back.walk.steps[2].best == Approx(12));
}

TEST_CASE("Inspector: a tree's walk opens its root's box first, and a ray that misses the scene makes one step",
          "[render][inspect]") {
  const auto shapes = spheres_along_z(12);
  for (AccelKind kind : {AccelKind::kKdBvh, AccelKind::kBvh}) {
    INFO(accel_name(kind));
    const auto tree = make_accelerator(kind, shapes);
    const PixelInspection missed = walk_of(*tree, accel_name(kind), Ray{Vec3(0, 50, 10), Vec3(0, 0, -1)}, shapes);
    REQUIRE(missed.walk.steps.size() == 1);
    CHECK(missed.walk.steps[0].is_box);
    CHECK(missed.walk.steps[0].level == 0);
    CHECK(missed.walk.steps[0].outcome == WalkOutcome::kMissed);
    CHECK_FALSE(missed.hit);

    // Down the row of spheres: the nearest, sphere 0 at t 9, is found, and every sphere beyond it
    // is either never reached (its box skipped or missed) or found farther.
    const PixelInspection down = walk_of(*tree, accel_name(kind), Ray{Vec3(0, 0, 10), Vec3(0, 0, -1)}, shapes);
    REQUIRE(down.hit);
    CHECK(down.hit->shape_index == 0);
    REQUIRE_FALSE(down.walk.steps.empty());
    CHECK(down.walk.steps[0].level == 0);
    CHECK(down.walk.steps[0].outcome == WalkOutcome::kOpened);
    CHECK(down.walk.steps[0].t == Approx(10 - 1));  // the root's box starts at z = 1
    // Levels below the root are one deeper than the opened box they came from: never deeper
    // than the tree, never 0 again.
    for (std::size_t i = 1; i < down.walk.steps.size(); ++i) {
      const WalkStep& step = down.walk.steps[i];
      if (!step.is_box) continue;
      CHECK(step.level >= 1);
      CHECK(step.level < tree->box_levels());
    }
    // Some box beyond the hit is skipped, once the hit was found, where the ray enters it.
    std::size_t skipped = 0;
    for (const WalkStep& step : down.walk.steps) {
      if (!step.is_box || step.outcome != WalkOutcome::kSkipped) continue;
      ++skipped;
      CHECK(step.best_when_skipped == Approx(9));
      CHECK(step.t > 9);
      CHECK(step.t == Approx(10 - step.box.max().z()));  // straight down: where it reaches the box's top
    }
    CHECK(skipped > 0);
    CHECK(down.walk.shape_steps() < shapes.size());
  }
}

TEST_CASE("Inspector: a KdBVH box it opened carries the float bound Eigen queued it with, just below its entry",
          "[render][inspect]") {
  const auto shapes = spheres_along_z(6);
  const KdBvh kdbvh(shapes);
  const PixelInspection walk = walk_of(kdbvh, "kdbvh", Ray{Vec3(0.2, 0.1, 10), Vec3(0, 0, -1)}, shapes);
  std::size_t boxes = 0;
  for (const WalkStep& step : walk.walk.steps) {
    if (!step.is_box || step.outcome != WalkOutcome::kOpened) continue;  // queued, then taken off
    ++boxes;
    CHECK(step.bound <= step.t);
    CHECK(step.bound == Approx(step.t).margin(1e-5));
    CHECK(float(step.bound) == step.bound);  // a float
  }
  CHECK(boxes >= 2);
}

TEST_CASE("Inspector: inspect.json holds the pixel, the ray, each step, the hit and the counts", "[render][inspect]") {
  const Scene scene = load_text("inspect_json", kSmallScene);
  const auto bvh = make_accelerator(AccelKind::kBvh, scene.shapes);
  // The left sphere (centre x -1.5, seen from 10 away through an image plane 2/3 wide at distance 1: column 24).
  const PixelInspection inspection = inspect_pixel(scene, scene.camera, 64, 48, *bvh, "bvh", 24, 24);
  const Json json = inspection_json(inspection);
  CHECK(json["pixel"] == Json::array({24, 24}));
  CHECK(json["accel"] == "bvh");
  CHECK(json["ray"]["origin"] == Json::array({0.0, 0.0, 10.0}));
  REQUIRE(json["hit"].is_object());
  CHECK(json["hit"]["shape"] == 0);
  const std::optional<Hit> sphere = scene.shapes[0]->intersect(inspection.ray, Interval{});
  REQUIRE(sphere);
  CHECK(json["hit"]["t"].get<double>() == sphere->t);
  CHECK(json["box_tests"] == inspection.walk.counts.box_tests);
  CHECK(json["shape_tests"] == inspection.walk.counts.shape_tests);
  long long boxes = 0, shapes = 0;
  for (const Json& step : json["steps"]) {
    if (step["kind"] == "box") {
      ++boxes;
      CHECK(step["box"].size() == 2);
      CHECK(step["level"].is_number_integer());
      CHECK((step["outcome"] == "opened" || step["outcome"] == "skipped" || step["outcome"] == "missed"));
      CHECK(step["t_enter"].is_null() == (step["outcome"] == "missed"));
    } else {
      ++shapes;
      CHECK(step["kind"] == "shape");
      CHECK((step["outcome"] == "hit" || step["outcome"] == "miss" || step["outcome"] == "farther"));
      CHECK(step["t"].is_null() == (step["outcome"] == "miss"));
    }
  }
  CHECK(boxes == json["box_tests"].get<long long>());
  CHECK(shapes == json["shape_tests"].get<long long>());
  // A pixel on the background: no hit.
  const Json corner = inspection_json(inspect_pixel(scene, scene.camera, 64, 48, *bvh, "bvh", 0, 0));
  CHECK(corner["hit"].is_null());
}

TEST_CASE("Inspector: the overlay's lines say what each step is", "[render][inspect]") {
  const Scene scene = load_text("inspect_lines", kSmallScene);
  const auto bvh = make_accelerator(AccelKind::kBvh, scene.shapes);
  const PixelInspection inspection = inspect_pixel(scene, scene.camera, 64, 48, *bvh, "bvh", 24, 24);
  REQUIRE_FALSE(inspection.walk.steps.empty());
  const std::string first = describe_step(scene, inspection, 0);
  CHECK(first.rfind("box 1 of ", 0) == 0);
  CHECK(first.find("level 0: entered at t ") != std::string::npos);
  CHECK(first.find(": opened") != std::string::npos);
  bool hit_line = false;
  for (std::size_t i = 0; i < inspection.walk.steps.size(); ++i) {
    const std::string line = describe_step(scene, inspection, i);
    if (line.find("sphere 0 (line 4): hit at t 9") == 0) hit_line = true;
  }
  CHECK(hit_line);
  CHECK(walk_summary(scene, inspection).find("bvh, pixel 24, 24: ") == 0);
  const std::string table = walk_table(scene, inspection);
  CHECK(table.find("outcome") != std::string::npos);
  CHECK(std::count(table.begin(), table.end(), '\n') == long(inspection.walk.steps.size() + 2));
  const std::string cut = walk_table(scene, inspection, 1);  // the summary, the heading, one row, how many more
  CHECK(std::count(cut.begin(), cut.end(), '\n') == 4);
}

TEST_CASE("Inspector: a pixel is two whole numbers inside the image", "[render][inspect]") {
  std::string error;
  const std::optional<PixelChoice> pixel = parse_pixel("12,7", error);
  REQUIRE(pixel);
  CHECK(pixel->x == 12);
  CHECK(pixel->y == 7);
  CHECK(pixel_inside(*pixel, 13, 8, error));
  CHECK_FALSE(pixel_inside(*pixel, 12, 8, error));
  CHECK(error == "pixel 12,7 is outside the 12x8 image (x from 0 to 11, y from 0 to 7)");
  CHECK_FALSE(pixel_inside(*pixel, 13, 7, error));
  for (const char* bad : {"", "12", "12,", ",7", "12;7", "1.5,2", "-1,2", "a,b", "12,7,3", "12, 7x"}) {
    INFO(bad);
    CHECK_FALSE(parse_pixel(bad, error));
    CHECK(error.find("expected the pixel as X,Y") == 0);
  }
}
