// The course's pinhole camera: an eye, an orientation and the half-height ry of the view.
#pragma once

#include "core/ray.h"

namespace raycast {

// The camera's axes scaled for one image size: what every primary ray of a frame shares, worked
// out once per frame instead of once per pixel.
struct ImageRays {
  Vec3 eye;           // world space
  Vec3 right, up;     // world space, spanning the image plane: rx and ry long
  Vec3 forward;       // world space, the view direction
  int width, height;  // pixels

  Ray ray(int x, int y) const;  // through the centre of pixel (x, y), y = 0 the bottom row

  // The rays of pixels (x0 + k step, y), k < count (at most kRowRays): bit for bit ray(x, y)
  // each, their arithmetic made side by side, so that the compiler can do it in SIMD.
  static constexpr int kRowRays = 64;
  void row_rays(int x0, int y, int step, int count, Ray* out) const;
};

struct Camera {
  Vec3 eye = Vec3::Zero();              // world space
  Quat orientation = Quat::Identity();  // camera-to-world rotation, used exactly as written
  double ry = 0.2;                      // half-height of the image plane at distance 1

  // The ray from the eye through the centre of pixel (x, y) of a width x height image,
  // with y = 0 the bottom row.
  Ray primary_ray(int x, int y, int width, int height) const { return image_rays(width, height).ray(x, y); }
  ImageRays image_rays(int width, int height) const;

  // The OpenGL matrix that takes a world point to clip space so that it lands on the very pixel
  // whose primary ray passes through it (for lines drawn over the image, such as a tree's
  // boxes). Points nearer than near_t along the view (in units of the image plane's distance)
  // are clipped, so lines through the eye do not smear across the picture.
  Eigen::Matrix4d clip_from_world(int width, int height, double near_t, double far_t) const;
};

}  // namespace raycast
