// Triangle: the shape checklist with hand-computed values. Most cases use the triangle
// a = (0, 0, 0), b = (2, 0, 0), c = (0, 2, 0) in the plane z = 0, with every normal +z.
// A triangle has no inside, so "from inside" becomes "from the back side".
#include "shapes/triangle.h"

#include <catch2/catch.hpp>

#include <cmath>
#include "shape_test_support.h"

namespace raycast {
namespace {

const Vec3 kUp(0, 0, 1);
const TriangleMesh kMesh = one_face_mesh(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0), kUp, kUp, kUp);
const Triangle kTriangle(kMesh, 0);

// A ray straight up through (x, y, 0), starting one unit below the plane.
Ray up_through(double x, double y) { return {Vec3(x, y, -1), kUp}; }

}  // namespace

TEST_CASE("Triangle: a ray through the inside hits with the vertex normal", "[shapes][triangle]") {
  const auto hit = kTriangle.intersect(up_through(0.5, 0.5), Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(1));
  check_vec(hit->point, Vec3(0.5, 0.5, 0));
  check_vec(hit->normal, kUp);
  CHECK(hit->shape == &kTriangle);
}

TEST_CASE("Triangle: the back side is hit too, normal not flipped", "[shapes][triangle]") {
  const auto hit = kTriangle.intersect({Vec3(0.5, 0.5, 1), -kUp}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(1));
  check_vec(hit->point, Vec3(0.5, 0.5, 0));
  check_vec(hit->normal, kUp);
}

TEST_CASE("Triangle: a ray just outside each edge misses, just inside hits", "[shapes][triangle]") {
  SECTION("edge ab (y = 0)") {
    CHECK_FALSE(kTriangle.intersect(up_through(1, -0.01), Interval{}));
    CHECK(kTriangle.intersect(up_through(1, 0.01), Interval{}));
  }
  SECTION("edge ca (x = 0)") {
    CHECK_FALSE(kTriangle.intersect(up_through(-0.01, 1), Interval{}));
    CHECK(kTriangle.intersect(up_through(0.01, 1), Interval{}));
  }
  SECTION("edge bc (x + y = 2)") {
    CHECK_FALSE(kTriangle.intersect(up_through(1.01, 1.0), Interval{}));
    CHECK(kTriangle.intersect(up_through(0.99, 1.0), Interval{}));
  }
  SECTION("beyond a vertex") {
    CHECK_FALSE(kTriangle.intersect(up_through(2.01, 0.0), Interval{}));
    CHECK_FALSE(kTriangle.intersect(up_through(-0.01, -0.01), Interval{}));
  }
}

TEST_CASE("Triangle: edges and vertices are closed (a grazing ray hits)", "[shapes][triangle]") {
  // Through the middle of bc, (1, 1): barycentrics (0, 1/2, 1/2), u + v = 1 exactly. Closed
  // edges mean a ray through an edge shared by two triangles cannot slip between them.
  const auto on_edge = kTriangle.intersect(up_through(1, 1), Interval{});
  REQUIRE(on_edge);
  check_vec(on_edge->point, Vec3(1, 1, 0));
  const auto on_vertex = kTriangle.intersect(up_through(0, 0), Interval{});
  REQUIRE(on_vertex);
  CHECK(on_vertex->t == exactly(1));
}

TEST_CASE("Triangle: a ray in the triangle's plane misses", "[shapes][triangle]") {
  // det = e1 . (d x e2) = 0: no single crossing point.
  CHECK_FALSE(kTriangle.intersect({Vec3(-1, 0.5, 0), Vec3(1, 0, 0)}, Interval{}));
}

TEST_CASE("Triangle: a triangle behind the origin is not hit", "[shapes][triangle]") {
  CHECK_FALSE(kTriangle.intersect({Vec3(0.5, 0.5, 1), kUp}, Interval{}));
}

TEST_CASE("Triangle: the interval bounds are respected", "[shapes][triangle]") {
  // The only crossing is at t = 1; a triangle has no far side to fall back on.
  CHECK_FALSE(kTriangle.intersect(up_through(0.5, 0.5), Interval{kRayEpsilon, 1}));
  CHECK_FALSE(kTriangle.intersect(up_through(0.5, 0.5), Interval{1, 100}));
  CHECK(kTriangle.intersect(up_through(0.5, 0.5), Interval{0.9, 1.1}));
}

TEST_CASE("Triangle: the normal is the barycentric blend of the vertex normals", "[shapes][triangle]") {
  // Normals a: +z, b: +x, c: +y. The point (0.5, 1, 0) = a + 0.25 (b - a) + 0.5 (c - a) has
  // weights (0.25, 0.25, 0.5) for (a, b, c): blend (0.25, 0.5, 0.25), i.e. (1, 2, 1)/sqrt(6).
  const TriangleMesh mesh =
      one_face_mesh(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0), Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, 1, 0));
  const Triangle triangle(mesh, 0);
  const auto hit = triangle.intersect(up_through(0.5, 1), Interval{});
  REQUIRE(hit);
  check_vec(hit->normal, Vec3(1, 2, 1) / std::sqrt(6.0));
  // At a vertex the blend is that vertex's normal alone.
  const auto at_b = triangle.intersect(up_through(2, 0), Interval{});
  REQUIRE(at_b);
  check_vec(at_b->normal, Vec3(1, 0, 0));
}

