// What an intersection reports.
#pragma once

#include "core/math.h"

namespace raycast {

class Shape;

struct Hit {
  double t = 0;                  // ray parameter of the hit (distance, as directions are unit)
  Vec3 point = Vec3::Zero();     // world space
  Vec3 normal = Vec3::Zero();    // world space, unit; outward for solids, interpolated for triangles
  const Shape* shape = nullptr;  // the shape that was hit
};

}  // namespace raycast
