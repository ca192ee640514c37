#include "viewer/inspection_drawing.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "viewer/box_lines.h"
#include "viewer/key_table.h"

namespace raycast {
namespace {

// The best hit when the walk had come as far as step last (an index into its steps): the
// shape and t of the last step up to it that became the best. None before the first.
struct BestSoFar {
  std::size_t shape = 0;
  double t = 0;
};
std::optional<BestSoFar> best_so_far(const PixelInspection& inspection, std::size_t last) {
  const std::vector<WalkStep>& steps = inspection.walk.steps;
  for (std::size_t i = std::min(last + 1, steps.size()); i-- > 0;)
    if (!steps[i].is_box && steps[i].outcome == WalkOutcome::kHit) return BestSoFar{steps[i].shape, steps[i].t};
  return std::nullopt;
}

void add_segment(LineSet& lines, const Vec3& from, const Vec3& to) {
  for (const Vec3* end : {&from, &to})
    for (int c = 0; c < 3; ++c) lines.world_xyz.push_back(float((*end)[c]));
}

void add_box(LineSet& lines, const Box3& box) {
  const LineSet edges = box_lines({box});
  lines.world_xyz.insert(lines.world_xyz.end(), edges.world_xyz.begin(), edges.world_xyz.end());
}

// The box a step draws: a box step's own, a shape step's shape's bounds.
std::optional<Box3> step_box(const Scene& scene, const WalkStep& step) {
  if (step.is_box) return step.box;
  if (step.shape >= scene.shapes.size()) return std::nullopt;
  return scene.shapes[step.shape]->bounds();
}

InspectionLines set_of(const WalkStep& step) {
  switch (step.outcome) {
    case WalkOutcome::kOpened: return InspectionLines::kOpenedBoxes;
    case WalkOutcome::kSkipped: return InspectionLines::kSkippedBoxes;
    case WalkOutcome::kMissed: return InspectionLines::kMissedBoxes;
    case WalkOutcome::kHit: return InspectionLines::kBestShapes;
    case WalkOutcome::kFarther: return InspectionLines::kFartherShapes;
    case WalkOutcome::kMiss: break;
  }
  return InspectionLines::kMissedShapes;
}

// The length the marks are sized by: the scene's diagonal, or for a scene without a finite
// extent the hit's distance, so that the cross is still seen.
double mark_scale(const Box3& scene_box, double t) {
  const double diagonal = scene_box.isEmpty() ? 0 : scene_box.diagonal().norm();
  if (std::isfinite(diagonal) && diagonal > 0) return diagonal;
  return std::isfinite(t) && t > 0 ? t : 1;
}

// How far the ray is drawn without a hit: to the scene box's farthest corner from the eye.
double reach(const Box3& scene_box, const Vec3& origin) {
  if (scene_box.isEmpty()) return 1;
  const Vec3 far = (scene_box.min() - origin).cwiseAbs().cwiseMax((scene_box.max() - origin).cwiseAbs());
  const double length = far.norm();
  return std::isfinite(length) && length > 0 ? length : 1;
}

// The cross at the best hit so far and its normal (from the shape itself, as the walk keeps
// only the final hit's).
void add_hit_mark(LineSet& lines, const Scene& scene, const PixelInspection& inspection, const BestSoFar& best,
                  const Box3& scene_box) {
  const Vec3 point = inspection.ray.at(best.t);
  const double scale = mark_scale(scene_box, best.t);
  const double half = 0.5 * kHitMarkShare * scale;
  for (int axis = 0; axis < 3; ++axis)
    add_segment(lines, point - half * Vec3::Unit(axis), point + half * Vec3::Unit(axis));
  std::optional<Vec3> normal;
  if (inspection.hit && inspection.hit->shape_index == best.shape) {
    normal = inspection.hit->hit.normal;
  } else if (best.shape < scene.shapes.size()) {
    if (const std::optional<Hit> hit = scene.shapes[best.shape]->intersect(inspection.ray, Interval{}))
      normal = hit->normal;
  }
  if (normal && normal->allFinite()) add_segment(lines, point, point + kNormalShare * scale * *normal);
}

std::string step_count_text(std::size_t position, std::size_t count) {
  return "step " + std::to_string(position + 1) + " of " + std::to_string(count);
}

}  // namespace

const std::array<std::array<float, 3>, kInspectionLineSets>& inspection_colours() {
  static const std::array<std::array<float, 3>, kInspectionLineSets> colours = {{
      {0.2f, 0.85f, 0.2f},  // opened boxes: green
      {1.0f, 0.6f, 0.1f},   // skipped boxes: orange
      {0.9f, 0.2f, 0.2f},   // missed boxes: red
      {0.6f, 0.6f, 0.6f},   // missed shapes: grey
      {0.9f, 0.3f, 0.9f},   // farther shapes: magenta
      {0.2f, 0.9f, 1.0f},   // best shapes: cyan
      {1.0f, 1.0f, 1.0f},   // the ray: white
      {1.0f, 1.0f, 0.2f},   // the hit's cross and normal: yellow
      {1.0f, 1.0f, 1.0f},   // the current step: white, over its outcome's colour
  }};
  return colours;
}

std::vector<LineSet> inspection_lines(const Scene& scene, const PixelInspection& inspection,
                                      const std::vector<std::size_t>& shown, std::size_t position,
                                      const Box3& scene_box) {
  std::vector<LineSet> sets(kInspectionLineSets);
  for (std::size_t i = 0; i < kInspectionLineSets; ++i) sets[i].colour = inspection_colours()[i];
  const auto set = [&](InspectionLines which) -> LineSet& { return sets[std::size_t(which)]; };
  const std::vector<WalkStep>& steps = inspection.walk.steps;
  std::optional<BestSoFar> best;
  if (!inspection.walk.steps_known) {
    if (inspection.hit) best = BestSoFar{inspection.hit->shape_index, inspection.hit->hit.t};
  } else if (!shown.empty()) {
    const std::size_t last = std::min(position, shown.size() - 1);
    for (std::size_t i = 0; i <= last; ++i) {
      if (shown[i] >= steps.size()) continue;
      const WalkStep& step = steps[shown[i]];
      if (const std::optional<Box3> box = step_box(scene, step)) {
        add_box(set(set_of(step)), *box);
        if (i == last) add_box(set(InspectionLines::kCurrentStep), *box);
      }
    }
    best = best_so_far(inspection, shown[last]);
  }
  const Ray& ray = inspection.ray;
  add_segment(set(InspectionLines::kRay), ray.origin, ray.at(best ? best->t : reach(scene_box, ray.origin)));
  if (best) add_hit_mark(set(InspectionLines::kHitMark), scene, inspection, *best, scene_box);
  return sets;
}

std::vector<std::string> inspection_overlay_lines(const Scene& scene, const PixelInspection& inspection,
                                                  const std::vector<std::size_t>& shown, std::size_t position) {
  std::vector<std::string> lines = {walk_summary(scene, inspection)};
  if (!inspection.walk.steps_known) {
    lines.push_back(inspection.accel + " cannot tell its steps: only the ray and its hit are drawn (b: another)");
  } else if (shown.empty()) {
    lines.push_back("no step to show: the ray hits nothing");
  } else {
    const std::size_t at = std::min(position, shown.size() - 1);
    lines.push_back(step_count_text(at, shown.size()) + ": " + describe_step(scene, inspection, shown[at]));
  }
  lines.push_back("inspector  [" + keys_for(KeyTopic::kInspect) +
                  "]: on/off, a step back or on, the first or last step; a click walks another pixel");
  return lines;
}

}  // namespace raycast
