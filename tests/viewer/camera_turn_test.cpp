// Turning the view with the mouse, checked on the `x 90` camera (forward +y, right +x, up +z),
// and the window's left drag, whose rate follows the window's size.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "session_support.h"
#include "test_values.h"
#include "viewer/camera_turn.h"

using namespace raycast;
using namespace raycast::session_support;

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

TEST_CASE("Camera turn: a drag across the window's height turns by the vertical field of view", "[viewer][camera]") {
  // ry = 1: the image plane's half-height equals its distance, a field of view of 90 degrees.
  CHECK(turn_per_pixel(1.0, 100) * 100 == Approx(kPi / 2));
  CHECK(turn_per_pixel(1.0, 200) == Approx(turn_per_pixel(1.0, 100) / 2));  // the same drag, twice the pixels
  CHECK(turn_per_pixel(0.5, 48) * 48 == Approx(2 * std::atan(0.5)));
  CHECK(std::isfinite(turn_per_pixel(0.5, 0)));  // a window of no height yet
}

TEST_CASE(
    "Camera turn: the window's left drag from its top to its bottom looks down by the field of view, "
    "at any window size",
    "[viewer][camera][session]") {
  for (const int scale : {1, 4}) {
    INFO("window " << 64 * scale << "x" << 48 * scale);
    SmallViewer session("drag_" + std::to_string(scale));  // camera 0 0 10 0.5: looking along -z
    Viewer& v = session.v;
    v.resize(64 * scale, 48 * scale);
    tick_until_idle(v, session.now);
    const Vec3 before = forward_of(v.state().camera.orientation).normalized();
    v.button(MouseButton::kLeft, true, 32 * scale, 0);
    v.motion(32 * scale, 48 * scale);
    v.button(MouseButton::kLeft, false, 32 * scale, 48 * scale);
    const Vec3 after = forward_of(v.state().camera.orientation).normalized();
    CHECK(std::acos(std::clamp(before.dot(after), -1.0, 1.0)) == Approx(2 * std::atan(0.5)));
    CHECK(after.y() < 0);  // down: the camera's up is +y
    // Across the width: the horizontal angle the same pixels make, 64 / 48 of it.
    v.button(MouseButton::kLeft, true, 0, 24 * scale);
    const Quat start = v.state().camera.orientation;
    v.motion(64 * scale, 24 * scale);
    const Quat turned = v.state().camera.orientation;
    CHECK(start.angularDistance(turned) == Approx(64.0 / 48.0 * 2 * std::atan(0.5)));
    v.button(MouseButton::kLeft, false, 64 * scale, 24 * scale);
    tick_until_idle(v, session.now);
  }
}
