#include "viewer/camera_turn.h"

namespace raycast {

// orientation maps camera axes to world axes. A rotation applied on the left acts in world
// space (yaw about world z); one on the right acts in camera space before the orientation
// (pitch about the camera's x, its right).
Quat turned_orientation(const Quat& orientation, double yaw_radians, double pitch_radians) {
  const Quat yaw(Eigen::AngleAxisd(yaw_radians, Vec3::UnitZ()));
  const Quat pitch(Eigen::AngleAxisd(pitch_radians, Vec3::UnitX()));
  return yaw * orientation * pitch;
}

}  // namespace raycast
