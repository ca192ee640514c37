// The controller's ray inspector, driven as the window drives it: i, a click (under --scale
// too) that picks a pixel and does not turn the view, inspect(x, y), [ ] Home End within the
// walk's steps, the drawing growing step by step, b walking the pixel again with the next
// structure, a move walking it again in the new view, and Esc leaving the inspector.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "core/image_memory.h"
#include "scene/camera_line.h"
#include "session_support.h"
#include "viewer/inspection_drawing.h"
#include "viewer/key_table.h"
#include "viewer/viewer.h"

using namespace raycast;
using namespace raycast::session_support;

namespace {

// kSmallScene's camera at z = 10 looks down -z (ry 0.5, 64 x 48): pixel (40, 24) from the top
// left looks at x = 1.77, y = -0.1 on the plane z = 0, inside the sphere of radius 1 at (1.5, 0, 0),
// the scene's shape 1. The middle of the picture, between both spheres, sees the background.
constexpr int kSphereX = 40, kSphereY = 24;
constexpr std::size_t kRightSphere = 1;

// Where ray first meets the sphere of radius 1 about (1.5, 0, 0): |o + t d - c|^2 = 1 with a
// unit d, the nearer root.
double right_sphere_t(const Ray& ray) {
  const Vec3 oc = ray.origin - Vec3(1.5, 0, 0);
  const double b = oc.dot(ray.direction), c = oc.squaredNorm() - 1;
  return -b - std::sqrt(b * b - c);
}

std::size_t inspect_floats(const ViewerView& view, InspectionLines which) {
  return view.inspection ? (*view.inspection)[std::size_t(which)].world_xyz.size() : 0;
}

// The floats of the sets that outline steps by their outcome (boxes and shapes, not the ray,
// the hit's mark or the current step's highlight).
std::size_t inspect_outcome_floats(const ViewerView& view) {
  std::size_t floats = 0;
  for (InspectionLines which :
       {InspectionLines::kOpenedBoxes, InspectionLines::kSkippedBoxes, InspectionLines::kMissedBoxes,
        InspectionLines::kMissedShapes, InspectionLines::kFartherShapes, InspectionLines::kBestShapes})
    floats += inspect_floats(view, which);
  return floats;
}

constexpr std::size_t kBoxFloats = 12 * 2 * 3;  // a box's twelve edges, two ends of x y z each

bool inspect_overlay_has(const ViewerView& view, const std::string& part) {
  return std::any_of(view.overlay.begin(), view.overlay.end(),
                     [&](const std::string& line) { return line.find(part) != std::string::npos; });
}

void click_at(Viewer& v, int x, int y) {
  v.button(MouseButton::kLeft, true, x, y);
  v.button(MouseButton::kLeft, false, x, y);
}

// Presses b until the structure in use is kind, each press's build and pass taken in.
void inspect_switch_to(Viewer& v, Clock::time_point& now, AccelKind kind) {
  for (std::size_t presses = 0; v.state().accel != kind; ++presses) {
    REQUIRE(presses < accel_table().size());
    v.key('b');
    tick_until_idle(v, now);
  }
}

}  // namespace

TEST_CASE("Viewer inspector: i dims the picture, and a click picks the pixel under it without turning the view",
          "[viewer][inspect]") {
  SmallViewer session("inspect_click");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  CHECK(v.view().picture_brightness == 1);
  v.key('i');
  REQUIRE(v.state().inspecting);
  const ViewerView waiting = v.view();
  CHECK(waiting.picture_brightness == kInspectedPictureBrightness);
  CHECK(waiting.inspection == nullptr);  // nothing picked yet
  CHECK(inspect_overlay_has(waiting, "inspector: click a pixel"));

  const Camera before = v.state().camera;
  // A press that wanders less than kClickRadius is still a click.
  v.button(MouseButton::kLeft, true, kSphereX, kSphereY);
  v.motion(kSphereX + 2, kSphereY + 1);
  v.motion(kSphereX + 1, kSphereY - 2);
  v.button(MouseButton::kLeft, false, kSphereX + 1, kSphereY - 2);
  CHECK(same_camera(v.state().camera, before));
  CHECK(v.schedule().stage() == Stage::kResting);  // no pass was asked for
  const std::optional<PixelInspection>& inspection = v.inspector().inspection();
  REQUIRE(inspection);
  CHECK(inspection->x == kSphereX + 1);
  CHECK(inspection->y == kSphereY - 2);
  CHECK(inspection->accel == "kdbvh");
  REQUIRE(inspection->hit);
  CHECK(inspection->hit->shape_index == kRightSphere);
  CHECK(inspection->hit->hit.t == Approx(right_sphere_t(inspection->ray)).epsilon(1e-9));
  // The walk's last step is shown, and the overlay says so.
  const std::size_t steps = v.inspector().shown_steps().size();
  REQUIRE(steps > 0);
  CHECK(v.state().inspect_step == int(steps) - 1);
  const ViewerView shown = v.view();
  REQUIRE(shown.inspection);
  CHECK(shown.inspection->size() == kInspectionLineSets);
  CHECK(inspect_overlay_has(shown, "step " + std::to_string(steps) + " of " + std::to_string(steps) + ": "));
  CHECK(inspect_overlay_has(shown, walk_summary(v.scene(), *inspection)));
  CHECK(inspect_overlay_has(shown, "[" + keys_for(KeyTopic::kInspect) + "]"));
}