TEST_CASE("Triangle: a vertex whose normal is unusable (stored as zero) takes the face normal", "[shapes][triangle]") {
  // Normals a: none, b and c: +x; the face normal is (b - a) x (c - a) / |...| = +z. At (0.5, 1, 0)
  // the weights (0.25, 0.25, 0.5) blend 0.25 (0, 0, 1) + 0.75 (1, 0, 0), i.e. (3, 0, 1)/sqrt(10).
  const TriangleMesh mesh =
      one_face_mesh(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0), Vec3::Zero(), Vec3(1, 0, 0), Vec3(1, 0, 0));
  const Triangle triangle(mesh, 0);
  const auto hit = triangle.intersect(up_through(0.5, 1), Interval{});
  REQUIRE(hit);
  check_vec(hit->normal, Vec3(3, 0, 1) / std::sqrt(10.0));
  const auto at_a = triangle.intersect(up_through(0, 0), Interval{});
  REQUIRE(at_a);
  check_vec(at_a->normal, kUp);
}

TEST_CASE("Triangle: a tilted triangle is hit at its centroid", "[shapes][triangle]") {
  // The triangle (1,0,0), (0,1,0), (0,0,1) lies in x + y + z = 1; the ray from the origin
  // along (1,1,1)/sqrt(3) meets it at the centroid (1/3, 1/3, 1/3), t = sqrt(3)/3.
  const Vec3 n = Vec3(1, 1, 1) / std::sqrt(3.0);
  const TriangleMesh mesh = one_face_mesh(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), n, n, n);
  const Triangle triangle(mesh, 0);
  const auto hit = triangle.intersect({Vec3::Zero(), n}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(std::sqrt(3.0) / 3));
  check_vec(hit->point, Vec3(1, 1, 1) / 3);
  check_vec(hit->normal, n);
}

TEST_CASE("Triangle: a degenerate triangle is detected and never hit", "[shapes][triangle]") {
  SECTION("collinear points") {
    const Vec3 a(0, 0, 0), b(1, 1, 1), c(2, 2, 2);
    CHECK(Triangle::is_degenerate(a, b, c));
    const TriangleMesh mesh = one_face_mesh(a, b, c, kUp, kUp, kUp);
    const Triangle triangle(mesh, 0);
    // Straight through the segment's middle point (1, 1, 1), and along the segment itself.
    CHECK_FALSE(triangle.intersect({Vec3(1, 1, 0), kUp}, Interval{}));
    CHECK_FALSE(triangle.intersect({Vec3(-1, -1, -1), Vec3(1, 1, 1).normalized()}, Interval{}));
  }
  SECTION("coincident points") {
    CHECK(Triangle::is_degenerate(Vec3(1, 2, 3), Vec3(1, 2, 3), Vec3(4, 5, 6)));
    CHECK(Triangle::is_degenerate(Vec3(1, 2, 3), Vec3(1, 2, 3), Vec3(1, 2, 3)));
    const TriangleMesh point_mesh = one_face_mesh(Vec3(1, 2, 3), Vec3(1, 2, 3), Vec3(1, 2, 3), kUp, kUp, kUp);
    const Triangle point(point_mesh, 0);
    CHECK_FALSE(point.intersect({Vec3(1, 2, 0), kUp}, Interval{}));
  }
  SECTION("nearly collinear: the angle's sine, about 5e-14, is below 1e-12") {
    // |(b - a) x (c - a)| = 1e-13, |b - a| |c - a| ~ 2.
    CHECK(Triangle::is_degenerate(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1e-13, 0)));
  }
  SECTION("thin and tiny triangles are not degenerate") {
    // A sine of 5e-10, and a well-shaped triangle 1e-6 across: the test is relative.
    CHECK_FALSE(Triangle::is_degenerate(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1e-9, 0)));
    CHECK_FALSE(Triangle::is_degenerate(Vec3(0, 0, 0), Vec3(1e-6, 0, 0), Vec3(0, 1e-6, 0)));
    CHECK_FALSE(Triangle::is_degenerate(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)));
  }
}

TEST_CASE("Triangle: bounds are the vertices' component-wise extremes", "[shapes][triangle]") {
  const TriangleMesh mesh = one_face_mesh(Vec3(1, -2, 3), Vec3(-4, 5, 0), Vec3(2, 1, -6), kUp, kUp, kUp);
  const Triangle triangle(mesh, 0);
  check_vec(triangle.bounds().min(), Vec3(-4, -2, -6));
  check_vec(triangle.bounds().max(), Vec3(2, 5, 3));
}

}  // namespace raycast
