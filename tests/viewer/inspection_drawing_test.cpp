// The inspector's drawing for a walk made by hand: which line set each step goes into, the
// step shown highlighted, the ray to the best hit so far, the hit's cross and normal sized by
// the scene's diagonal, only the steps shown for the linear list, and the ray and hit alone
// where the steps are unknown (Embree).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "test_scenes.h"
#include "viewer/inspection_drawing.h"

using namespace raycast;

namespace {

// Two unit spheres on the z axis, at z = 0 (shape 0) and z = -5 (shape 1), and a ray down it
// from z = 10: it meets shape 1 at t = 14 and shape 0 at t = 9. The box around both is
// (-1, -1, -6) .. (1, 1, 1), its diagonal sqrt(57).
constexpr const char* kDrawingSpheres =
    "screen 8 8\ncamera 0 0 10 0.5\nbrdf 0.5 0.5 0.5 0 0 0 1\nsphere 0 0 0 1\nsphere 0 0 -5 1\n";

WalkStep drawing_box_step(const Box3& box, WalkOutcome outcome) {
  WalkStep step;
  step.is_box = true;
  step.box = box;
  step.outcome = outcome;
  return step;
}

WalkStep drawing_shape_step(std::size_t shape, double t, WalkOutcome outcome) {
  WalkStep step;
  step.is_box = false;
  step.shape = shape;
  step.t = t;
  step.outcome = outcome;
  return step;
}

// The root opened, shape 1 hit (the first best), shape 0 hit nearer (the new best), a box missed.
PixelInspection drawing_walk() {
  PixelInspection inspection;
  inspection.accel = "kdbvh";
  inspection.ray = Ray{Vec3(0, 0, 10), Vec3(0, 0, -1)};
  inspection.walk.steps = {
      drawing_box_step(Box3(Vec3(-1, -1, -6), Vec3(1, 1, 1)), WalkOutcome::kOpened),
      drawing_shape_step(1, 14, WalkOutcome::kHit),
      drawing_shape_step(0, 9, WalkOutcome::kHit),
      drawing_box_step(Box3(Vec3(5, 5, 5), Vec3(6, 6, 6)), WalkOutcome::kMissed),
  };
  SceneHit hit;
  hit.shape_index = 0;
  hit.hit.t = 9;
  hit.hit.point = Vec3(0, 0, 1);
  hit.hit.normal = Vec3(0, 0, 1);
  inspection.hit = hit;
  return inspection;
}

const Box3 kSceneBox(Vec3(-1, -1, -6), Vec3(1, 1, 1));

const LineSet& drawn(const std::vector<LineSet>& sets, InspectionLines which) { return sets[std::size_t(which)]; }

// The corners of the box a set's lines span.
Box3 span_of(const LineSet& lines) {
  Box3 box;
  for (std::size_t i = 0; i + 2 < lines.world_xyz.size(); i += 3)
    box.extend(Vec3(lines.world_xyz[i], lines.world_xyz[i + 1], lines.world_xyz[i + 2]));
  return box;
}

bool same_box(const Box3& a, const Box3& b) {
  return (a.min() - b.min()).norm() < 1e-6 && (a.max() - b.max()).norm() < 1e-6;
}

Vec3 end_of(const LineSet& lines, std::size_t segment, int end) {
  const std::size_t i = (segment * 2 + std::size_t(end)) * 3;
  return Vec3(lines.world_xyz[i], lines.world_xyz[i + 1], lines.world_xyz[i + 2]);
}

constexpr std::size_t kEdgeFloats = 12 * 2 * 3;

}  // namespace

TEST_CASE("Inspection drawing: each step shown goes into its outcome's set, the current one also in white",
          "[viewer][inspect]") {
  const Scene scene = load_text("drawing_outcomes", kDrawingSpheres);
  const PixelInspection inspection = drawing_walk();
  const std::vector<std::size_t> shown = {0, 1, 2, 3};
  const std::vector<LineSet> first = inspection_lines(scene, inspection, shown, 0, kSceneBox);
  REQUIRE(first.size() == kInspectionLineSets);
  CHECK(same_box(span_of(drawn(first, InspectionLines::kOpenedBoxes)), inspection.walk.steps[0].box));
  CHECK(same_box(span_of(drawn(first, InspectionLines::kCurrentStep)), inspection.walk.steps[0].box));
  CHECK(drawn(first, InspectionLines::kBestShapes).world_xyz.empty());
  CHECK(drawn(first, InspectionLines::kHitMark).world_xyz.empty());  // no hit yet

  const std::vector<LineSet> last = inspection_lines(scene, inspection, shown, 3, kSceneBox);
  CHECK(drawn(last, InspectionLines::kOpenedBoxes).world_xyz.size() == kEdgeFloats);
  CHECK(drawn(last, InspectionLines::kBestShapes).world_xyz.size() == 2 * kEdgeFloats);  // both spheres' bounds
  CHECK(same_box(span_of(drawn(last, InspectionLines::kBestShapes)), kSceneBox));
  CHECK(same_box(span_of(drawn(last, InspectionLines::kMissedBoxes)), inspection.walk.steps[3].box));
  CHECK(same_box(span_of(drawn(last, InspectionLines::kCurrentStep)), inspection.walk.steps[3].box));
  // A position past the last is the last.
  CHECK(
      inspection_lines(scene, inspection, shown, 99, kSceneBox)[std::size_t(InspectionLines::kCurrentStep)].world_xyz ==
      drawn(last, InspectionLines::kCurrentStep).world_xyz);
  // Every set in a colour of its own, but the current step's and the ray's white.
  const auto& colours = inspection_colours();
  for (std::size_t a = 0; a < kInspectionLineSets; ++a) {
    CHECK(last[a].colour == colours[a]);
    for (std::size_t b = a + 1; b < kInspectionLineSets; ++b)
      if (!(a == std::size_t(InspectionLines::kRay) && b == std::size_t(InspectionLines::kCurrentStep)))
        CHECK(colours[a] != colours[b]);
  }
}

