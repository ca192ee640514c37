// The course's pinhole camera: an eye, an orientation and the half-height ry of the view.
#pragma once

#include "core/ray.h"

namespace raycast {

struct Camera {
  Vec3 eye = Vec3::Zero();              // world space
  Quat orientation = Quat::Identity();  // camera-to-world rotation, used exactly as written
  double ry = 0.2;                      // half-height of the image plane at distance 1

  // The ray from the eye through the centre of pixel (x, y) of a width x height image,
  // with y = 0 the bottom row.
  Ray primary_ray(int x, int y, int width, int height) const;
};

}  // namespace raycast
