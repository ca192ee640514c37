#include "bench/agreement.h"

#include <cmath>

namespace raycast {

Agreement count_disagreements(const FrameAnswers& expected, const FrameAnswers& answers, bool exact) {
  Agreement agreement;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const std::optional<SceneHit>& e = expected[i];
    const std::optional<SceneHit>* a = i < answers.size() ? &answers[i] : nullptr;
    bool differs = false;
    if (!a || e.has_value() != a->has_value())
      differs = true;
    else if (e && exact)
      differs = e->shape_index != (*a)->shape_index || e->hit.t != (*a)->hit.t;
    else if (e)
      differs = e->shape_index != (*a)->shape_index && std::abs(e->hit.t - (*a)->hit.t) > 1e-4 * std::abs(e->hit.t);
    if (!differs) continue;
    ++agreement.other_shape_pixels;
    if (!agreement.first_pixel) agreement.first_pixel = i;
  }
  return agreement;
}

bool agrees_closely_enough(const Agreement& agreement, bool exact, int hit_pixels) {
  if (exact) return agreement.other_shape_pixels == 0;
  return agreement.other_shape_pixels * 1000 <= hit_pixels;
}

int count_hits(const FrameAnswers& answers) {
  int hits = 0;
  for (const std::optional<SceneHit>& answer : answers) hits += answer.has_value();
  return hits;
}

}  // namespace raycast
