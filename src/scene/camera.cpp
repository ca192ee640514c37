#include "scene/camera.h"

#include <cmath>

#include "core/simd_clones.h"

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

// Built for each SIMD level, as the accelerators' loops are: the divisions and square roots of a
// row then run eight at a time where the CPU can.
RAYCAST_SIMD_CLONES void ImageRays::row_rays(int x0, int y, int step, int count, Ray* out) const {
  // ray()'s operations in its order: dx right + dy up + forward, then Eigen's normalized(), which
  // divides each component by the square root of the squared norm, summed as (x^2 + y^2) + z^2.
  const double dy = 2.0 * (y + 0.5) / height - 1.0;
  double d[3][kRowRays], norm[kRowRays];
  for (int k = 0; k < count; ++k) {
    const double dx = 2.0 * (x0 + k * step + 0.5) / width - 1.0;
    for (int axis = 0; axis < 3; ++axis) d[axis][k] = dx * right[axis] + dy * up[axis] + forward[axis];
  }
  for (int k = 0; k < count; ++k) norm[k] = d[0][k] * d[0][k] + d[1][k] * d[1][k] + d[2][k] * d[2][k];
  for (int k = 0; k < count; ++k) {
    const bool positive = norm[k] > 0;
    norm[k] = positive ? std::sqrt(norm[k]) : 1.0;  // Eigen leaves a zero vector as it is
  }
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < count; ++k) d[axis][k] = d[axis][k] / norm[k];
  for (int k = 0; k < count; ++k) out[k] = Ray{eye, Vec3(d[0][k], d[1][k], d[2][k])};
}

Ray ImageRays::ray(int x, int y) const {
  const double dx = 2.0 * (x + 0.5) / width - 1.0;
  const double dy = 2.0 * (y + 0.5) / height - 1.0;
  return Ray{eye, (dx * right + dy * up + forward).normalized()};
}

}  // namespace raycast
