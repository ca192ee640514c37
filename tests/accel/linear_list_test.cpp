// The linear list, the oracle the trees are checked against, checked itself against answers
// worked out by hand: the nearest shape of every kind, the open interval, rays from inside,
// packets of any length, and shapes that can never be hit.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "accel/linear_list.h"
#include "shape_test_support.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

using namespace raycast;

namespace {

const Vec3 kDown(0, 0, -1);

// Unit spheres on the z axis at z = -10, -5 and -20, in that scene order.
std::vector<std::unique_ptr<Shape>> spheres_on_the_axis() {
  std::vector<std::unique_ptr<Shape>> shapes;
  for (const double z : {-10.0, -5.0, -20.0}) shapes.push_back(std::make_unique<Sphere>(Vec3(0, 0, z), 1.0));
  return shapes;
}

}  // namespace

TEST_CASE("Linear list: the nearest shape along the ray wins, wherever it stands in the scene",
          "[accel][linear_list]") {
  const auto shapes = spheres_on_the_axis();
  const LinearList list(shapes);
  const std::optional<SceneHit> hit = list.closest_hit({Vec3::Zero(), kDown}, Interval{});
  REQUIRE(hit);
  CHECK(hit->shape_index == 1);  // the sphere at z = -5, entered at z = -4
  CHECK(hit->hit.t == exactly(4));
  CHECK(hit->hit.shape == shapes[1].get());
  check_vec(hit->hit.point, Vec3(0, 0, -4));
  check_vec(hit->hit.normal, Vec3(0, 0, 1));
  CHECK_FALSE(list.closest_hit({Vec3::Zero(), -kDown}, Interval{}));    // all behind
  CHECK_FALSE(list.closest_hit({Vec3(1.5, 0, 0), kDown}, Interval{}));  // beside them all
}

TEST_CASE("Linear list: hits at or before the interval's min, and at or beyond its max, are not taken",
          "[accel][linear_list]") {
  const auto shapes = spheres_on_the_axis();
  const LinearList list(shapes);
  const Ray ray{Vec3::Zero(), kDown};
  // The hits along the ray: 4 and 6 (shape 1), 9 and 11 (shape 0), 19 and 21 (shape 2).
  const auto answer = [&](double min, double max) { return list.closest_hit(ray, Interval{min, max}); };
  const std::optional<SceneHit> far_side = answer(4, 100);
  REQUIRE(far_side);
  CHECK(far_side->shape_index == 1);
  CHECK(far_side->hit.t == exactly(6));
  check_vec(far_side->hit.normal, Vec3(0, 0, -1));  // the outward normal of the far side
  const std::optional<SceneHit> next = answer(6, 100);
  REQUIRE(next);
  CHECK(next->shape_index == 0);
  CHECK(next->hit.t == exactly(9));
  CHECK_FALSE(answer(kRayEpsilon, 4));  // open: the hit at exactly 4 is outside
  CHECK_FALSE(answer(11, 19));
  const std::optional<SceneHit> last = answer(20, std::numeric_limits<double>::infinity());
  REQUIRE(last);
  CHECK(last->shape_index == 2);
  CHECK(last->hit.t == exactly(21));
}

TEST_CASE("Linear list: each kind of shape is found where its geometry puts it", "[accel][linear_list]") {
  // Rays straight down from z = 10 onto a triangle in z = 0 (at x = 0), a sphere (x = 5), a
  // box (x = 10) and a cylinder (x = 15), the last three with their tops at z = 1.
  TriangleMesh mesh;
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(std::make_unique<Cylinder>(Vec3(15, 0, -1), Vec3(0, 0, 2), 1.0));
  shapes.push_back(std::make_unique<Box>(Vec3(9, -1, -1), Vec3(2, 2, 2)));
  shapes.push_back(std::make_unique<Sphere>(Vec3(5, 0, 0), 1.0));
  const Vec3 up = Vec3::UnitZ();
  shapes.push_back(
      std::make_unique<Triangle>(mesh, mesh.add_face(Vec3(-1, -1, 0), Vec3(1, -1, 0), Vec3(0, 1, 0), up, up, up)));
  const LinearList list(shapes);
  const struct {
    double x;
    std::size_t shape;
    double t;
  } expected[] = {{0, 3, 10}, {5, 2, 9}, {10, 1, 9}, {15, 0, 9}};
  for (const auto& e : expected) {
    INFO("x = " << e.x);
    const std::optional<SceneHit> hit = list.closest_hit({Vec3(e.x, 0, 10), kDown}, Interval{});
    REQUIRE(hit);
    CHECK(hit->shape_index == e.shape);
    CHECK(hit->hit.t == exactly(e.t));
    check_vec(hit->hit.normal, up);
  }
  CHECK_FALSE(list.closest_hit({Vec3(2.5, 0, 10), kDown}, Interval{}));  // between the triangle and the sphere
}

