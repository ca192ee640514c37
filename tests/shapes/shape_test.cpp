// The shape interface's own parts: bounding_box, the float box the KdBVH is built on, which
// must hold the double box however the bounds round, and exactly<T>, which tells a shape's type.
// And the one rule every intersect shares: the interval is open at both ends.
#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "shape_test_support.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

using namespace raycast;

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// The float box holds the double box strictly, by at most two float steps on every side.
void check_rounded_outwards(const Shape& shape) {
  const Box3 box = shape.bounds();
  const Eigen::AlignedBox3f rounded = bounding_box(&shape);
  for (int i = 0; i < 3; ++i) {
    INFO("axis " << i << ": double [" << box.min()[i] << ", " << box.max()[i] << "], float [" << rounded.min()[i]
                 << ", " << rounded.max()[i] << "]");
    CHECK(double(rounded.min()[i]) < box.min()[i]);
    CHECK(double(rounded.max()[i]) > box.max()[i]);
    const float nearest_lo = static_cast<float>(box.min()[i]), nearest_hi = static_cast<float>(box.max()[i]);
    CHECK(rounded.min()[i] >= std::nextafter(std::nextafter(nearest_lo, -kInfinity), -kInfinity));
    CHECK(rounded.max()[i] <= std::nextafter(std::nextafter(nearest_hi, kInfinity), kInfinity));
  }
}

}  // namespace

TEST_CASE("Shape: bounding_box holds the double bounds strictly, rounded at most two float steps outwards",
          "[shapes][shape]") {
  // Decimal fractions that no float holds, so every bound has to be rounded.
  check_rounded_outwards(Sphere(Vec3(0.1, -0.2, 0.3), 0.7));
  check_rounded_outwards(Box(Vec3(1.1, 2.2, 3.3), Vec3(-0.01, 0.02, -0.03)));
  check_rounded_outwards(Cylinder(Vec3(-1e-3, 5e5 + 0.1, 1.0 / 3), Vec3(0.3, 0.4, 0.5), 0.15));
  const TriangleMesh mesh = one_face_mesh(Vec3(0.1, 0.2, 0.3), Vec3(1.7, -0.9, 0.3), Vec3(-2.3, 0.6, 1e-7),
                                          Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ());
  check_rounded_outwards(Triangle(mesh, 0));
}

TEST_CASE("Shape: a bound a float holds exactly still steps one float outwards", "[shapes][shape]") {
  // The box [0, 1] x [0, 2] x [-4, 0]: the float after 1 is 1 + 2^-23, after 2 is 2 + 2^-22,
  // before -4 is -4 - 2^-21, and the floats beside 0 are plus and minus the smallest denormal.
  const Eigen::AlignedBox3f box = bounding_box(std::make_unique<Box>(Vec3(0, 0, 0), Vec3(1, 2, -4)).get());
  CHECK(box.min()[0] == -std::numeric_limits<float>::denorm_min());
  CHECK(box.min()[1] == -std::numeric_limits<float>::denorm_min());
  CHECK(box.min()[2] == -4.0f - 4.0f * FLT_EPSILON);
  CHECK(box.max()[0] == 1.0f + FLT_EPSILON);
  CHECK(box.max()[1] == 2.0f + 2.0f * FLT_EPSILON);
  CHECK(box.max()[2] == std::numeric_limits<float>::denorm_min());
}

TEST_CASE("Shape: bounds beyond float range become infinite float bounds, never NaN", "[shapes][shape]") {
  const Sphere huge(Vec3(0, 0, 0), 1e39);  // beyond FLT_MAX, about 3.4e38
  const Eigen::AlignedBox3f box = bounding_box(&huge);
  for (int i = 0; i < 3; ++i) {
    CHECK(box.min()[i] == -kInfinity);
    CHECK(box.max()[i] == kInfinity);
  }
  CHECK(box.contains(Eigen::Vector3f(FLT_MAX, -FLT_MAX, 0)));
}

TEST_CASE("Shape: exactly<T> gives the shape as a T when it is one, and null for any other type", "[shapes][shape]") {
  const TriangleMesh mesh =
      one_face_mesh(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ());
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(std::make_unique<Sphere>(Vec3(0, 0, 0), 1));
  shapes.push_back(std::make_unique<Box>(Vec3(0, 0, 0), Vec3(1, 1, 1)));
  shapes.push_back(std::make_unique<Cylinder>(Vec3(0, 0, 0), Vec3(0, 0, 1), 1));
  shapes.push_back(std::make_unique<Triangle>(mesh, 0));
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const Shape* shape = shapes[i].get();
    INFO("shape " << i);
    CHECK((exactly<Sphere>(shape) == shape) == (i == 0));
    CHECK((exactly<Box>(shape) == shape) == (i == 1));
    CHECK((exactly<Cylinder>(shape) == shape) == (i == 2));
    CHECK((exactly<Triangle>(shape) == shape) == (i == 3));
    CHECK(exactly<Shape>(shape) == nullptr);  // a shape is always of some final type, never Shape itself
  }
  CHECK(exactly<Sphere>(shapes[0].get())->radius() == 1.0);
  CHECK(exactly<Triangle>(shapes[3].get())->face() == 0u);
}

TEST_CASE("Shape: every kind treats the interval as open: a hit at exactly its min or its max is not taken",
          "[shapes][shape]") {
  // Each shape straddles the ray from the origin along -z; a triangle has only one hit, the
  // solids a near and a far one.
  const TriangleMesh mesh =
      one_face_mesh(Vec3(-1, -1, -3), Vec3(2, -1, -3), Vec3(-1, 2, -3), Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ());
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(std::make_unique<Sphere>(Vec3(0.1, 0.2, -5), 1.3));
  shapes.push_back(std::make_unique<Box>(Vec3(-1, -1, -4.3), Vec3(2, 2, -1.9)));
  shapes.push_back(std::make_unique<Cylinder>(Vec3(0.2, 0, -7), Vec3(0, 0, 3.7), 0.9));
  shapes.push_back(std::make_unique<Triangle>(mesh, 0));
  const Ray ray{Vec3::Zero(), -Vec3::UnitZ()};
  const double infinity = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    INFO("shape " << i);
    const Shape& shape = *shapes[i];
    const std::optional<Hit> near = shape.intersect(ray, Interval{});
    REQUIRE(near);
    CHECK(near->shape == &shape);
    CHECK_FALSE(shape.intersect(ray, Interval{kRayEpsilon, near->t}));
    const std::optional<Hit> just_past = shape.intersect(ray, Interval{kRayEpsilon, std::nextafter(near->t, infinity)});
    REQUIRE(just_past);
    CHECK(just_past->t == near->t);
    const std::optional<Hit> beyond = shape.intersect(ray, Interval{near->t, infinity});
    if (i == 3) {
      CHECK_FALSE(beyond);
    } else {
      REQUIRE(beyond);  // the far side
      CHECK(beyond->t > near->t);
      CHECK_FALSE(shape.intersect(ray, Interval{beyond->t, infinity}));
    }
  }
}
