#include "scene/camera.h"

namespace raycast {

// The course's camera: the image plane sits at distance 1 along the view direction -Z and
// spans [-rx, rx] x [-ry, ry], with rx = ry * W / H so pixels are square. The pixel centre
// (x + 1/2, y + 1/2) maps to (dx, dy) in [-1, 1]^2. Eigen's quaternion-vector product
// (_transformVector) is applied to the unnormalised orientation exactly as the course does.
ImageRays Camera::image_rays(int width, int height) const {
  const double rx = ry * width / height;
  return ImageRays{eye, rx * (orientation * Vec3::UnitX()), ry * (orientation * Vec3::UnitY()),
                   -(orientation * Vec3::UnitZ()), width, height};
}

Ray ImageRays::ray(int x, int y) const {
  const double dx = 2.0 * (x + 0.5) / width - 1.0;
  const double dy = 2.0 * (y + 0.5) / height - 1.0;
  return Ray{eye, (dx * right + dy * up + forward).normalized()};
}

}  // namespace raycast
