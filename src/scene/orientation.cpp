#include "scene/orientation.h"

namespace raycast {

namespace {

constexpr double kRadiansPerDegree = EIGEN_PI / 180.0;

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
  return orientation;
}

}  // namespace raycast
