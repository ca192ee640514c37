// One ray's walk through a structure: every box and every shape it was tested against, in the
// order the structure tested them, with what came of each test. Recorded by the counting
// traversal itself (Accelerator::closest_hit_walked), so that its tests are the cost image's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "accel/accelerator.h"

namespace raycast {

enum class WalkOutcome : std::uint8_t {
  kOpened,   // a box the ray entered, whose children were then tested
  kSkipped,  // a box the ray enters, passed over because the best hit so far is nearer
  kMissed,   // a box the ray does not enter at all
  kHit,      // a shape hit nearer than the best so far: the new best
  kFarther,  // a shape the ray hits, but not nearer than the best so far
  kMiss,     // a shape the ray does not hit
};
const char* outcome_name(WalkOutcome outcome);  // "opened", "skipped", ... as inspect.json writes them

constexpr double kNoT = std::numeric_limits<double>::quiet_NaN();  // a t that does not exist

struct WalkStep {
  bool is_box = true;
  WalkOutcome outcome = WalkOutcome::kMissed;
  // A box: its corners (world space), its level in the tree (Accelerator::boxes_at_level's
  // numbering, the root's 0), where the ray enters it (kNoT when missed) and, for the KdBVH, the
  // bound Eigen queued it with (a float just below t_enter; kNoT otherwise).
  Box3 box;
  int level = 0;
  // A shape: its index in the scene's shape list, and the t of its hit (kNoT when it misses).
  std::size_t shape = 0;
  double t = kNoT;  // a box: t_enter; a shape: its hit's t
  double bound = kNoT;
  double best = std::numeric_limits<double>::infinity();  // the best t when it was tested (inf: none yet)
  // For a skipped box, the best t when it was passed over.
  double best_when_skipped = std::numeric_limits<double>::infinity();
};

struct RayWalk {
  // False for a structure that cannot tell its steps (Embree): only the hit is known.
  bool steps_known = true;
  std::vector<WalkStep> steps;
  // The tests as the cost image's counting adds them up, by the same code.
  TraversalCounts counts;

  std::size_t box_steps() const;
  std::size_t shape_steps() const;
};

// What a traversal tells the walk while it runs. A box's outcome is known only later for a box
// that waits: add_box records it entered, and opened or skipped settles it.
class WalkRecorder {
 public:
  explicit WalkRecorder(RayWalk& walk) : walk_(walk) {}

  // A box tested: entered at t_enter (kNoT: missed). Returns its step, for opened and skipped.
  std::size_t add_box(const Box3& box, int level, double t_enter, double best, double bound = kNoT);
  void opened(std::size_t step);
  void skipped(std::size_t step, double best);
  // A shape tested: took says whether it became the best, at t. A shape that did not is
  // recorded as a miss; label_beyond_best tells the farther ones apart afterwards.
  void add_shape(std::size_t scene_index, bool took, double t, double best);

 private:
  RayWalk& walk_;
};

// What the traversal could not tell, since it stops looking beyond the best hit so far: a box it
// found missed that the ray does enter, beyond the best, is skipped (its t where the ray enters
// it); a shape that missed that the ray does hit, beyond the best, is farther (its t, from the
// shape's own intersection over the whole ray).
void label_beyond_best(RayWalk& walk, const std::vector<std::unique_ptr<Shape>>& shapes, const Ray& ray,
                       const Interval& interval);

}  // namespace raycast
