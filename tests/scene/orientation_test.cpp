#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "scene/orientation.h"
#include "scene/scene_file.h"

namespace {

using raycast::LineReader;
using raycast::Quat;
using raycast::Vec3;

constexpr double kDegree = EIGEN_PI / 180.0;

// The orientation spec as it would follow the numbers of line 7 of orient.scn.
Quat orientation_of(const std::string& spec, std::vector<std::string>& warnings) {
  raycast::GroupedWarnings grouped(warnings);
  LineReader reader("orient.scn", 7, raycast::split_tokens("camera " + spec), grouped);
  return raycast::parse_orientation(reader);
}

Quat orientation_of(const std::string& spec) {
  std::vector<std::string> warnings;
  return orientation_of(spec, warnings);
}

void require_same_coefficients(const Quat& actual, const Quat& expected) {
  CAPTURE(actual.coeffs().transpose(), expected.coeffs().transpose());
  for (int i = 0; i < 4; ++i) REQUIRE(actual.coeffs()[i] == Approx(expected.coeffs()[i]).margin(1e-15));
}

}  // namespace

TEST_CASE("Orientation: no items is the identity", "[scene][orientation]") {
  require_same_coefficients(orientation_of(""), Quat::Identity());
}

TEST_CASE("Orientation: x, y and z turn by degrees about their axis", "[scene][orientation]") {
  // z 90 turns X onto Y; x 90 turns Y onto Z; y 90 turns Z onto X (right-hand rule).
  REQUIRE((orientation_of("z 90") * Vec3::UnitX() - Vec3::UnitY()).norm() < 1e-15);
  REQUIRE((orientation_of("x 90") * Vec3::UnitY() - Vec3::UnitZ()).norm() < 1e-15);
  REQUIRE((orientation_of("y 90") * Vec3::UnitZ() - Vec3::UnitX()).norm() < 1e-15);
  // A half angle of 15 degrees: (w, x, y, z) = (cos 15, 0, 0, sin 15).
  const Quat z30 = orientation_of("z 30");
  REQUIRE(z30.w() == Approx(std::cos(15 * kDegree)));
  REQUIRE(z30.z() == Approx(std::sin(15 * kDegree)));
  REQUIRE(z30.x() == 0);
  REQUIRE(z30.y() == 0);
}

TEST_CASE("Orientation: items compose left to right, q = q * item", "[scene][orientation]") {
  // x 90 = (c, c, 0, 0) and y 90 = (c, 0, c, 0) with c = sqrt(1/2). Their product is
  // w = c*c - (c,0,0).(0,c,0) = 1/2 and v = c*(0,c,0) + c*(c,0,0) + (c,0,0) x (0,c,0)
  // = (1/2, 1/2, 1/2): all four coefficients 1/2.
  require_same_coefficients(orientation_of("x 90 y 90"), Quat(0.5, 0.5, 0.5, 0.5));
  // The other order flips the cross product's sign: v = (1/2, 1/2, -1/2).
  require_same_coefficients(orientation_of("y 90 x 90"), Quat(0.5, 0.5, 0.5, -0.5));
}

TEST_CASE("Orientation: a mixed spec equals Eigen's own product of its items", "[scene][orientation]") {
  const Quat expected = Quat(Eigen::AngleAxisd(90 * kDegree, Vec3::UnitX())) *
                        Quat(Eigen::AngleAxisd(30 * kDegree, Vec3::UnitY())) * Quat(0.7071, 0.7071, 0, 0) *
                        Quat(Eigen::AngleAxisd(45 * kDegree, Vec3(1, 1, 0).normalized()));
  require_same_coefficients(orientation_of("x 90 y 30 q 0.7071 0.7071 0 0 a 45 1 1 0"), expected);
}

TEST_CASE("Orientation: q takes w x y z in Eigen's constructor order and is not normalised", "[scene][orientation]") {
  require_same_coefficients(orientation_of("q 0.9 0.1 0.2 0.3"), Quat(0.9, 0.1, 0.2, 0.3));
  // Course files carry norms like 0.9996; it must survive, also through a product with a
  // unit item (a unit factor keeps the norm, so 0.9996 * 1).
  REQUIRE(orientation_of("q 0.9996 0 0 0").norm() == Approx(0.9996).epsilon(1e-12));
  REQUIRE(orientation_of("q 0.9996 0 0 0 x 37").norm() == Approx(0.9996).epsilon(1e-12));
  // Two non-unit factors multiply their norms: 0.5 * 0.5 = 0.25 (normalising would give 1).
  require_same_coefficients(orientation_of("q 0.5 0 0 0 q 0.5 0 0 0"), Quat(0.25, 0, 0, 0));
}