TEST_CASE("Inspection drawing: the ray runs to the best hit so far, marked by a cross and its normal",
          "[viewer][inspect]") {
  const Scene scene = load_text("drawing_hit", kDrawingSpheres);
  const PixelInspection inspection = drawing_walk();
  const std::vector<std::size_t> shown = {0, 1, 2, 3};
  const double diagonal = std::sqrt(57.0);
  // Before any hit, the ray reaches the scene box's farthest corner from the eye: (1, 1, 16) away.
  const std::vector<LineSet> first = inspection_lines(scene, inspection, shown, 0, kSceneBox);
  const LineSet& ray0 = drawn(first, InspectionLines::kRay);
  REQUIRE(ray0.world_xyz.size() == 6);
  CHECK((end_of(ray0, 0, 1) - Vec3(0, 0, 10 - std::sqrt(258.0))).norm() < 1e-5);
  // At step 2 the best is shape 1 at t 14, (0, 0, -4): its normal there, from the sphere, is +z.
  const std::vector<LineSet> second = inspection_lines(scene, inspection, shown, 1, kSceneBox);
  CHECK((end_of(drawn(second, InspectionLines::kRay), 0, 1) - Vec3(0, 0, -4)).norm() < 1e-6);
  const LineSet& mark = drawn(second, InspectionLines::kHitMark);
  REQUIRE(mark.world_xyz.size() == 4 * 2 * 3);
  for (int axis = 0; axis < 3; ++axis) {
    INFO("axis " << axis);
    const Vec3 half = 0.5 * kHitMarkShare * diagonal * Vec3::Unit(axis);
    CHECK((end_of(mark, std::size_t(axis), 0) - (Vec3(0, 0, -4) - half)).norm() < 1e-6);
    CHECK((end_of(mark, std::size_t(axis), 1) - (Vec3(0, 0, -4) + half)).norm() < 1e-6);
  }
  CHECK((end_of(mark, 3, 0) - Vec3(0, 0, -4)).norm() < 1e-6);
  CHECK((end_of(mark, 3, 1) - Vec3(0, 0, -4 + kNormalShare * diagonal)).norm() < 1e-6);
  // From step 3 on, the final hit: shape 0 at t 9, (0, 0, 1).
  for (std::size_t position : {2u, 3u}) {
    const std::vector<LineSet> sets = inspection_lines(scene, inspection, shown, position, kSceneBox);
    CHECK((end_of(drawn(sets, InspectionLines::kRay), 0, 1) - Vec3(0, 0, 1)).norm() < 1e-6);
    CHECK((end_of(drawn(sets, InspectionLines::kHitMark), 3, 0) - Vec3(0, 0, 1)).norm() < 1e-6);
  }
}

TEST_CASE("Inspection drawing: only the steps shown are drawn, as the linear list's hits", "[viewer][inspect]") {
  const Scene scene = load_text("drawing_shown", kDrawingSpheres);
  PixelInspection inspection = drawing_walk();
  inspection.accel = "linear";
  const std::vector<std::size_t> shown = {1, 2};  // the two shapes hit, not the boxes
  const std::vector<LineSet> first = inspection_lines(scene, inspection, shown, 0, kSceneBox);
  CHECK(drawn(first, InspectionLines::kOpenedBoxes).world_xyz.empty());
  CHECK(drawn(first, InspectionLines::kBestShapes).world_xyz.size() == kEdgeFloats);
  CHECK(same_box(span_of(drawn(first, InspectionLines::kBestShapes)), scene.shapes[1]->bounds()));
  const std::vector<LineSet> second = inspection_lines(scene, inspection, shown, 1, kSceneBox);
  CHECK(drawn(second, InspectionLines::kBestShapes).world_xyz.size() == 2 * kEdgeFloats);
  CHECK(drawn(second, InspectionLines::kMissedBoxes).world_xyz.empty());
  const std::vector<std::string> lines = inspection_overlay_lines(scene, inspection, shown, 1);
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == walk_summary(scene, inspection));
  CHECK(lines[1] == "step 2 of 2: " + describe_step(scene, inspection, 2));
}

TEST_CASE("Inspection drawing: a walk without steps (Embree) draws the ray and its hit, and says why",
          "[viewer][inspect]") {
  const Scene scene = load_text("drawing_embree", kDrawingSpheres);
  PixelInspection inspection = drawing_walk();
  inspection.accel = "embree";
  inspection.walk.steps_known = false;
  inspection.walk.steps.clear();
  const std::vector<LineSet> sets = inspection_lines(scene, inspection, {}, 0, kSceneBox);
  for (std::size_t i = 0; i < kInspectionLineSets; ++i) {
    INFO("set " << i);
    const bool drawn_here = i == std::size_t(InspectionLines::kRay) || i == std::size_t(InspectionLines::kHitMark);
    CHECK(sets[i].world_xyz.empty() == !drawn_here);
  }
  CHECK((end_of(drawn(sets, InspectionLines::kRay), 0, 1) - Vec3(0, 0, 1)).norm() < 1e-6);
  const std::vector<std::string> lines = inspection_overlay_lines(scene, inspection, {}, 0);
  CHECK(std::any_of(lines.begin(), lines.end(), [](const std::string& line) {
    return line.find("embree cannot tell its steps") != std::string::npos;
  }));
}
