// A ray and the parameter interval a query searches.
#pragma once

#include <limits>

#include "core/math.h"

namespace raycast {

struct Ray {
  Vec3 origin;     // world space
  Vec3 direction;  // world space, unit length

  Vec3 at(double t) const { return origin + t * direction; }
  // 1 / direction per axis (+-inf for a zero component), as every slab test takes it.
  Vec3 inverse_direction() const { return Vec3(1.0 / direction.x(), 1.0 / direction.y(), 1.0 / direction.z()); }
};

// The open interval (min, max) of ray parameters a query accepts. A closest-hit search
// shrinks max to each hit it finds, so later candidates must be strictly nearer.
struct Interval {
  double min = kRayEpsilon;
  double max = std::numeric_limits<double>::infinity();

  bool contains(double t) const { return t > min && t < max; }
};

}  // namespace raycast
