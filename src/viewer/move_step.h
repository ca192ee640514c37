// The first step of w a s d e c, from the scene's size: a fixed step is a crawl in a city and
// a leap in a molecule.
#pragma once

#include "scene/scene.h"

namespace raycast {

constexpr double kMoveStepShare = 0.01;    // the first step: this share of the scene's bounding box's diagonal
constexpr double kFallbackMoveStep = 0.1;  // ... for a scene without extent (no shapes, or one point)

// A hundredth of the diagonal of the box around every shape of scene, within + and -'s bounds
// (kMinMoveStep, kMaxMoveStep); kFallbackMoveStep for a scene without extent.
double scene_move_step(const Scene& scene);

}  // namespace raycast
