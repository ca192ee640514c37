// A direction drawn uniformly on the unit sphere (a normal sample in each axis, normalised), for
// tests that aim seeded random rays.
#pragma once

#include <random>

#include "core/math.h"

namespace raycast {

inline Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Vec3 v;
  do v = Vec3(normal(rng), normal(rng), normal(rng));
  while (v.norm() < 1e-9);
  return v.normalized();
}

}  // namespace raycast