TEST_CASE("Linear list: a ray from inside a solid finds its far side before anything beyond", "[accel][linear_list]") {
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(std::make_unique<Sphere>(Vec3(0, 0, -10), 1.0));
  shapes.push_back(std::make_unique<Box>(Vec3(-1, -1, -1), Vec3(2, 2, 2)));  // around the origin
  const LinearList list(shapes);
  const std::optional<SceneHit> hit = list.closest_hit({Vec3::Zero(), kDown}, Interval{});
  REQUIRE(hit);
  CHECK(hit->shape_index == 1);
  CHECK(hit->hit.t == exactly(1));
  check_vec(hit->hit.normal, Vec3(0, 0, -1));  // outward, away from the ray's origin
}

TEST_CASE("Linear list: a degenerate triangle is never hit, yet counted as a shape tested", "[accel][linear_list]") {
  TriangleMesh mesh;
  std::vector<std::unique_ptr<Shape>> shapes;
  const Vec3 up = Vec3::UnitZ();
  // Three points on a line, straight across the ray's path at z = -1.
  shapes.push_back(
      std::make_unique<Triangle>(mesh, mesh.add_face(Vec3(-1, 0, -1), Vec3(0, 0, -1), Vec3(1, 0, -1), up, up, up)));
  shapes.push_back(std::make_unique<Sphere>(Vec3(0, 0, -5), 1.0));
  const LinearList list(shapes);
  TraversalCounts counts;
  const std::optional<SceneHit> hit = list.closest_hit_counted({Vec3::Zero(), kDown}, Interval{}, counts);
  REQUIRE(hit);
  CHECK(hit->shape_index == 1);
  CHECK(hit->hit.t == exactly(4));
  CHECK(counts.shape_tests == 2);
  CHECK(counts.box_tests == 0);
}

TEST_CASE("Linear list: a batch of rays of any length gets each ray's own answer, and none touches nothing",
          "[accel][linear_list]") {
  // Spheres of radius 0.4 at x = 0, 1, ..., 18, sphere i at z = -i: the ray down from (i, 0, 10)
  // meets only sphere i, at t = 10 + i - 0.4. Every fifth ray passes between the spheres.
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 19; ++i) shapes.push_back(std::make_unique<Sphere>(Vec3(i, 0, -i), 0.4));
  const LinearList list(shapes);
  std::vector<Ray> rays;
  for (int i = 0; i < 19; ++i) rays.push_back({Vec3(i % 5 == 4 ? i + 0.5 : i, 0, 10), kDown});  // 19: 2 packets + 3
  std::vector<std::optional<SceneHit>> answers(rays.size());
  list.closest_hits(rays.data(), rays.size(), Interval{}, answers.data());
  for (int i = 0; i < 19; ++i) {
    INFO("ray " << i);
    if (i % 5 == 4) {
      CHECK_FALSE(answers[std::size_t(i)]);
      continue;
    }
    REQUIRE(answers[std::size_t(i)]);
    CHECK(answers[std::size_t(i)]->shape_index == std::size_t(i));
    CHECK(answers[std::size_t(i)]->hit.t == Approx(10 + i - 0.4).epsilon(1e-12));
  }
  std::optional<SceneHit> untouched = SceneHit{};
  list.closest_hits(rays.data(), 0, Interval{}, &untouched);
  CHECK(untouched.has_value());  // no rays: nothing is written
}