TEST_CASE("Viewer inspector: a longer left drag still turns the view and picks nothing", "[viewer][inspect]") {
  SmallViewer session("inspect_drag");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  v.key('i');
  const Camera before = v.state().camera;
  v.button(MouseButton::kLeft, true, 10, 10);
  v.motion(12, 11);  // within the click's radius: not yet a turn
  CHECK(same_camera(v.state().camera, before));
  v.motion(30, 10);  // beyond it: the drag turns, from where it began
  v.button(MouseButton::kLeft, false, 30, 10);
  CHECK_FALSE(same_camera(v.state().camera, before));
  CHECK_FALSE(v.inspector().pixel());
  // The same drag's turn without the inspector: the whole 20 pixels count.
  SmallViewer plain("inspect_drag_plain");
  tick_until_idle(plain.v, plain.now);
  plain.v.button(MouseButton::kLeft, true, 10, 10);
  plain.v.motion(30, 10);
  plain.v.button(MouseButton::kLeft, false, 30, 10);
  CHECK(same_camera(plain.v.state().camera, v.state().camera));
}

TEST_CASE("Viewer inspector: without the inspector a click picks nothing", "[viewer][inspect]") {
  SmallViewer session("inspect_off");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  click_at(v, kSphereX, kSphereY);
  CHECK_FALSE(v.inspector().pixel());
  CHECK_FALSE(v.state().inspecting);
}

TEST_CASE("Viewer inspector: under --scale a click picks the image pixel the window shows there", "[viewer][inspect]") {
  SmallViewer session("inspect_scale", [](ViewerSettings& settings) { settings.scale = 3; });
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  REQUIRE(v.picture_size().width == 3 * 64);
  v.key('i');
  // Window pixels 3x .. 3x + 2 show image pixel x.
  click_at(v, 3 * kSphereX + 2, 3 * kSphereY);
  REQUIRE(v.inspector().inspection());
  CHECK(v.inspector().inspection()->x == kSphereX);
  CHECK(v.inspector().inspection()->y == kSphereY);
  CHECK(v.inspector().inspection()->width == 64);
  click_at(v, 3 * kSphereX + 3, 3 * kSphereY + 5);
  CHECK(v.inspector().inspection()->x == kSphereX + 1);
  CHECK(v.inspector().inspection()->y == kSphereY + 1);
  // The ray is the renderer's for that image pixel.
  const Ray expected = v.state().camera.primary_ray(kSphereX + 1, 48 - 1 - (kSphereY + 1), 64, 48);
  CHECK((v.inspector().inspection()->ray.direction - expected.direction).norm() < 1e-15);
}

TEST_CASE("Viewer inspector: in a window larger than the render memory allows, a click picks the stretched pixel",
          "[viewer][inspect]") {
  ViewerHooks hooks;  // memory for the window's own buffers and a render of about a quarter of its pixels
  hooks.memory = [] {
    return std::optional<MemoryAvailable>(MemoryAvailable{8 * 400 * 300 + kWindowBytesPerPixel * 200 * 150, "a test"});
  };
  SmallViewer session("inspect_stretched", {}, hooks);
  Viewer& v = session.v;
  v.set_max_texture_side(16384);
  CHECK_FALSE(v.resize(400, 300));
  tick_until_idle(v, session.now);
  const ImageSize render = v.render_size();
  REQUIRE(render.width < 400);
  REQUIRE(v.last_full_pass()->width == render.width);
  v.key('i');
  click_at(v, 399, 123);
  const std::optional<PixelInspection>& inspection = v.inspector().inspection();
  REQUIRE(inspection);
  CHECK(inspection->width == render.width);
  // Window pixel x's centre, x + 0.5, over a render of width w stretched over 400 pixels.
  CHECK(inspection->x == render.width - 1);
  CHECK(inspection->y == int(std::floor(123.5 * render.height / 300)));
}