TEST_CASE("Orientation: a turns about its axis after normalising it", "[scene][orientation]") {
  // The axis (0, 0, 2) is the z axis, so a 90 0 0 2 is z 90.
  require_same_coefficients(orientation_of("a 90 0 0 2"), orientation_of("z 90"));
}

TEST_CASE("Orientation: an angle with trailing characters reads as its number, with a warning",
          "[scene][orientation]") {
  std::vector<std::string> warnings;
  require_same_coefficients(orientation_of("x 90deg", warnings), orientation_of("x 90"));
  REQUIRE(warnings.size() == 1);
  REQUIRE_THAT(warnings[0], Catch::StartsWith("orient.scn:7: ") && Catch::Contains("'90deg'"));
}

TEST_CASE("Orientation: malformed specs are errors at the line", "[scene][orientation]") {
  REQUIRE_THROWS_WITH(orientation_of("x 90 w 10"),
                      "orient.scn:7: camera: expected an orientation item (x, y, z, q or a), found 'w'");
  REQUIRE_THROWS_WITH(orientation_of("x"),
                      "orient.scn:7: camera: expected an angle in degrees after 'x' (a number), "
                      "found end of line");
  REQUIRE_THROWS_WITH(orientation_of("q 1 0 0"), Catch::StartsWith("orient.scn:7: camera: expected z after 'q'"));
  REQUIRE_THROWS_WITH(orientation_of("y abc"), Catch::StartsWith("orient.scn:7: ") && Catch::Contains("'abc'"));
  REQUIRE_THROWS_WITH(orientation_of("a 30 0 0 0"),
                      Catch::StartsWith("orient.scn:7: ") && Catch::Contains("non-zero axis"));
  REQUIRE_THROWS_AS(orientation_of("z nan"), raycast::SceneError);
  // A number where a letter belongs is not a letter either.
  REQUIRE_THROWS_AS(orientation_of("x 90 45"), raycast::SceneError);
}

TEST_CASE("Orientation: a quaternion whose norm squared is zero, tiny or huge is an error at the line",
          "[scene][orientation]") {
  // Norms squared by hand: 0; (1e-200)^2 = 1e-400, which underflows to 0; (1e-76)^2 = 1e-152 and
  // (1e100)^2 = 1e200, outside [1e-150, 1e150]; and two factors of 1e-50 whose product has
  // w = 1e-100, so 1e-200, though each factor alone is fine.
  for (const std::string spec : {"q 0 0 0 0", "q 1e-200 0 0 0", "q 1e-76 0 0 0", "q 0 0 0 1e-76", "q 1e100 0 0 0",
                                 "q 0 1e80 0 0", "q 1e-50 0 0 0 q 1e-50 0 0 0", "x 30 q 0 0 0 0 y 10"}) {
    CAPTURE(spec);
    REQUIRE_THROWS_WITH(orientation_of(spec), Catch::StartsWith("orient.scn:7: camera: expected an orientation whose "
                                                                "quaternion has a norm squared from 1e-150 to 1e150"));
  }
  REQUIRE_THROWS_WITH(orientation_of("q 0 0 0 0"), Catch::EndsWith("found q = (0, 0, 0, 0) of norm squared 0"));
  REQUIRE_THROWS_WITH(orientation_of("q 1e100 0 0 0"),
                      Catch::EndsWith("found q = (1e+100, 0, 0, 0) of norm squared 1e+200"));
  // Just inside the bounds, and the course's slightly short quaternions, still read as written.
  require_same_coefficients(orientation_of("q 1e-74 0 0 0"), Quat(1e-74, 0, 0, 0));
  REQUIRE(orientation_of("q 1e74 0 0 0").w() == 1e74);
  REQUIRE(orientation_of("q 0 0 0 0.9996").z() == 0.9996);
}
