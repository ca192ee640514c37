// Sphere: the shape checklist with hand-computed values. Most cases use the sphere of
// centre (1, 2, 3) and radius 2, so it spans x in [-1, 3], y in [0, 4], z in [1, 5].
#include "shapes/sphere.h"

#include <catch2/catch.hpp>

#include <cmath>
#include "shape_test_support.h"

namespace raycast {
namespace {

const Sphere kSphere(Vec3(1, 2, 3), 2);

}  // namespace

TEST_CASE("Sphere: a ray from outside hits the near side with the outward normal", "[shapes][sphere]") {
  // From z = -5 along +z through the centre's (x, y): the near pole is z = 3 - 2 = 1, t = 1 - (-5) = 6.
  const auto hit = kSphere.intersect({Vec3(1, 2, -5), Vec3(0, 0, 1)}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(6));
  check_vec(hit->point, Vec3(1, 2, 1));
  check_vec(hit->normal, Vec3(0, 0, -1));
  CHECK(hit->shape == &kSphere);
}

TEST_CASE("Sphere: an oblique ray hits where the 3-4-5 triangle says", "[shapes][sphere]") {
  // Unit sphere at the origin, ray from (-3, -4, 0) towards it: distance 5, so t = 5 - 1 = 4 and
  // the point is the unit vector towards the origin of the ray, (-0.6, -0.8, 0), which is also the normal.
  const Sphere sphere(Vec3::Zero(), 1);
  const auto hit = sphere.intersect({Vec3(-3, -4, 0), Vec3(0.6, 0.8, 0)}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(4));
  check_vec(hit->point, Vec3(-0.6, -0.8, 0));
  check_vec(hit->normal, Vec3(-0.6, -0.8, 0));
}

TEST_CASE("Sphere: a ray from inside hits the far side with the outward normal", "[shapes][sphere]") {
  SECTION("from the centre") {
    // Along +x from the centre: the surface is one radius away, at (3, 2, 3).
    const auto hit = kSphere.intersect({Vec3(1, 2, 3), Vec3(1, 0, 0)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(2));
    check_vec(hit->point, Vec3(3, 2, 3));
    check_vec(hit->normal, Vec3(1, 0, 0));
  }
  SECTION("off centre") {
    // From z = 4 along -z: the lower pole z = 1 is 3 away; the normal points down, out of the sphere.
    const auto hit = kSphere.intersect({Vec3(1, 2, 4), Vec3(0, 0, -1)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(3));
    check_vec(hit->point, Vec3(1, 2, 1));
    check_vec(hit->normal, Vec3(0, 0, -1));
  }
}

TEST_CASE("Sphere: a ray passing farther than the radius misses", "[shapes][sphere]") {
  // The line x = 1, y = 5 is 3 from the centre's line, more than the radius 2.
  CHECK_FALSE(kSphere.intersect({Vec3(1, 5, -5), Vec3(0, 0, 1)}, Interval{}));
}

TEST_CASE("Sphere: a tangent ray touches at the single point", "[shapes][sphere]") {
  // The line x = 1, y = 4 is exactly 2 from the centre: the discriminant is 0, a double root at
  // z = 3 (t = 8), point (1, 4, 3), normal +y. We count the touch as a hit; a hair farther misses.
  const auto hit = kSphere.intersect({Vec3(1, 4, -5), Vec3(0, 0, 1)}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(8));
  check_vec(hit->point, Vec3(1, 4, 3));
  check_vec(hit->normal, Vec3(0, 1, 0));
  CHECK_FALSE(kSphere.intersect({Vec3(1, 4 + 1e-9, -5), Vec3(0, 0, 1)}, Interval{}));
}

TEST_CASE("Sphere: a sphere behind the origin is not hit", "[shapes][sphere]") {
  // From z = 10 along +z: both roots (t = -5 and t = -9) are negative.
  CHECK_FALSE(kSphere.intersect({Vec3(1, 2, 10), Vec3(0, 0, 1)}, Interval{}));
}

TEST_CASE("Sphere: the interval bounds are respected", "[shapes][sphere]") {
  // The ray of the first case meets the sphere at t = 6 (z = 1) and t = 10 (z = 5).
  const Ray ray{Vec3(1, 2, -5), Vec3(0, 0, 1)};
  SECTION("a hit beyond max is not reported, and max itself is excluded") {
    CHECK_FALSE(kSphere.intersect(ray, Interval{kRayEpsilon, 5}));
    CHECK_FALSE(kSphere.intersect(ray, Interval{kRayEpsilon, 6}));
    REQUIRE(kSphere.intersect(ray, Interval{kRayEpsilon, 6.5}));
  }
  SECTION("a near hit before min gives way to the far one") {
    const auto hit = kSphere.intersect(ray, Interval{7, 100});
    REQUIRE(hit);
    CHECK(hit->t == exactly(10));
    check_vec(hit->point, Vec3(1, 2, 5));
    check_vec(hit->normal, Vec3(0, 0, 1));
  }
  SECTION("both roots outside the interval: nothing") { CHECK_FALSE(kSphere.intersect(ray, Interval{10, 100})); }
}

TEST_CASE("Sphere: a ray starting on the surface does not find itself", "[shapes][sphere]") {
  // Leaving the lower pole downwards: the only roots are t = 0 and t = -4, both below kRayEpsilon.
  CHECK_FALSE(kSphere.intersect({Vec3(1, 2, 1), Vec3(0, 0, -1)}, Interval{}));
  // Leaving it upwards: the far pole is 4 away.
  const auto hit = kSphere.intersect({Vec3(1, 2, 1), Vec3(0, 0, 1)}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(4));
}

TEST_CASE("Sphere: a non-unit direction scales t, not the point", "[shapes][sphere]") {
  // Direction (0, 0, 2): the pole z = 1 is 6 units away, reached at t = 3.
  const auto hit = kSphere.intersect({Vec3(1, 2, -5), Vec3(0, 0, 2)}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(3));
  check_vec(hit->point, Vec3(1, 2, 1));
  check_vec(hit->normal, Vec3(0, 0, -1));
}

TEST_CASE("Sphere: a ray from far away still finds the near side precisely", "[shapes][sphere]") {
  // Unit sphere, origin 1e8 away: t = 1e8 - 1. The textbook c = |o - C|^2 - r^2 = 1e16 - 1 is
  // not representable, so only the stable forms keep t to within ~1e-8.
  const Sphere sphere(Vec3::Zero(), 1);
  const auto hit = sphere.intersect({Vec3(0, 0, -1e8), Vec3(0, 0, 1)}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == Approx(1e8 - 1).epsilon(0).margin(1e-6));
  CHECK(hit->point.z() == Approx(-1).epsilon(0).margin(1e-6));
}

TEST_CASE("Sphere: bounds are the centre plus and minus the radius", "[shapes][sphere]") {
  const Box3 box = kSphere.bounds();
  check_vec(box.min(), Vec3(-1, 0, 1));
  check_vec(box.max(), Vec3(3, 4, 5));
}

}  // namespace raycast
