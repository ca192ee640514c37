#include "scene/orientation.h"

#include <cstdio>

namespace raycast {

namespace {

constexpr double kRadiansPerDegree = EIGEN_PI / 180.0;

// Eigen turns a vector by q as v + 2w(u×v) + 2u×(u×v) (u the vector part), which is a rotation
// only for a unit q; course files are used as written all the same. Its terms grow with |q|^2,
// and normalising a ray's direction squares them again, so past |q|^2 of about 1e154 every ray
// overflows and the picture goes black. Towards zero the formula tends to v itself: a tiny q
// turns nothing whatever its direction, and q 0 0 0 0 has none. A mesh's rotation matrix is built
// from the same products. Norms squared outside these bounds, far from any quaternion a person
// writes, are errors rather than a quietly wrong view.
constexpr double kSmallestNormSquared = 1e-150;
constexpr double kLargestNormSquared = 1e150;

std::string short_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// One `x/y/z/q/a` item, its letter already read.
Quat read_item(LineReader& reader, const std::string& letter) {
  const std::string after = " after '" + letter + "'";
  if (letter == "x" || letter == "y" || letter == "z") {
    const double angle = reader.next_number("an angle in degrees" + after);
    const Vec3 axis = letter == "x" ? Vec3::UnitX() : letter == "y" ? Vec3::UnitY() : Vec3::UnitZ();
    return Quat(Eigen::AngleAxisd(angle * kRadiansPerDegree, axis));
  }
  if (letter == "q") {
    const double w = reader.next_number("w" + after);
    const double x = reader.next_number("x" + after);
    const double y = reader.next_number("y" + after);
    const double z = reader.next_number("z" + after);
    return Quat(w, x, y, z);
  }
  if (letter == "a") {
    const double angle = reader.next_number("an angle in degrees" + after);
    const Vec3 axis = reader.next_vec3("axis" + after);
    // A zero axis has no direction; Eigen would quietly keep it and build a non-rotation.
    // The stable norm neither underflows for 1e-200 nor overflows for 1e200.
    if (!(axis.stableNorm() > 0)) {
      reader.fail("expected a non-zero axis" + after + ", found a zero-length one");
    }
    return Quat(Eigen::AngleAxisd(angle * kRadiansPerDegree, axis.stableNormalized()));
  }
  reader.fail("expected an orientation item (x, y, z, q or a), found " + quoted(letter));
}

}  // namespace

Quat parse_orientation(LineReader& reader) {
  Quat orientation = Quat::Identity();
  while (!reader.at_end()) {
    const std::string letter = reader.next_word();
    orientation = orientation * read_item(reader, letter);
  }
  // Past the bounds the product may be zero, infinite or NaN; the test is written so that NaN fails.
  const double norm_squared = orientation.squaredNorm();
  if (!(norm_squared >= kSmallestNormSquared && norm_squared <= kLargestNormSquared)) {
    reader.fail(
        "expected an orientation whose quaternion has a norm squared from 1e-150 to 1e150 (beyond them the "
        "quaternion turns nothing or its rays overflow, and the picture is not the one meant), found q = (" +
        short_number(orientation.w()) + ", " + short_number(orientation.x()) + ", " + short_number(orientation.y()) +
        ", " + short_number(orientation.z()) + ") of norm squared " + short_number(norm_squared));
  }
  return orientation;
}

}  // namespace raycast