TEST_CASE(
    "Viewer inspector: inspect before the first picture walks once it is rendered, and [ ] Home End stay in bounds",
    "[viewer][inspect]") {
  SmallViewer session("inspect_steps");
  Viewer& v = session.v;
  v.inspect(kSphereX, kSphereY);
  CHECK(v.state().inspecting);
  CHECK_FALSE(v.inspector().inspection());
  CHECK(inspect_overlay_has(v.view(), "once"));  // the structure, or the picture, is not ready yet
  tick_until_idle(v, session.now);
  REQUIRE(v.inspector().inspection());
  const int last = int(v.inspector().shown_steps().size()) - 1;
  REQUIRE(last >= 2);  // the root, a box or more below it, the sphere
  CHECK(v.state().inspect_step == last);
  v.key(kKeyHome);
  CHECK(v.state().inspect_step == 0);
  v.key('[');
  CHECK(v.state().inspect_step == 0);
  v.key(']');
  CHECK(v.state().inspect_step == 1);
  v.key(kKeyEnd);
  CHECK(v.state().inspect_step == last);
  v.key(']');
  CHECK(v.state().inspect_step == last);
  v.key('[');
  CHECK(v.state().inspect_step == last - 1);
  CHECK(inspect_overlay_has(v.view(), "step " + std::to_string(last) + " of " + std::to_string(last + 1) + ": "));
  // Off and on again: the same pixel, still walked.
  v.key('i');
  CHECK(v.view().inspection == nullptr);
  CHECK(v.view().picture_brightness == 1);
  v.key('i');
  CHECK(v.view().inspection != nullptr);
}

TEST_CASE("Viewer inspector: the drawing grows by one box a step, in the colour of each step's outcome",
          "[viewer][inspect]") {
  SmallViewer session("inspect_grows");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  v.inspect(kSphereX, kSphereY);
  const PixelInspection inspection = *v.inspector().inspection();
  const std::vector<std::size_t> shown = v.inspector().shown_steps();
  v.key(kKeyHome);
  std::size_t opened = 0, skipped = 0, missed = 0, best = 0, other_shapes = 0;
  for (std::size_t k = 0; k < shown.size(); ++k) {
    INFO("step " << k);
    const WalkStep& step = inspection.walk.steps[shown[k]];
    opened += step.outcome == WalkOutcome::kOpened;
    skipped += step.outcome == WalkOutcome::kSkipped;
    missed += step.outcome == WalkOutcome::kMissed;
    best += step.outcome == WalkOutcome::kHit;
    other_shapes += step.outcome == WalkOutcome::kFarther || step.outcome == WalkOutcome::kMiss;
    const ViewerView view = v.view();
    CHECK(inspect_outcome_floats(view) == (k + 1) * kBoxFloats);
    CHECK(inspect_floats(view, InspectionLines::kOpenedBoxes) == opened * kBoxFloats);
    CHECK(inspect_floats(view, InspectionLines::kSkippedBoxes) == skipped * kBoxFloats);
    CHECK(inspect_floats(view, InspectionLines::kMissedBoxes) == missed * kBoxFloats);
    CHECK(inspect_floats(view, InspectionLines::kBestShapes) == best * kBoxFloats);
    CHECK(inspect_floats(view, InspectionLines::kCurrentStep) == kBoxFloats);
    CHECK(inspect_floats(view, InspectionLines::kRay) == 2 * 3);
    // The hit's cross (three segments) and its normal once a shape has become the best.
    CHECK(inspect_floats(view, InspectionLines::kHitMark) == std::size_t(best > 0 ? 4 * 2 * 3 : 0));
    v.key(']');
  }
  CHECK(best >= 1);
  CHECK(opened >= 1);
  CHECK(opened + skipped + missed + best + other_shapes == shown.size());
}

