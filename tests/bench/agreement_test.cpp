// The one rule that decides whether an accelerator's answers are the linear list's: rays
// answered by hand, differing in one way each, for an exact kind and for Embree; the 0.1% allowance
// at its edge; and a real tree against the list on a sweep scene, with a shuffled answer as the
// case that must be caught.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "bench/agreement.h"
#include "bench/frame_trace.h"
#include "bench/sweep_scene.h"

using namespace raycast;

namespace {

std::optional<SceneHit> hit(std::size_t shape, double t) {
  SceneHit h;
  h.shape_index = shape;
  h.hit.t = t;
  return h;
}

const std::optional<SceneHit> kMiss = std::nullopt;

}  // namespace

TEST_CASE("Agreement: the same answers agree, exactly and by the float rule", "[bench][agreement]") {
  const FrameAnswers answers = {hit(0, 1.5), kMiss, hit(3, 2.25), kMiss};
  for (const bool exact : {true, false}) {
    const Agreement agreement = count_disagreements(answers, answers, exact);
    CHECK(agreement.other_shape_pixels == 0);
    CHECK_FALSE(agreement.first_pixel);
    CHECK(agrees_closely_enough(agreement, exact, count_hits(answers)));
  }
  CHECK(count_hits(answers) == 2);
  CHECK(count_hits({}) == 0);
}

TEST_CASE("Agreement: an exact kind differs on another shape, on any other t, and on a hit for a miss",
          "[bench][agreement]") {
  const double t = 2.0;
  const double next_t = std::nextafter(t, 3.0);  // one ulp further
  const FrameAnswers expected = {hit(1, t), hit(1, t), hit(1, t), hit(1, t), kMiss};
  const FrameAnswers answers = {hit(1, t), hit(2, t), hit(1, next_t), kMiss, hit(1, t)};
  const Agreement agreement = count_disagreements(expected, answers, /*exact=*/true);
  CHECK(agreement.other_shape_pixels == 4);  // all but the first
  CHECK(agreement.first_pixel == std::size_t(1));
  CHECK_FALSE(agrees_closely_enough(agreement, true, 4));
}

TEST_CASE("Agreement: Embree may find the same shape at a float's t, or a neighbour at the same point",
          "[bench][agreement]") {
  const FrameAnswers expected = {hit(1, 100.0), hit(1, 100.0), hit(1, 100.0), hit(1, 100.0), kMiss};
  const FrameAnswers answers = {
      hit(1, 100.0001),  // the same shape: its t may be anything float makes of it
      hit(2, 100.009),   // another shape within t / 10^4: a neighbouring triangle across an edge
      hit(2, 100.011),   // another shape further than that: another surface
      kMiss,             // a hit missed is always a difference
      hit(1, 5.0)};      // and so is a hit where there is none
  const Agreement agreement = count_disagreements(expected, answers, /*exact=*/false);
  CHECK(agreement.other_shape_pixels == 3);
  CHECK(agreement.first_pixel == std::size_t(2));
}

TEST_CASE("Agreement: answers missing at the end count as differences", "[bench][agreement]") {
  const FrameAnswers expected = {hit(0, 1), kMiss, hit(0, 1)};
  const FrameAnswers fewer = {hit(0, 1)};
  const Agreement agreement = count_disagreements(expected, fewer, true);
  CHECK(agreement.other_shape_pixels == 2);  // a miss expected is no answer either
  CHECK(agreement.first_pixel == std::size_t(1));
}

TEST_CASE("Agreement: an exact kind may differ nowhere, Embree on at most one in a thousand hit pixels",
          "[bench][agreement]") {
  const auto differing = [](int n) {
    Agreement agreement;
    agreement.other_shape_pixels = n;
    return agreement;
  };
  CHECK(agrees_closely_enough(differing(0), true, 0));
  CHECK_FALSE(agrees_closely_enough(differing(1), true, 1'000'000));
  CHECK(agrees_closely_enough(differing(1), false, 1000));
  CHECK_FALSE(agrees_closely_enough(differing(1), false, 999));
  CHECK(agrees_closely_enough(differing(3), false, 3000));
  CHECK_FALSE(agrees_closely_enough(differing(4), false, 3999));
  CHECK_FALSE(agrees_closely_enough(differing(1), false, 0));
}

TEST_CASE("Agreement: a tree agrees exactly with the linear list on a sweep scene, a shuffled answer does not",
          "[bench][agreement]") {
  const SweepScene scene = make_sweep_scene(SweepKind::kTriangles, 200, 3);
  const std::vector<Ray> rays = frame_rays(scene.camera, 24, 18);
  const FrameAnswers linear = trace_frame(*make_accelerator(AccelKind::kLinear, scene.shapes), rays);
  const int hits = count_hits(linear);
  REQUIRE(hits > 10);
  for (const AccelKind kind : {AccelKind::kKdBvh, AccelKind::kBvh}) {
    INFO(accel_name(kind));
    const FrameAnswers tree = trace_frame(*make_accelerator(kind, scene.shapes), rays);
    CHECK(count_disagreements(linear, tree, true).other_shape_pixels == 0);
  }
  // Two answers swapped, a hit and a miss: both rays are caught, the earlier first.
  FrameAnswers swapped = linear;
  const auto first_hit = std::find_if(swapped.begin(), swapped.end(), [](const auto& a) { return a.has_value(); });
  const auto first_miss = std::find_if(swapped.begin(), swapped.end(), [](const auto& a) { return !a.has_value(); });
  REQUIRE(first_hit != swapped.end());
  REQUIRE(first_miss != swapped.end());
  std::iter_swap(first_hit, first_miss);
  const Agreement agreement = count_disagreements(linear, swapped, true);
  CHECK(agreement.other_shape_pixels == 2);
  CHECK(agreement.first_pixel == std::size_t(std::min(first_hit, first_miss) - swapped.begin()));
  CHECK_FALSE(agrees_closely_enough(agreement, true, hits));
}
