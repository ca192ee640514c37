// --depth-range auto: a frame's own nearest and farthest hit, checked on a sphere that fills the
// view, whose nearest t (on the axis) and farthest (through the corner pixels) are worked out
// by hand; and the defined cases of one t and of no hit.
#include <catch2/catch.hpp>

#include <cmath>

#include "accel/accel_kinds.h"
#include "render/depth_span.h"
#include "render/renderer.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

// A sphere of radius 3 at (0, 0, -10), seen from the origin down -z with ry 0.1 in a 41 x 31
// image: the centre pixel's ray is the axis (t = 10 - 3 = 7), and the view's corners (about 7.5
// degrees off the axis) are well inside the sphere's 17.5, so every pixel hits.
constexpr int kSpanWidth = 41, kSpanHeight = 31;

Frame sphere_filling_the_view() {
  const Scene scene = load_text("depth_span_sphere", "screen 41 31\ncamera 0 0 0 0.1\nsphere 0 0 -10 3\n");
  const BuiltAccelerator built = build_accelerator(AccelKind::kKdBvh, scene.shapes);
  Frame frame;
  render(scene, scene.camera, *built.structure, kSpanWidth, kSpanHeight, frame);
  return frame;
}

// The course's ray through the centre of a corner pixel: d = (dx rx, dy ry, -1) normalised, and
// |t d - c| = r solved for the nearer t: t = b - sqrt(b^2 - (|c|^2 - r^2)) with b = d . c.
double corner_t() {
  const double ry = 0.1, rx = ry * kSpanWidth / kSpanHeight;
  const double dx = 2 * 0.5 / kSpanWidth - 1, dy = 2 * 0.5 / kSpanHeight - 1;
  const Vec3 d = Vec3(dx * rx, dy * ry, -1).normalized();
  const Vec3 c(0, 0, -10);
  const double b = d.dot(c);
  return b - std::sqrt(b * b - (c.squaredNorm() - 9.0));
}

Frame frame_of_depths(const std::vector<float>& depths) {
  Frame frame;
  frame.resize(int(depths.size()), 1);
  for (std::size_t i = 0; i < depths.size(); ++i) {
    frame.depth[i] = depths[i];
    frame.hit[i] = depths[i] > 0;
  }
  return frame;
}

}  // namespace

TEST_CASE("Depth span: a sphere filling the view spans t from distance - radius to the corners' t", "[render][depth]") {
  const Frame frame = sphere_filling_the_view();
  const std::optional<DepthSpan> span = hit_depth_span(frame);
  REQUIRE(span);
  CHECK(span->nearest == Approx(7.0).epsilon(1e-6));
  CHECK(span->farthest == Approx(corner_t()).epsilon(1e-6));
  CHECK(span->farthest > 7.05);  // the corners are truly farther, not the same t
}

TEST_CASE("Depth span: auto shows the nearest hit black and the farthest white", "[render][depth]") {
  const Frame frame = sphere_filling_the_view();
  DepthRange automatic;
  automatic.automatic = true;
  const DepthRange in_use = depth_range_in_use(automatic, hit_depth_span(frame));
  CHECK(in_use.near_t == Approx(7.0).epsilon(1e-6));
  CHECK(in_use.far_t == Approx(corner_t()).epsilon(1e-6));
  const std::vector<std::uint8_t> rgb = to_rgb8(frame, ImageMode::kDepth, automatic);
  const auto grey_at = [&](int x, int row_from_top) {
    return int(rgb[(std::size_t(row_from_top) * kSpanWidth + x) * 3]);
  };
  CHECK(grey_at(20, 15) == 0);    // the centre: the nearest hit
  CHECK(grey_at(0, 0) == 255);    // a corner: the farthest
  CHECK(grey_at(40, 30) == 255);  // and the opposite one, by symmetry
  CHECK(grey_at(20, 0) > 0);      // the middle of the top edge lies between
  CHECK(grey_at(20, 0) < 255);
  // The course's fixed range would show all of it (t from 7 to 7.3) near the middle grey.
  const std::vector<std::uint8_t> fixed = to_rgb8(frame, ImageMode::kDepth, DepthRange{});
  CHECK(int(fixed[(15 * std::size_t(kSpanWidth) + 20) * 3]) == int(std::lround((7.0 - 5) / 4 * 255)));
}

TEST_CASE("Depth span: with one t every hit is white, with none the requested range stays", "[render][depth]") {
  DepthRange automatic;
  automatic.automatic = true;
  const Frame one_t = frame_of_depths({0, 4.5f, 4.5f, 0});
  const DepthRange single = depth_range_in_use(automatic, hit_depth_span(one_t));
  CHECK(single.far_t == 4.5);
  CHECK(single.near_t == 3.5);
  const std::vector<std::uint8_t> rgb = to_rgb8(one_t, ImageMode::kDepth, automatic);
  CHECK(rgb == std::vector<std::uint8_t>{0, 0, 0, 255, 255, 255, 255, 255, 255, 0, 0, 0});

  // So large a t that t - 1 is t again: the next double below it is black.
  const DepthRange huge = depth_range_in_use(automatic, DepthSpan{1e30f, 1e30f});
  CHECK(huge.near_t < huge.far_t);

  const Frame nothing = frame_of_depths({0, 0});
  CHECK_FALSE(hit_depth_span(nothing));
  const DepthRange kept = depth_range_in_use(automatic, hit_depth_span(nothing));
  CHECK(kept.near_t == 5.0);
  CHECK(kept.far_t == 9.0);
}

TEST_CASE("Depth span: a fixed range is used as asked, whatever the frame holds", "[render][depth]") {
  const DepthRange fixed{1.0, 2.0};
  const DepthRange in_use = depth_range_in_use(fixed, DepthSpan{7, 8});
  CHECK(in_use.near_t == 1.0);
  CHECK(in_use.far_t == 2.0);
}

TEST_CASE("Depth span: the overlay's text names the range and whether it is auto's", "[render][depth]") {
  CHECK(depth_range_text(DepthRange{}, false, true) == "depth: t 5 to 9");
  CHECK(depth_range_text(DepthRange{3.2, 11.7, true}, true, true) == "depth: t 3.2 to 11.7 (auto)");
  CHECK(depth_range_text(DepthRange{}, true, false) == "depth: t 5 to 9 (auto: nothing hit)");
}
