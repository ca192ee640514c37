// Turning the view with the mouse, checked on the `x 90` camera (forward +y, right +x, up +z).
#include <catch2/catch.hpp>

#include <cmath>

#include "test_values.h"
#include "viewer/camera_turn.h"

using namespace raycast;

namespace {

const Quat kLookAlongY(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));

Vec3 forward_of(const Quat& q) { return -(q * Vec3::UnitZ()); }
Vec3 up_of(const Quat& q) { return q * Vec3::UnitY(); }

void require_vector(const Vec3& actual, const Vec3& expected) {
  INFO("actual " << actual.transpose() << ", expected " << expected.transpose());
  REQUIRE((actual - expected).norm() < 1e-12);
}

}  // namespace

TEST_CASE("Camera turn: a positive yaw turns the view left about world z", "[viewer][camera]") {
  // A quarter turn counter-clockwise seen from above takes +y to -x; z stays up.
  const Quat q = turned_orientation(kLookAlongY, kPi / 2, 0);
  require_vector(forward_of(q), Vec3(-1, 0, 0));
  require_vector(up_of(q), Vec3(0, 0, 1));
}

TEST_CASE("Camera turn: a positive pitch tilts the view up about the camera's right", "[viewer][camera]") {
  // 30 degrees up from +y: forward (0, cos 30, sin 30), up (0, -sin 30, cos 30); right stays +x.
  const Quat q = turned_orientation(kLookAlongY, 0, kPi / 6);
  require_vector(forward_of(q), Vec3(0, std::sqrt(3.0) / 2, 0.5));
  require_vector(up_of(q), Vec3(0, -0.5, std::sqrt(3.0) / 2));
  require_vector(q * Vec3::UnitX(), Vec3(1, 0, 0));
}

TEST_CASE("Camera turn: yaw after pitch keeps the right axis horizontal", "[viewer][camera]") {
  // Pitch first, then yaw about world z: the camera's right (q x) must have no z part.
  const Quat q = turned_orientation(turned_orientation(kLookAlongY, 0, 0.4), 0.7, 0);
  REQUIRE(std::abs((q * Vec3::UnitX()).z()) < 1e-12);
}

TEST_CASE("Camera turn: an unnormalised orientation keeps its norm", "[viewer][camera]") {
  const Quat course(0.7, 0.7, 0.1, 0.0);  // norm 0.99499, as non-unit as course files get and more
  REQUIRE(std::abs(turned_orientation(course, 0.3, -0.2).norm() - course.norm()) < 1e-12);
}

namespace {

// Where the point p lies in the camera's own axes: right, up and forward components of p - eye.
Vec3 in_camera_axes(const Camera& camera, const Vec3& p) {
  const Quat& q = camera.orientation;
  const Vec3 d = p - camera.eye;
  return Vec3(d.dot(q * Vec3::UnitX()), d.dot(q * Vec3::UnitY()), d.dot(-(q * Vec3::UnitZ())));
}

}  // namespace

TEST_CASE("Camera orbit: the centre keeps its distance and its place in the camera's view", "[viewer][camera]") {
  Camera camera;
  camera.eye = Vec3(0.5, -8, 2);
  camera.orientation = turned_orientation(kLookAlongY, 0.1, -0.2);
  const Vec3 centre(1, 2, 0.5);  // not on the axis of the view: off-centre in the picture
  const Vec3 before = in_camera_axes(camera, centre);
  for (const auto& [yaw, pitch] : {std::pair{0.3, 0.0}, {0.0, -0.4}, {-1.2, 0.7}, {2.5, 1.1}}) {
    const Camera orbited = orbited_camera(camera, centre, yaw, pitch);
    INFO("yaw " << yaw << ", pitch " << pitch);
    REQUIRE(std::abs((orbited.eye - centre).norm() - (camera.eye - centre).norm()) < 1e-12);
    require_vector(in_camera_axes(orbited, centre), before);
    REQUIRE((orbited.eye - camera.eye).norm() > 1e-3);  // it did move
  }
}

TEST_CASE("Camera orbit: a quarter yaw about a centre ahead swings the eye round it in the ground plane",
          "[viewer][camera]") {
  // The eye 5 units behind the centre along -y, looking +y. A positive yaw (as for a drag to
  // the left) turns everything a quarter turn counter-clockwise seen from above: the eye goes
  // from -y of the centre to +x of it, and then looks along -x, at the centre.
  Camera camera;
  camera.eye = Vec3(0, -5, 0);
  camera.orientation = kLookAlongY;
  const Camera orbited = orbited_camera(camera, Vec3::Zero(), kPi / 2, 0);
  require_vector(orbited.eye, Vec3(5, 0, 0));
  require_vector(forward_of(orbited.orientation), Vec3(-1, 0, 0));
  require_vector(up_of(orbited.orientation), Vec3(0, 0, 1));
}

TEST_CASE("Camera orbit: a positive pitch takes the eye below the centre, looking up at it", "[viewer][camera]") {
  Camera camera;
  camera.eye = Vec3(0, -5, 0);
  camera.orientation = kLookAlongY;
  const Camera orbited = orbited_camera(camera, Vec3::Zero(), kPi / 6, 0);
  const Camera tilted = orbited_camera(camera, Vec3::Zero(), 0, kPi / 6);
  require_vector(tilted.eye, Vec3(0, -5 * std::sqrt(3.0) / 2, -2.5));
  require_vector(forward_of(tilted.orientation), Vec3(0, std::sqrt(3.0) / 2, 0.5));
  REQUIRE(orbited.eye.z() == Approx(0).margin(1e-12));  // yaw alone keeps the height
}
