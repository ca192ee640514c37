#include "render/orbit.h"

#include <cmath>

namespace raycast {

Vec3 scene_centre(const Scene& scene) {
  Box3 bounds;
  for (const auto& shape : scene.shapes) bounds.extend(shape->bounds());
  return bounds.isEmpty() ? Vec3(Vec3::Zero()) : Vec3(bounds.center());
}

Camera orbit_camera(const Camera& start_camera, const Vec3& centre, int frame, int frames) {
  const Vec3 offset = start_camera.eye - centre;
  const double radius = std::max(std::hypot(offset.x(), offset.y()), 1e-3);
  const double start = std::atan2(offset.y(), offset.x());
  const double angle = start + 2 * M_PI * frame / std::max(1, frames);

  Camera camera = start_camera;
  camera.eye = centre + Vec3(radius * std::cos(angle), radius * std::sin(angle), offset.z());
  // The camera looks down its own -z with y up (the course's convention), so its axes in the
  // world are right, up and backward: the columns of its orientation.
  const Vec3 forward = (centre - camera.eye).normalized();
  Vec3 right = forward.cross(Vec3::UnitZ());
  right = right.norm() > 1e-9 ? right.normalized() : Vec3::UnitX();  // looking straight down or up
  const Vec3 up = right.cross(forward);
  Eigen::Matrix3d axes;
  axes.col(0) = right;
  axes.col(1) = up;
  axes.col(2) = -forward;
  camera.orientation = Quat(axes);
  return camera;
}

}  // namespace raycast
