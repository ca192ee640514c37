// The Minimizer Eigen's BVMinimize drives, on its own, against its contract: minimumOnVolume is
// a float lower bound on any hit in the box (strictly below its entry, 0 or less from inside,
// +inf for a miss), minimumOnObject a float upper bound on the shape's true t, and the closest
// hit kept is the nearest, ties to the earlier scene shape. And ray_box_entry, worked by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>

#include "accel/kdbvh.h"
#include "accel/ray_minimizer.h"
#include "shapes/sphere.h"

using namespace raycast;

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

Eigen::AlignedBox3f box(float x0, float y0, float z0, float x1, float y1, float z1) {
  return Eigen::AlignedBox3f(Eigen::Vector3f(x0, y0, z0), Eigen::Vector3f(x1, y1, z1));
}

}  // namespace

TEST_CASE("Ray minimizer: ray_box_entry is the entry distance, 0 from inside, and nothing past t_max or behind",
          "[accel][ray_minimizer]") {
  const Eigen::AlignedBox3f unit_x = box(2, -1, -1, 3, 1, 1);
  const auto entry = [](const Ray& ray, const Eigen::AlignedBox3f& b, double t_max) {
    return ray_box_entry(ray, ray.direction.cwiseInverse(), b, t_max);
  };
  const Ray along_x{Vec3::Zero(), Vec3::UnitX()};
  CHECK(entry(along_x, unit_x, 100) == std::optional<double>(2.0));
  CHECK(entry(along_x, unit_x, 2.0) == std::optional<double>(2.0));  // [0, t_max] is closed
  CHECK_FALSE(entry(along_x, unit_x, 1.999));
  CHECK(entry(Ray{Vec3(2.5, 0, 0), Vec3::UnitX()}, unit_x, 100) == std::optional<double>(0.0));
  CHECK(entry(Ray{Vec3(5, 0, 0), -Vec3::UnitX()}, unit_x, 100) == std::optional<double>(2.0));
  CHECK_FALSE(entry(Ray{Vec3(5, 0, 0), Vec3::UnitX()}, unit_x, 100));  // behind
  // Along the diagonal of the xy plane into [1, 2] x [1, 2] x [-1, 1]: in at (1, 1, 0), t = sqrt 2.
  const Ray diagonal{Vec3::Zero(), Vec3(1, 1, 0).normalized()};
  const std::optional<double> corner = entry(diagonal, box(1, 1, -1, 2, 2, 1), 100);
  REQUIRE(corner);
  CHECK(*corner == Approx(std::sqrt(2.0)).epsilon(1e-12));
  // Beside the box's corner, the slabs' intervals do not overlap.
  CHECK_FALSE(entry(diagonal, box(1, 2.5, -1, 2, 3, 1), 100));
}

TEST_CASE("Ray minimizer: a volume's minimum lies strictly below its entry distance, as a float",
          "[accel][ray_minimizer]") {
  const Ray ray{Vec3::Zero(), Vec3::UnitX()};
  const RayMinimizer minimizer(ray, Interval{});
  const float at_two = minimizer.minimumOnVolume(box(2, -1, -1, 3, 1, 1));
  CHECK(at_two < 2.0f);
  CHECK(at_two == std::nextafter(2.0f, 0.0f));  // 2 is a float: one step down
  // Entered at 0.1, which no float holds: the nearest float, 0.1f, lies above 0.1, so the bound
  // is the float below it, then one more step down.
  const Ray from_behind{Vec3(-0.1, 0, 0), Vec3::UnitX()};  // the minimizer keeps a reference to its ray
  const RayMinimizer offset(from_behind, Interval{});
  const float at_tenth = offset.minimumOnVolume(box(0, -1, -1, 3, 1, 1));
  CHECK(double(at_tenth) < 0.1);
  CHECK(at_tenth == std::nextafter(std::nextafter(0.1f, 0.0f), 0.0f));
  // From inside: an entry of 0, and a bound just below it.
  const float inside = minimizer.minimumOnVolume(box(-1, -1, -1, 1, 1, 1));
  CHECK(inside < 0.0f);
  CHECK(inside == -std::numeric_limits<float>::denorm_min());
  CHECK(minimizer.minimumOnVolume(box(2, 5, -1, 3, 6, 1)) == kInfinity);     // beside the ray
  CHECK(minimizer.minimumOnVolume(box(-3, -1, -1, -2, 1, 1)) == kInfinity);  // behind it
  const RayMinimizer short_query(ray, Interval{kRayEpsilon, 1.5});
  CHECK(short_query.minimumOnVolume(box(2, -1, -1, 3, 1, 1)) == kInfinity);  // beyond interval.max
}

