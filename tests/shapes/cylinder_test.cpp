// Cylinder: the shape checklist with hand-computed values. Most cases use the cylinder with
// base (0, 0, 0), axis (0, 0, 2) and radius 1: side x^2 + y^2 = 1 for z in [0, 2], caps z = 0, 2.
#include "shapes/cylinder.h"

#include <catch2/catch.hpp>

#include <cmath>
#include "shape_test_support.h"

namespace raycast {
namespace {

const Cylinder kCylinder(Vec3(0, 0, 0), Vec3(0, 0, 2), 1);

}  // namespace

TEST_CASE("Cylinder: a ray across the axis hits the side with the radial normal", "[shapes][cylinder]") {
  // From x = -5 at height 1 along +x: the side x = -1 is 4 away.
  const auto hit = kCylinder.intersect({Vec3(-5, 0, 1), Vec3(1, 0, 0)}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(4));
  check_vec(hit->point, Vec3(-1, 0, 1));
  check_vec(hit->normal, Vec3(-1, 0, 0));
  CHECK(hit->shape == &kCylinder);
}

TEST_CASE("Cylinder: a ray along the axis hits the near cap", "[shapes][cylinder]") {
  SECTION("from below: the base disc, normal -axis") {
    const auto hit = kCylinder.intersect({Vec3(0, 0, -3), Vec3(0, 0, 1)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(3));
    check_vec(hit->point, Vec3(0, 0, 0));
    check_vec(hit->normal, Vec3(0, 0, -1));
  }
  SECTION("from above: the top disc, normal +axis") {
    const auto hit = kCylinder.intersect({Vec3(0, 0, 5), Vec3(0, 0, -1)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(3));
    check_vec(hit->point, Vec3(0, 0, 2));
    check_vec(hit->normal, Vec3(0, 0, 1));
  }
  SECTION("parallel to the axis, off it but within the radius") {
    // (0.9, 0, -1) is 0.9 from the axis: the base disc at t = 1. The side quadratic has a = 0.
    const auto hit = kCylinder.intersect({Vec3(0.9, 0, -1), Vec3(0, 0, 1)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(1));
    check_vec(hit->point, Vec3(0.9, 0, 0));
    check_vec(hit->normal, Vec3(0, 0, -1));
  }
}

TEST_CASE("Cylinder: a ray parallel to the axis outside the radius misses", "[shapes][cylinder]") {
  CHECK_FALSE(kCylinder.intersect({Vec3(2, 0, -3), Vec3(0, 0, 1)}, Interval{}));
  CHECK_FALSE(kCylinder.intersect({Vec3(0.8, 0.8, 5), Vec3(0, 0, -1)}, Interval{}));  // 1.13 > 1
}

TEST_CASE("Cylinder: oblique rays near the rim choose side or cap correctly", "[shapes][cylinder]") {
  // All along (0.6, 0, 0.8), rising through the base plane z = 0 and the side x = -1.
  const Vec3 direction(0.6, 0, 0.8);
  SECTION("entering through the cap") {
    // From (0, 0, -1): z = 0 at t = 1/0.8 = 1.25, x = 0.75 <= 1, so the base disc.
    const auto hit = kCylinder.intersect({Vec3(0, 0, -1), direction}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(1.25));
    check_vec(hit->point, Vec3(0.75, 0, 0));
    check_vec(hit->normal, Vec3(0, 0, -1));
  }
  SECTION("entering through the cap although the infinite side is crossed first") {
    // From (-2, 0, -2): x = -1 at t = 1/0.6 = 5/3, but there z = -2 + 4/3 = -2/3 < 0 (rejected);
    // z = 0 at t = 2.5, x = -2 + 1.5 = -0.5, inside the disc.
    const auto hit = kCylinder.intersect({Vec3(-2, 0, -2), direction}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(2.5));
    check_vec(hit->point, Vec3(-0.5, 0, 0));
    check_vec(hit->normal, Vec3(0, 0, -1));
  }
  SECTION("passing beside the rim and hitting the side") {
    // From (-2, 0, -1): z = 0 at t = 1.25 where x = -1.25 is outside the disc; x = -1 at
    // t = 5/3 where z = -1 + 4/3 = 1/3 lies in [0, 2].
    const auto hit = kCylinder.intersect({Vec3(-2, 0, -1), direction}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(5.0 / 3));
    check_vec(hit->point, Vec3(-1, 0, 1.0 / 3));
    check_vec(hit->normal, Vec3(-1, 0, 0));
  }
  SECTION("passing the rim on the outside misses") {
    // From (-3, 0, 1): the side planes x = -1 and x = 1 are met at t = 10/3 and 20/3, where
    // z = 1 + 8/3 and 1 + 16/3 are above the top; the top plane z = 2 is met at t = 1.25,
    // where x = -2.25 is outside the disc; the base plane lies behind. A miss.
    CHECK_FALSE(kCylinder.intersect({Vec3(-3, 0, 1), direction}, Interval{}));
  }
}

TEST_CASE("Cylinder: a ray from inside hits the far side with the outward normal", "[shapes][cylinder]") {
  SECTION("across, the side") {
    const auto hit = kCylinder.intersect({Vec3(0, 0, 1), Vec3(1, 0, 0)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(1));
    check_vec(hit->point, Vec3(1, 0, 1));
    check_vec(hit->normal, Vec3(1, 0, 0));
  }
  SECTION("along the axis, the top cap") {
    const auto hit = kCylinder.intersect({Vec3(0, 0, 1), Vec3(0, 0, 1)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(1));
    check_vec(hit->point, Vec3(0, 0, 2));
    check_vec(hit->normal, Vec3(0, 0, 1));
  }
  SECTION("down the axis, the base cap, normal still outward") {
    const auto hit = kCylinder.intersect({Vec3(0, 0, 0.5), Vec3(0, 0, -1)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(0.5));
    check_vec(hit->normal, Vec3(0, 0, -1));
  }
}

TEST_CASE("Cylinder: rays that miss", "[shapes][cylinder]") {
  // y = 2 is beyond the radius; z = 3 is above the top; the infinite side would be hit at z = 3.
  CHECK_FALSE(kCylinder.intersect({Vec3(-5, 2, 1), Vec3(1, 0, 0)}, Interval{}));
  CHECK_FALSE(kCylinder.intersect({Vec3(-5, 0, 3), Vec3(1, 0, 0)}, Interval{}));
}

TEST_CASE("Cylinder: a cylinder behind the origin is not hit", "[shapes][cylinder]") {
  CHECK_FALSE(kCylinder.intersect({Vec3(5, 0, 1), Vec3(1, 0, 0)}, Interval{}));
  CHECK_FALSE(kCylinder.intersect({Vec3(0, 0, 5), Vec3(0, 0, 1)}, Interval{}));
}

TEST_CASE("Cylinder: a tangent ray touches the side at one point", "[shapes][cylinder]") {
  // The line y = 1, z = 1 touches x^2 + y^2 = 1 at (0, 1, 1): a double root at t = 5. Counted
  // as a hit, like the sphere's tangent; a hair farther out misses.
  const auto hit = kCylinder.intersect({Vec3(-5, 1, 1), Vec3(1, 0, 0)}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(5));
  check_vec(hit->point, Vec3(0, 1, 1));
  check_vec(hit->normal, Vec3(0, 1, 0));
  CHECK_FALSE(kCylinder.intersect({Vec3(-5, 1 + 1e-9, 1), Vec3(1, 0, 0)}, Interval{}));
}

TEST_CASE("Cylinder: the interval bounds are respected", "[shapes][cylinder]") {
  // From (-5, 0, 1) along +x: side hits at t = 4 (x = -1) and t = 6 (x = 1).
  const Ray ray{Vec3(-5, 0, 1), Vec3(1, 0, 0)};
  CHECK_FALSE(kCylinder.intersect(ray, Interval{kRayEpsilon, 4}));
  const auto far = kCylinder.intersect(ray, Interval{4.5, 100});
  REQUIRE(far);
  CHECK(far->t == exactly(6));
  check_vec(far->point, Vec3(1, 0, 1));
  check_vec(far->normal, Vec3(1, 0, 0));
  CHECK_FALSE(kCylinder.intersect(ray, Interval{6, 100}));
  // Along the axis from below: base cap at t = 3, top cap at t = 5.
  const auto top = kCylinder.intersect({Vec3(0, 0, -3), Vec3(0, 0, 1)}, Interval{3.5, 100});
  REQUIRE(top);
  CHECK(top->t == exactly(5));
  check_vec(top->normal, Vec3(0, 0, 1));
}

TEST_CASE("Cylinder: a negative axis gives the same solid and outward normals", "[shapes][cylinder]") {
  // Base (0, 0, 2), axis (0, 0, -2): the same cylinder, its "base" disc now at z = 2 with
  // normal -axis_unit = +z, still outward.
  const Cylinder flipped(Vec3(0, 0, 2), Vec3(0, 0, -2), 1);
  const auto bottom = flipped.intersect({Vec3(0, 0, -3), Vec3(0, 0, 1)}, Interval{});
  REQUIRE(bottom);
  CHECK(bottom->t == exactly(3));
  check_vec(bottom->normal, Vec3(0, 0, -1));
  const auto top = flipped.intersect({Vec3(0, 0, 5), Vec3(0, 0, -1)}, Interval{});
  REQUIRE(top);
  CHECK(top->t == exactly(3));
  check_vec(top->normal, Vec3(0, 0, 1));
  check_vec(flipped.bounds().min(), Vec3(-1, -1, -1));
  check_vec(flipped.bounds().max(), Vec3(1, 1, 3));
}

TEST_CASE("Cylinder: a tilted axis", "[shapes][cylinder]") {
  // Base B = (1, 1, 1), axis A = (2, 2, 0): length 2 sqrt(2), unit w = (1, 1, 0)/sqrt(2),
  // radius 0.5, mid-point M = (2, 2, 1). u = (1, -1, 0)/sqrt(2) is perpendicular to w.
  const Vec3 base(1, 1, 1);
  const Vec3 axis(2, 2, 0);
  const Vec3 w = Vec3(1, 1, 0) / std::sqrt(2.0);
  const Vec3 u = Vec3(1, -1, 0) / std::sqrt(2.0);
  const Vec3 mid(2, 2, 1);
  const Cylinder tilted(base, axis, 0.5);
  // The same solid, described from the other end.
  const Cylinder reversed(base + axis, -axis, 0.5);
  for (const Cylinder* cylinder : {&tilted, &reversed}) {
    INFO((cylinder == &tilted ? "from base" : "from the other end"));
    {  // across the axis: the side, 3 - 0.5 from the start
      const auto hit = cylinder->intersect({mid - 3 * u, u}, Interval{});
      REQUIRE(hit);
      CHECK(hit->t == exactly(2.5));
      check_vec(hit->point, mid - 0.5 * u);
      check_vec(hit->normal, -u);
    }
    {  // along +z under the middle: the side at z = 1 - 0.5
      const auto hit = cylinder->intersect({Vec3(2, 2, -5), Vec3(0, 0, 1)}, Interval{});
      REQUIRE(hit);
      CHECK(hit->t == exactly(5.5));
      check_vec(hit->point, Vec3(2, 2, 0.5));
      check_vec(hit->normal, Vec3(0, 0, -1));
    }
    {  // along the axis: the near disc, normal -w
      const auto hit = cylinder->intersect({base - 2 * w, w}, Interval{});
      REQUIRE(hit);
      CHECK(hit->t == exactly(2));
      check_vec(hit->point, base);
      check_vec(hit->normal, -w);
    }
    {  // back down the axis: the far disc, normal +w
      const auto hit = cylinder->intersect({base + axis + w, -w}, Interval{});
      REQUIRE(hit);
      CHECK(hit->t == exactly(1));
      check_vec(hit->point, base + axis);
      check_vec(hit->normal, w);
    }
    {  // parallel to the axis, 0.4 from it: the disc; 0.6 from it: a miss
      const auto hit = cylinder->intersect({base - 2 * w + Vec3(0, 0, 0.4), w}, Interval{});
      REQUIRE(hit);
      CHECK(hit->t == exactly(2));
      check_vec(hit->normal, -w);
      CHECK_FALSE(cylinder->intersect({base - 2 * w + Vec3(0, 0, 0.6), w}, Interval{}));
    }
  }
}

TEST_CASE("Cylinder: an axis along no coordinate plane", "[shapes][cylinder]") {
  // Base at the origin, axis (1, 2, 2): length 3, w = (1, 2, 2)/3, radius 1, mid-point
  // (0.5, 1, 1). u = (2, -1, 0)/sqrt(5) is perpendicular to w (2 - 2 + 0 = 0).
  const Cylinder cylinder(Vec3::Zero(), Vec3(1, 2, 2), 1);
  const Vec3 w = Vec3(1, 2, 2) / 3;
  const Vec3 u = Vec3(2, -1, 0) / std::sqrt(5.0);
  const Vec3 mid(0.5, 1, 1);
  const auto side = cylinder.intersect({mid + 4 * u, -u}, Interval{});
  REQUIRE(side);
  CHECK(side->t == exactly(3));
  check_vec(side->point, mid + u);
  check_vec(side->normal, u);
  const auto cap = cylinder.intersect({Vec3(1, 2, 2) + 2 * w, -w}, Interval{});
  REQUIRE(cap);
  CHECK(cap->t == exactly(2));
  check_vec(cap->point, Vec3(1, 2, 2));
  check_vec(cap->normal, w);
}

TEST_CASE("Cylinder: bounds are the end centres grown by the radius", "[shapes][cylinder]") {
  check_vec(kCylinder.bounds().min(), Vec3(-1, -1, -1));
  check_vec(kCylinder.bounds().max(), Vec3(1, 1, 3));
  // Base (1, 1, 1), axis (2, -2, 0.5), r = 0.5: ends (1, 1, 1) and (3, -1, 1.5).
  const Cylinder tilted(Vec3(1, 1, 1), Vec3(2, -2, 0.5), 0.5);
  check_vec(tilted.bounds().min(), Vec3(0.5, -1.5, 0.5));
  check_vec(tilted.bounds().max(), Vec3(3.5, 1.5, 2));
}

}  // namespace raycast
