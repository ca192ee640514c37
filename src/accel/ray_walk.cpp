#include "accel/ray_walk.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace raycast {

const char* outcome_name(WalkOutcome outcome) {
  switch (outcome) {
    case WalkOutcome::kOpened: return "opened";
    case WalkOutcome::kSkipped: return "skipped";
    case WalkOutcome::kMissed: return "missed";
    case WalkOutcome::kHit: return "hit";
    case WalkOutcome::kFarther: return "farther";
    case WalkOutcome::kMiss: return "miss";
  }
  return "?";
}

std::size_t RayWalk::box_steps() const {
  return std::size_t(std::count_if(steps.begin(), steps.end(), [](const WalkStep& s) { return s.is_box; }));
}

std::size_t RayWalk::shape_steps() const { return steps.size() - box_steps(); }

std::size_t WalkRecorder::add_box(const Box3& box, int level, double t_enter, double best, double bound) {
  WalkStep step;
  step.is_box = true;
  step.box = box;
  step.level = level;
  step.t = t_enter;
  step.bound = bound;
  step.best = best;
  // Entered: the traversal says later whether it opened or skipped it; until then it reads as
  // skipped, which is what a box left waiting at the end of the walk would be.
  step.outcome = std::isnan(t_enter) ? WalkOutcome::kMissed : WalkOutcome::kSkipped;
  step.best_when_skipped = best;
  walk_.steps.push_back(step);
  return walk_.steps.size() - 1;
}

void WalkRecorder::opened(std::size_t step) {
  walk_.steps[step].outcome = WalkOutcome::kOpened;
  walk_.steps[step].best_when_skipped = kNoT;
}

void WalkRecorder::skipped(std::size_t step, double best) {
  walk_.steps[step].outcome = WalkOutcome::kSkipped;
  walk_.steps[step].best_when_skipped = best;
}

void WalkRecorder::add_shape(std::size_t scene_index, bool took, double t, double best) {
  WalkStep step;
  step.is_box = false;
  step.shape = scene_index;
  step.outcome = took ? WalkOutcome::kHit : WalkOutcome::kMiss;
  step.t = took ? t : kNoT;
  step.best = best;
  walk_.steps.push_back(step);
}

namespace {

// Where the ray enters box at t >= 0 over its whole length, if it does (the slab test in the
// comparison form: a NaN from a ray lying in a face plane never narrows the interval).
std::optional<double> whole_ray_entry(const Ray& ray, const Box3& box) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    const double inverse = 1.0 / ray.direction[axis];
    double t_near = (box.min()[axis] - ray.origin[axis]) * inverse;
    double t_far = (box.max()[axis] - ray.origin[axis]) * inverse;
    if (t_near > t_far) std::swap(t_near, t_far);
    t0 = t_near > t0 ? t_near : t0;
    t1 = t_far < t1 ? t_far : t1;
  }
  if (!(t0 <= t1)) return std::nullopt;
  return t0;
}

}  // namespace

void label_beyond_best(RayWalk& walk, const std::vector<std::unique_ptr<Shape>>& shapes, const Ray& ray,
                       const Interval& interval) {
  const Interval whole_ray{interval.min, std::numeric_limits<double>::infinity()};
  for (WalkStep& step : walk.steps) {
    if (step.is_box) {
      if (step.outcome != WalkOutcome::kMissed || std::isinf(step.best)) continue;
      const std::optional<double> entry = whole_ray_entry(ray, step.box);
      if (entry && *entry >= step.best) {
        step.outcome = WalkOutcome::kSkipped;
        step.t = *entry;
        step.best_when_skipped = step.best;
      }
      continue;
    }
    if (step.outcome != WalkOutcome::kMiss || step.shape >= shapes.size()) continue;
    if (const std::optional<Hit> hit = shapes[step.shape]->intersect(ray, whole_ray)) {
      step.outcome = WalkOutcome::kFarther;
      step.t = hit->t;
    }
  }
}

std::optional<SceneHit> Accelerator::closest_hit_walked(const Ray& ray, const Interval& interval, RayWalk& walk) const {
  walk.steps_known = false;
  return closest_hit(ray, interval);
}

}  // namespace raycast