TEST_CASE("Ray minimizer: an object's minimum is its hit's t rounded up to a float, and the hit is kept",
          "[accel][ray_minimizer]") {
  const Sphere near_sphere(Vec3(5, 0, 0), 1.0), odd_sphere(Vec3(0.1 + 1, 0, 0), 1.0);
  const Ray ray{Vec3::Zero(), Vec3::UnitX()};
  RayMinimizer minimizer(ray, Interval{});
  CHECK_FALSE(minimizer.closest());
  const float four = minimizer.minimumOnObject(KdBvhObject{&near_sphere, 6});
  REQUIRE(minimizer.closest());
  CHECK(minimizer.closest()->t == Approx(4.0).epsilon(1e-12));
  CHECK(double(four) >= minimizer.closest()->t);
  CHECK(double(std::nextafter(four, 0.0f)) < minimizer.closest()->t);  // the least such float
  CHECK(minimizer.closest()->shape == &near_sphere);
  CHECK(minimizer.closest_index() == 6);
  // A hit at t = 0.1, which no float holds: the bound is the float at or above the true t.
  const float tenth = minimizer.minimumOnObject(KdBvhObject{&odd_sphere, 9});
  REQUIRE(minimizer.closest());
  const double t = minimizer.closest()->t;
  CHECK(t == Approx(0.1).epsilon(1e-12));
  CHECK(double(tenth) >= t);
  CHECK(double(std::nextafter(tenth, 0.0f)) < t);
  CHECK(minimizer.closest_index() == 9);
}

TEST_CASE("Ray minimizer: a nearer hit replaces the closest, a farther one or a miss never does",
          "[accel][ray_minimizer]") {
  const Sphere at_four(Vec3(5, 0, 0), 1.0), at_nine(Vec3(10, 0, 0), 1.0), beside(Vec3(0, 5, 0), 1.0);
  const Ray ray{Vec3::Zero(), Vec3::UnitX()};
  RayMinimizer minimizer(ray, Interval{});
  CHECK(minimizer.minimumOnObject(KdBvhObject{&beside, 0}) == kInfinity);
  CHECK_FALSE(minimizer.closest());
  minimizer.minimumOnObject(KdBvhObject{&at_nine, 1});
  CHECK(minimizer.closest_index() == 1);
  minimizer.minimumOnObject(KdBvhObject{&at_four, 2});
  CHECK(minimizer.closest_index() == 2);
  // Once a hit at 4 is known, a farther sphere is not even a hit within the search.
  CHECK(minimizer.minimumOnObject(KdBvhObject{&at_nine, 0}) == kInfinity);
  CHECK(minimizer.closest_index() == 2);
  CHECK(minimizer.closest()->t == Approx(4.0).epsilon(1e-12));
  // And a box beyond the closest hit is not worth opening.
  CHECK(minimizer.minimumOnVolume(box(6, -1, -1, 7, 1, 1)) == kInfinity);
  CHECK(minimizer.minimumOnVolume(box(3, -1, -1, 7, 1, 1)) < 4.0f);
}

TEST_CASE("Ray minimizer: on an exact tie the earlier scene shape is kept, whichever came first",
          "[accel][ray_minimizer]") {
  const Sphere sphere(Vec3(5, 0, 0), 1.0);  // the same sphere under several scene indices
  const Ray ray{Vec3::Zero(), Vec3::UnitX()};
  RayMinimizer minimizer(ray, Interval{});
  minimizer.minimumOnObject(KdBvhObject{&sphere, 5});
  minimizer.minimumOnObject(KdBvhObject{&sphere, 2});
  CHECK(minimizer.closest_index() == 2);
  minimizer.minimumOnObject(KdBvhObject{&sphere, 7});
  CHECK(minimizer.closest_index() == 2);
  // A box entered at exactly the best t is still opened: its tied shapes must be seen.
  CHECK(minimizer.minimumOnVolume(box(4, -1, -1, 6, 1, 1)) < 4.0f);
}

TEST_CASE("Ray minimizer: the counting minimizer counts every question and answers as the plain one",
          "[accel][ray_minimizer]") {
  const Sphere sphere(Vec3(5, 0, 0), 1.0), beside(Vec3(0, 5, 0), 1.0);
  const Ray ray{Vec3::Zero(), Vec3::UnitX()};
  RayMinimizer plain(ray, Interval{});
  TraversalCounts counts;
  CountingRayMinimizer counting(ray, Interval{}, counts);
  const Eigen::AlignedBox3f boxes[3] = {box(2, -1, -1, 3, 1, 1), box(-1, -1, -1, 1, 1, 1), box(2, 5, -1, 3, 6, 1)};
  for (const Eigen::AlignedBox3f& b : boxes) CHECK(counting.minimumOnVolume(b) == plain.minimumOnVolume(b));
  for (const Sphere* s : {&sphere, &beside})
    CHECK(counting.minimumOnObject(KdBvhObject{s, 0}) == plain.minimumOnObject(KdBvhObject{s, 0}));
  CHECK(counts.box_tests == 3);
  CHECK(counts.shape_tests == 2);
  REQUIRE(counting.closest());
  CHECK(counting.closest()->t == plain.closest()->t);
}
