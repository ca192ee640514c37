// What a shape looks like: the course's brdf parameters, or a light's colour.
#pragma once

#include <string>

#include "core/math.h"

namespace raycast {

struct Material {
  Vec3f kd = Vec3f(0.5f, 0.5f, 0.5f);  // diffuse reflectance (the default grey for shapes before any brdf)
  Vec3f ks = Vec3f::Zero();            // specular reflectance
  float alpha = 1.0f;                  // specular exponent
  Vec3f kt = Vec3f::Zero();            // transmission
  float ior = 1.0f;                    // index of refraction
  std::string texture;                 // texture file name, empty if none
  bool is_light = false;               // true for shapes that follow a `light` command
  Vec3f emission = Vec3f::Zero();      // light colour (only when is_light)

  // The colour the diffuse image shows: KD, or a light's colour clamped to [0, 1].
  Vec3f display_color() const { return is_light ? Vec3f(emission.cwiseMax(0.0f).cwiseMin(1.0f)) : kd; }
};

}  // namespace raycast