TEST_CASE("Viewer inspector: b walks the same pixel again with the next structure, once it is built",
          "[viewer][inspect]") {
  SmallViewer session("inspect_b");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  v.inspect(kSphereX, kSphereY);
  REQUIRE(v.inspector().inspection()->accel == "kdbvh");
  v.key('b');
  REQUIRE(v.state().accel == AccelKind::kBvh);
  if (!v.built(AccelKind::kBvh)) {
    CHECK(v.inspector().inspection()->accel == "kdbvh");  // never waits for the build
    CHECK(inspect_overlay_has(v.view(), "once bvh is built"));
  }
  tick_until_idle(v, session.now);
  const std::optional<PixelInspection>& bvh = v.inspector().inspection();
  REQUIRE(bvh);
  CHECK(bvh->accel == "bvh");
  CHECK(bvh->x == kSphereX);
  CHECK(bvh->y == kSphereY);
  REQUIRE(bvh->hit);
  CHECK(bvh->hit->shape_index == kRightSphere);
  CHECK(v.state().inspect_step == int(v.inspector().shown_steps().size()) - 1);

  // The linear list: only the shapes the ray hits are steps, and only they are drawn.
  inspect_switch_to(v, session.now, AccelKind::kLinear);
  const PixelInspection& linear = *v.inspector().inspection();
  CHECK(linear.accel == "linear");
  CHECK(linear.walk.shape_steps() == v.scene().shapes.size());
  REQUIRE(v.inspector().shown_steps().size() == 1);  // of the three shapes, the ray hits the sphere only
  v.key(kKeyEnd);
  const ViewerView view = v.view();
  CHECK(inspect_outcome_floats(view) == kBoxFloats);
  CHECK(inspect_floats(view, InspectionLines::kBestShapes) == kBoxFloats);
  CHECK(inspect_floats(view, InspectionLines::kMissedShapes) == 0);

#ifdef RAYCAST_HAVE_EMBREE
  // Embree cannot tell its steps: the ray and its hit only, and the overlay says why.
  inspect_switch_to(v, session.now, AccelKind::kEmbree);
  const PixelInspection& embree = *v.inspector().inspection();
  CHECK_FALSE(embree.walk.steps_known);
  REQUIRE(embree.hit);
  CHECK(embree.hit->shape_index == kRightSphere);
  const ViewerView embree_view = v.view();
  CHECK(inspect_outcome_floats(embree_view) == 0);
  CHECK(inspect_floats(embree_view, InspectionLines::kRay) == 2 * 3);
  CHECK(inspect_floats(embree_view, InspectionLines::kHitMark) == 4 * 2 * 3);
  CHECK(inspect_overlay_has(embree_view, "embree cannot tell its steps"));
#endif
}

TEST_CASE("Viewer inspector: a move walks the pixel again in the new view once its pass ends", "[viewer][inspect]") {
  SmallViewer session("inspect_move");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  v.inspect(kSphereX, kSphereY);
  const Ray before = v.inspector().inspection()->ray;
  v.key('d');  // right by the step
  tick_until_idle(v, session.now);
  const PixelInspection& after = *v.inspector().inspection();
  CHECK(after.x == kSphereX);
  CHECK(after.y == kSphereY);
  CHECK((after.ray.origin - v.state().camera.eye).norm() < 1e-12);
  CHECK((after.ray.origin - before.origin).norm() == Approx(v.state().move_step));
  CHECK(same_camera(v.last_full_pass()->camera, v.state().camera));
}

TEST_CASE("Viewer inspector: a pick prints the walk's table, unless quiet", "[viewer][inspect]") {
  SmallViewer loud("inspect_print", [](ViewerSettings& settings) { settings.quiet = false; });
  tick_until_idle(loud.v, loud.now);
  const std::string said = printed_by(loud.folder.path, [&] { loud.v.inspect(kSphereX, kSphereY); });
  CHECK(said == walk_table(loud.v.scene(), *loud.v.inspector().inspection()));
  SmallViewer quiet("inspect_quiet");
  tick_until_idle(quiet.v, quiet.now);
  CHECK(printed_by(quiet.folder.path, [&] { quiet.v.inspect(kSphereX, kSphereY); }).empty());
  REQUIRE(quiet.v.inspector().inspection());
}

TEST_CASE("Viewer inspector: Esc leaves the inspector when nothing runs, then quits", "[viewer][inspect]") {
  SmallViewer session("inspect_esc");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  v.inspect(kSphereX, kSphereY);
  v.key(27);
  CHECK_FALSE(v.state().inspecting);
  CHECK_FALSE(v.quitting());
  CHECK(v.view().inspection == nullptr);
  v.key(27);
  CHECK(v.quitting());
}

TEST_CASE("Viewer inspector: a reload keeps the pixel and walks it in the new scene", "[viewer][inspect]") {
  SmallViewer session("inspect_reload");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  v.inspect(kSphereX, kSphereY);
  REQUIRE(v.inspector().inspection()->hit->shape_index == kRightSphere);
  // The same scene with the right sphere first: its index is now 0.
  std::ofstream(session.folder.path / "small.scn") << "screen 64 48\ncamera 0 0 10 0.5\nbrdf 0.1 0.8 0.1 0 0 0 1\n"
                                                      "sphere 1.5 0 0 1\nsphere -1.5 0 0 1\n";
  v.key('r');
  tick_until_idle(v, session.now);
  REQUIRE(v.inspector().inspection());
  REQUIRE(v.inspector().inspection()->hit);
  CHECK(v.inspector().inspection()->hit->shape_index == 0);
  CHECK(v.view().inspection != nullptr);
}
