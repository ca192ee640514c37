#include "viewer/camera_turn.h"

#include <algorithm>
#include <cmath>

namespace raycast {

// orientation maps camera axes to world axes. A rotation applied on the left acts in world
// space (yaw about world z); one on the right acts in camera space before the orientation
// (pitch about the camera's x, its right).
Quat turned_orientation(const Quat& orientation, double yaw_radians, double pitch_radians) {
  const Quat yaw(Eigen::AngleAxisd(yaw_radians, Vec3::UnitZ()));
  const Quat pitch(Eigen::AngleAxisd(pitch_radians, Vec3::UnitX()));
  return yaw * orientation * pitch;
}

double turn_per_pixel(double ry, int window_height) { return 2 * std::atan(ry) / std::max(1, window_height); }

// The world rotation R = yaw * pitch-about-the-camera's-right, applied on the left of the
// orientation, is turned_orientation's yaw * q * pitch (exactly so for a unit q); applying R to the eye's offset from
// centre too keeps centre's camera-space coordinates, hence its pixel and distance. The right
// axis is normalised because course orientations are slightly non-unit.
Camera orbited_camera(const Camera& camera, const Vec3& centre, double yaw_radians, double pitch_radians) {
  const Vec3 right = (camera.orientation * Vec3::UnitX()).normalized();
  const Quat rotation =
      Quat(Eigen::AngleAxisd(yaw_radians, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(pitch_radians, right));
  Camera orbited = camera;
  orbited.orientation = rotation * camera.orientation;
  orbited.eye = centre + rotation * (camera.eye - centre);
  return orbited;
}

}  // namespace raycast
