#include "viewer/move_step.h"

#include <algorithm>
#include <cmath>

#include "viewer/key_table.h"

namespace raycast {

double scene_move_step(const Scene& scene) {
  Box3 bounds;
  for (const auto& shape : scene.shapes) bounds.extend(shape->bounds());
  if (bounds.isEmpty()) return kFallbackMoveStep;
  const double diagonal = bounds.diagonal().norm();
  if (!std::isfinite(diagonal) || diagonal <= 0) return kFallbackMoveStep;
  return std::clamp(kMoveStepShare * diagonal, kMinMoveStep, kMaxMoveStep);
}

}  // namespace raycast
