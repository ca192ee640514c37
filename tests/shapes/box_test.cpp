// Box: the shape checklist with hand-computed values. Most cases use the box from corner
// (1, 2, 3) with diagonal (2, 4, 6), so it spans x in [1, 3], y in [2, 6], z in [3, 9].
#include "shapes/box.h"

#include <catch2/catch.hpp>

#include "shape_test_support.h"

namespace raycast {
namespace {

const Box kBox(Vec3(1, 2, 3), Vec3(2, 4, 6));

// The unit direction (2, 3, 6) / 7 (4 + 9 + 36 = 49), so no slab is entered by accident.
const Vec3 kOblique = Vec3(2, 3, 6) / 7;

}  // namespace

TEST_CASE("Box: a ray from outside hits the face of the last slab it enters", "[shapes][box]") {
  // From the origin along (2, 3, 6) / 7 the slabs are x: t in [1, 3] * 7/2 = [3.5, 10.5],
  // y: [2, 6] * 7/3 = [4.667, 14], z: [3, 9] * 7/6 = [3.5, 10.5]. The overlap starts at
  // t = 14/3 on the y-min face, at (2, 3, 6)/7 * 14/3 = (4/3, 2, 4).
  const auto hit = kBox.intersect({Vec3::Zero(), kOblique}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(14.0 / 3));
  check_vec(hit->point, Vec3(4.0 / 3, 2, 4));
  check_vec(hit->normal, Vec3(0, -1, 0));
  CHECK(hit->shape == &kBox);
}

TEST_CASE("Box: an axis-aligned ray hits the facing face", "[shapes][box]") {
  // Two zero direction components: their slabs are all of t (the origin lies inside them).
  SECTION("along +x, entering at x = 1") {
    const auto hit = kBox.intersect({Vec3(0, 4, 6), Vec3(1, 0, 0)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(1));
    check_vec(hit->point, Vec3(1, 4, 6));
    check_vec(hit->normal, Vec3(-1, 0, 0));
  }
  SECTION("along -z, entering at z = 9") {
    const auto hit = kBox.intersect({Vec3(2, 4, 20), Vec3(0, 0, -1)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(11));
    check_vec(hit->point, Vec3(2, 4, 9));
    check_vec(hit->normal, Vec3(0, 0, 1));
  }
}

TEST_CASE("Box: a ray from inside hits the far side with the outward normal", "[shapes][box]") {
  SECTION("from the centre, axis-aligned") {
    // Centre (2, 4, 6) along -z: the z-min face z = 3 is 3 away.
    const auto hit = kBox.intersect({Vec3(2, 4, 6), Vec3(0, 0, -1)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(3));
    check_vec(hit->point, Vec3(2, 4, 3));
    check_vec(hit->normal, Vec3(0, 0, -1));
  }
  SECTION("oblique, leaving through the first slab it exits") {
    // From (2, 3, 4) the exits are x: 1 * 7/2 = 3.5, y: 3 * 7/3 = 7, z: 5 * 7/6 = 5.83, so it
    // leaves through x = 3 at (2, 3, 4) + 3.5 (2, 3, 6)/7 = (3, 4.5, 7).
    const auto hit = kBox.intersect({Vec3(2, 3, 4), kOblique}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(3.5));
    check_vec(hit->point, Vec3(3, 4.5, 7));
    check_vec(hit->normal, Vec3(1, 0, 0));
  }
}

TEST_CASE("Box: rays that miss", "[shapes][box]") {
  SECTION("axis-aligned, outside another slab") {
    // y = 0 is below the y slab [2, 6], and the ray never changes y.
    CHECK_FALSE(kBox.intersect({Vec3(0, 0, 6), Vec3(1, 0, 0)}, Interval{}));
  }
  SECTION("oblique, the slabs do not overlap") {
    // From (0, 10, 0): y is already above 6 and rising.
    CHECK_FALSE(kBox.intersect({Vec3(0, 10, 0), kOblique}, Interval{}));
  }
  SECTION("oblique, passing a corner") {
    // From (0, 0, 0) along (1, 1, 0)/sqrt(2) at z = 0: outside the z slab [3, 9] for ever.
    CHECK_FALSE(kBox.intersect({Vec3(0, 0, 0), Vec3(1, 1, 0).normalized()}, Interval{}));
  }
}

TEST_CASE("Box: a box behind the origin is not hit", "[shapes][box]") {
  // From x = 5 along +x: both x planes lie at negative t.
  CHECK_FALSE(kBox.intersect({Vec3(5, 4, 6), Vec3(1, 0, 0)}, Interval{}));
}

TEST_CASE("Box: a ray running inside a face plane hits (the slabs are closed)", "[shapes][box]") {
  // y = 2 is the y-min face plane: (2 - 2) * (1/0) is NaN, which must not decide anything.
  // The ray grazes along the face and we count that as a hit where it enters the x slab.
  SECTION("towards +x, on the y-min plane") {
    const auto hit = kBox.intersect({Vec3(0, 2, 6), Vec3(1, 0, 0)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(1));
    check_vec(hit->point, Vec3(1, 2, 6));
    check_vec(hit->normal, Vec3(-1, 0, 0));
  }
  SECTION("towards -x, on the y-max plane") {
    const auto hit = kBox.intersect({Vec3(5, 6, 6), Vec3(-1, 0, 0)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(2));
    check_vec(hit->point, Vec3(3, 6, 6));
    check_vec(hit->normal, Vec3(1, 0, 0));
  }
  SECTION("a negative zero component behaves like a positive one") {
    // 1 / -0 = -inf flips the order of that axis' t's; the answer must not change.
    const auto hit = kBox.intersect({Vec3(0, 2, 6), Vec3(1, -0.0, 0)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(1));
    check_vec(hit->normal, Vec3(-1, 0, 0));
  }
  SECTION("along an edge (two face planes at once)") {
    // y = 2 and z = 3 both on their min planes: enters the x slab at x = 1.
    const auto hit = kBox.intersect({Vec3(0, 2, 3), Vec3(1, 0, 0)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(1));
    check_vec(hit->normal, Vec3(-1, 0, 0));
  }
}

TEST_CASE("Box: a ray starting exactly on a face", "[shapes][box]") {
  SECTION("going inwards, it hits the opposite face") {
    // On x = 1 going +x: the entry at t = 0 is below kRayEpsilon, the exit x = 3 is at t = 2.
    const auto hit = kBox.intersect({Vec3(1, 4, 6), Vec3(1, 0, 0)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(2));
    check_vec(hit->point, Vec3(3, 4, 6));
    check_vec(hit->normal, Vec3(1, 0, 0));
  }
  SECTION("going outwards, it does not find its own face") {
    // On x = 1 going -x: entry t = -2, exit t = 0, neither in (1e-4, inf).
    CHECK_FALSE(kBox.intersect({Vec3(1, 4, 6), Vec3(-1, 0, 0)}, Interval{}));
  }
  SECTION("going along the face, it leaves through the edge's other face") {
    // On x = 1 going +y from y = 4: x's t's are NaN and +inf; it exits y = 6 at t = 2.
    const auto hit = kBox.intersect({Vec3(1, 4, 6), Vec3(0, 1, 0)}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(2));
    check_vec(hit->point, Vec3(1, 6, 6));
    check_vec(hit->normal, Vec3(0, 1, 0));
  }
}

TEST_CASE("Box: the interval bounds are respected", "[shapes][box]") {
  // From (0, 4, 6) along +x the box is entered at t = 1 (x = 1) and left at t = 3 (x = 3).
  const Ray ray{Vec3(0, 4, 6), Vec3(1, 0, 0)};
  SECTION("a hit beyond max is not reported") {
    CHECK_FALSE(kBox.intersect(ray, Interval{kRayEpsilon, 0.5}));
    CHECK_FALSE(kBox.intersect(ray, Interval{kRayEpsilon, 1}));
  }
  SECTION("an entry before min gives way to the exit") {
    const auto hit = kBox.intersect(ray, Interval{1.5, 100});
    REQUIRE(hit);
    CHECK(hit->t == exactly(3));
    check_vec(hit->point, Vec3(3, 4, 6));
    check_vec(hit->normal, Vec3(1, 0, 0));
  }
  SECTION("both outside the interval: nothing") {
    CHECK_FALSE(kBox.intersect(ray, Interval{1.5, 2.5}));
    CHECK_FALSE(kBox.intersect(ray, Interval{3.5, 100}));
  }
}

TEST_CASE("Box: a negative diagonal spans the same box", "[shapes][box]") {
  // Corner (3, 6, 9) with diagonal (-2, -4, -6), and corner (3, 2, 9) with (-2, 4, -6), are
  // both the box [1, 3] x [2, 6] x [3, 9]: same bounds, same hit as the first test case.
  const Box flipped(Vec3(3, 6, 9), Vec3(-2, -4, -6));
  const Box mixed(Vec3(3, 2, 9), Vec3(-2, 4, -6));
  for (const Box* box : {&flipped, &mixed}) {
    check_vec(box->bounds().min(), Vec3(1, 2, 3));
    check_vec(box->bounds().max(), Vec3(3, 6, 9));
    const auto hit = box->intersect({Vec3::Zero(), kOblique}, Interval{});
    REQUIRE(hit);
    CHECK(hit->t == exactly(14.0 / 3));
    check_vec(hit->normal, Vec3(0, -1, 0));
  }
}

TEST_CASE("Box: bounds are the two corners, ordered", "[shapes][box]") {
  check_vec(kBox.bounds().min(), Vec3(1, 2, 3));
  check_vec(kBox.bounds().max(), Vec3(3, 6, 9));
}

}  // namespace raycast
