#include "scene/camera.h"

namespace raycast {

// The course's camera: the image plane sits at distance 1 along the view direction -Z and
// spans [-rx, rx] x [-ry, ry], with rx = ry * W / H so pixels are square. The pixel centre
// (x + 1/2, y + 1/2) maps to (dx, dy) in [-1, 1]^2. Eigen's quaternion-vector product
// (_transformVector) is applied to the unnormalised orientation exactly as the course does.
ImageRays Camera::image_rays(int width, int height) const {
  const double rx = ry * width / height;
  return ImageRays{eye,
                   rx * (orientation * Vec3::UnitX()),
                   ry * (orientation * Vec3::UnitY()),
                   -(orientation * Vec3::UnitZ()),
                   width,
                   height};
}

// A pixel's ray runs along dx right + dy up + forward (image_rays), so a world point p with
// a = [right up forward]^-1 (p - eye) lies on the ray of (dx, dy) = (a.x / a.z, a.y / a.z): the
// matrix below puts a.x, a.y in clip x, y and a.z in clip w, which GL divides by, and maps a.z
// in [near, far] to depth -1..1 as a perspective projection does.
Eigen::Matrix4d Camera::clip_from_world(int width, int height, double near_t, double far_t) const {
  const ImageRays rays = image_rays(width, height);
  Eigen::Matrix3d axes;
  axes << rays.right, rays.up, rays.forward;
  const Eigen::Matrix3d to_camera = axes.inverse();
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.topLeftCorner<3, 3>() = to_camera;
  view.topRightCorner<3, 1>() = -to_camera * eye;
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = 1;
  projection(1, 1) = 1;
  projection(2, 2) = (far_t + near_t) / (far_t - near_t);
  projection(2, 3) = -2 * far_t * near_t / (far_t - near_t);
  projection(3, 2) = 1;
  return projection * view;
}

Ray ImageRays::ray(int x, int y) const {
  const double dx = 2.0 * (x + 0.5) / width - 1.0;
  const double dy = 2.0 * (y + 0.5) / height - 1.0;
  return Ray{eye, (dx * right + dy * up + forward).normalized()};
}

}  // namespace raycast
