#include "scene/camera.h"

#include <algorithm>
#include <cmath>
#include <cstring>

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

namespace {

// Four doubles side by side: row_rays makes a row's rays four at a time in them, the whole way,
// so that no vector is ever read back from narrower stores (a store-forwarding stall each).
typedef double RayLanes __attribute__((vector_size(4 * sizeof(double))));
constexpr int kRayLanes = 4;

}  // namespace

// Built for each SIMD level, as the accelerators' loops are. ray()'s operations in its order:
// dx right + dy up + forward, then Eigen's normalized(), which divides each component by the
// square root of the squared norm, summed as (x^2 + y^2) + z^2. A last group of fewer than four
// rays is made whole and stored in part.
RAYCAST_SIMD_CLONES void ImageRays::row_rays(int x0, int y, int step, int count, Ray* out) const {
  const double dy = 2.0 * (y + 0.5) / height - 1.0;
  for (int k0 = 0; k0 < count; k0 += kRayLanes) {
    RayLanes x;
    for (int lane = 0; lane < kRayLanes; ++lane) x[lane] = x0 + (k0 + lane) * step;
    const RayLanes dx = 2.0 * (x + 0.5) / width - 1.0;
    RayLanes d[3];
    for (int axis = 0; axis < 3; ++axis) d[axis] = dx * right[axis] + dy * up[axis] + forward[axis];
    const RayLanes squared = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    // The roots in a plain array, which GCC takes in one vector square root (a vector type's
    // lanes, or a root behind a condition, it takes one at a time); then Eigen's rule: a zero
    // (or NaN) vector is left as it is.
    double squares[kRayLanes], roots[kRayLanes];
    std::memcpy(squares, &squared, sizeof squares);
    for (int lane = 0; lane < kRayLanes; ++lane) roots[lane] = std::sqrt(squares[lane]);
    RayLanes norm;
    std::memcpy(&norm, roots, sizeof norm);
    norm = squared > 0 ? norm : 1.0;
    for (int axis = 0; axis < 3; ++axis) d[axis] /= norm;
    const int lanes = std::min(kRayLanes, count - k0);
    for (int lane = 0; lane < lanes; ++lane) out[k0 + lane] = Ray{eye, Vec3(d[0][lane], d[1][lane], d[2][lane])};
  }
}

Ray ImageRays::ray(int x, int y) const {
  const double dx = 2.0 * (x + 0.5) / width - 1.0;
  const double dy = 2.0 * (y + 0.5) / height - 1.0;
  return Ray{eye, (dx * right + dy * up + forward).normalized()};
}

}  // namespace raycast
