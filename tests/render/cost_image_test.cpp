// The cost pass and its image: counts checked against cases counted by hand, the same pictures
// as the normal pass, and the colour scale's positions worked out by hand.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "accel/accel_kinds.h"
#include "render/colour_map.h"
#include "render/cost_image.h"
#include "render/renderer.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

// n spheres of radius 0.4 side by side on the x axis, seen from z = 10 by a camera whose view
// (half-height 0.5 at distance 1: 5 units at the spheres) holds them all and some background.
Scene row_of_spheres(int n) {
  std::ostringstream text;
  text << "screen 32 24\ncamera 0 0 10 0.5\nbrdf 0.5 0.5 0.5 0 0 0 1\n";
  for (int i = 0; i < n; ++i) text << "sphere " << (i - (n - 1) / 2.0) << " 0 0 0.4\n";
  return load_text("cost_row_" + std::to_string(n), text.str());
}

Frame cost_frame(const Scene& scene, AccelKind kind) {
  const auto accelerator = make_accelerator(kind, scene.shapes);
  Frame frame;
  RenderOptions options;
  options.cost = true;
  options.threads = 2;
  render(scene, scene.camera, *accelerator, scene.width, scene.height, frame, options);
  return frame;
}

}  // namespace

TEST_CASE("Cost: one sphere and the linear list make exactly 1 shape test and 0 box tests at every pixel",
          "[render][cost]") {
  const Frame frame = cost_frame(row_of_spheres(1), AccelKind::kLinear);
  REQUIRE(frame.cost.size() == std::size_t(32 * 24));
  REQUIRE(frame.cost_counted);
  for (const RayCost& cost : frame.cost) {
    REQUIRE(cost.shape_tests == 1);
    REQUIRE(cost.box_tests == 0);
    REQUIRE(cost.ns > 0);
  }
}

TEST_CASE("Cost: N shapes and the linear list make N shape tests at every pixel", "[render][cost]") {
  for (int n : {2, 7, 30}) {
    INFO(n << " spheres");
    const Frame frame = cost_frame(row_of_spheres(n), AccelKind::kLinear);
    for (const RayCost& cost : frame.cost) {
      REQUIRE(cost.shape_tests == std::uint32_t(n));
      REQUIRE(cost.box_tests == 0);
    }
    const CostSummary summary = summarize_cost(frame);
    CHECK(summary.shape_tests_mean == n);
    CHECK(summary.shape_tests_max == std::uint32_t(n));
    CHECK(summary.tests_max == std::uint32_t(n));
    CHECK(summary.box_tests_max == 0);
  }
}

TEST_CASE("Cost: a tree's pixels off the scene's box make exactly 1 box test, and the others more", "[render][cost]") {
  // The spheres span y in [-0.4, 0.4]; at the spheres the view reaches y = +-5, so the top and
  // bottom rows' rays pass far outside the root box.
  const Scene scene = row_of_spheres(7);
  for (AccelKind kind : {AccelKind::kKdBvh, AccelKind::kBvh}) {
    INFO(accel_name(kind));
    const Frame frame = cost_frame(scene, kind);
    REQUIRE(frame.cost_counted);
    for (int y : {0, frame.height - 1})
      for (int x = 0; x < frame.width; ++x) {
        const RayCost& cost = frame.cost[frame.index(x, y)];
        REQUIRE(cost.box_tests == 1);
        REQUIRE(cost.shape_tests == 0);
      }
    const std::size_t middle = frame.index(frame.width / 2, frame.height / 2);  // on the middle sphere
    REQUIRE(frame.hit[middle]);
    CHECK(frame.cost[middle].box_tests > 1);
    CHECK(frame.cost[middle].shape_tests >= 1);
    CHECK(frame.cost[middle].shape_tests < 7);
  }
}

TEST_CASE("Cost: the cost pass gives the normal pass's images, and Embree's is timed but not counted",
          "[render][cost]") {
  const Scene scene = row_of_spheres(7);
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const auto accelerator = info.make(scene.shapes);
    Frame normal, measured;
    render(scene, scene.camera, *accelerator, 32, 24, normal);
    RenderOptions options;
    options.cost = true;
    render(scene, scene.camera, *accelerator, 32, 24, measured, options);
    CHECK(normal.cost.empty());
    CHECK(measured.depth == normal.depth);
    CHECK(measured.diffuse == normal.diffuse);
    CHECK(measured.normal == normal.normal);
    CHECK(measured.cost_counted == accelerator->counts_tests());
    double ns = 0;
    for (const RayCost& cost : measured.cost) ns += cost.ns;
    CHECK(ns > 0);
  }
}

TEST_CASE("Cost: the log scales put their ends at 0 and 1 and a decade at each fifth", "[render][cost]") {
  CHECK(kTestsScale.position(1) == 0);
  CHECK(kTestsScale.position(0) == 0);  // a pixel with no test at all
  CHECK(kTestsScale.position(1e5) == 1);
  CHECK(kTestsScale.position(1e7) == 1);  // clamped
  CHECK(kTestsScale.position(1000) == Approx(0.6));
  CHECK(kTestsScale.position(std::sqrt(10.0) * 100) == Approx(0.5));
  CHECK(kTimeScale.position(10) == 0);
  CHECK(kTimeScale.position(1e4) == Approx(0.6));
  CHECK(kTestsScale.position(std::nan("")) == 0);
  CHECK(kTestsScale.ticks() == std::vector<double>{1, 10, 100, 1000, 1e4, 1e5});
  CHECK(kTimeScale.ticks().size() == 6);
}

TEST_CASE("Cost: the cost image colours every pixel by the table, the background too", "[render][cost]") {
  Frame frame;
  frame.resize(3, 1, /*with_cost=*/true);
  frame.cost[0] = RayCost{0, 1, 20};         // 1 test: the scale's start
  frame.cost[1] = RayCost{300, 16, 0};       // 316 tests: about the middle
  frame.cost[2] = RayCost{0, 100000, 1e6f};  // the scale's end
  const std::vector<std::uint8_t> tests = cost_rgb8(frame, CostView::kTests);
  const auto pixel = [](const std::vector<std::uint8_t>& rgb, int x) {
    return Rgb8{rgb[std::size_t(3 * x)], rgb[std::size_t(3 * x + 1)], rgb[std::size_t(3 * x + 2)]};
  };
  CHECK(pixel(tests, 0) == kTurbo[0]);
  CHECK(pixel(tests, 1) == kTurbo[127]);  // log(316) / log(1e5) = 0.49995: entry 127.49, rounded
  CHECK(pixel(tests, 2) == kTurbo[255]);
  const std::vector<std::uint8_t> time = cost_rgb8(frame, CostView::kTime);
  CHECK(pixel(time, 0) == kTurbo[std::size_t(std::lround(std::log10(2.0) / 5 * 255))]);  // 20 ns
  CHECK(pixel(time, 1) == kTurbo[0]);
  CHECK(pixel(time, 2) == kTurbo[255]);
  // A frame without a cost pass has nothing to show: black.
  Frame plain;
  plain.resize(2, 2);
  CHECK(cost_rgb8(plain, CostView::kTests) == std::vector<std::uint8_t>(12, 0));
}

TEST_CASE("Colour map: every entry is Turbo's polynomial at i / 255, rounded", "[render][cost]") {
  // Google's published approximation, written out again here from its coefficients.
  const auto channel = [](double x, const double(&c)[6]) {
    const double value = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5]))));
    return std::clamp(std::lround(value * 255), 0L, 255L);
  };
  const double red[6] = {0.13572138, 4.61539260, -42.66032258, 132.13108234, -152.94239396, 59.28637943};
  const double green[6] = {0.09140261, 2.19418839, 4.84296658, -14.18503333, 4.27729857, 2.82956604};
  const double blue[6] = {0.10667330, 12.64194608, -60.58204836, 110.36276771, -89.90310912, 27.34824973};
  for (int i = 0; i < kColourMapSize; ++i) {
    INFO("entry " << i);
    const double x = i / 255.0;
    CHECK(std::abs(long(kTurbo[i][0]) - channel(x, red)) <= 1);
    CHECK(std::abs(long(kTurbo[i][1]) - channel(x, green)) <= 1);
    CHECK(std::abs(long(kTurbo[i][2]) - channel(x, blue)) <= 1);
  }
  // Blue near the low end, dark red at the high end, a bright middle: a map that reads.
  CHECK(kTurbo[16][2] > kTurbo[16][0]);
  CHECK(kTurbo[255][0] > kTurbo[255][2]);
  CHECK(int(kTurbo[128][1]) > 200);
  CHECK(turbo(-1) == kTurbo[0]);
  CHECK(turbo(2) == kTurbo[255]);
}

TEST_CASE("Cost: the overlay's colour bar runs through the map with a labelled tick at each power of ten",
          "[render][cost]") {
  const ScaleBar tests = cost_scale_bar(CostView::kTests);
  REQUIRE(tests.colours.size() == 64);
  CHECK(tests.colours.front() == turbo(0.5 / 64));
  CHECK(tests.colours.back() == turbo(63.5 / 64));
  REQUIRE(tests.ticks.size() == 6);
  CHECK(tests.ticks[0] == std::pair<float, std::string>{0.0f, "1"});
  CHECK(tests.ticks[2].first == Approx(0.4));
  CHECK(tests.ticks[2].second == "100");
  CHECK(tests.ticks[3].second == "1k");
  CHECK(tests.ticks[5] == std::pair<float, std::string>{1.0f, "100k"});
  const ScaleBar time = cost_scale_bar(CostView::kTime);
  std::vector<std::string> labels;
  for (const auto& tick : time.ticks) labels.push_back(tick.second);
  CHECK(labels == std::vector<std::string>{"10 ns", "100 ns", "1 us", "10 us", "100 us", "1 ms"});
}

TEST_CASE("Cost: the summary's fewest tests, fastest ray and the time 99.9% of the rays stay under", "[render][cost]") {
  Frame frame;
  frame.resize(100, 10, /*with_cost=*/true);
  for (std::size_t i = 0; i < frame.cost.size(); ++i)
    frame.cost[i] = RayCost{std::uint32_t(i % 10), 5, i == 7 ? 4.5e6f : 100.0f + float(i % 3)};
  const CostSummary summary = summarize_cost(frame);
  CHECK(summary.tests_min == 5);
  CHECK(summary.tests_max == 14);
  CHECK(summary.ns_min == 100);
  CHECK(summary.ns_max == 4.5e6f);
  // 1000 rays: the 999th fastest (nearest rank) is one of the 102 ns rays; the one slow ray is noise.
  CHECK(summary.ns_p999 == 102);
}

TEST_CASE(
    "Cost: the frame's own scale runs from its fewest tests to its most, and times clamp at the 99.9th "
    "percentile on either scale",
    "[render][cost]") {
  CostSummary summary;
  summary.tests_min = 17;
  summary.tests_max = 423;
  summary.ns_min = 50;
  summary.ns_p999 = 2100;
  const CostColours fixed_tests = cost_colours(CostView::kTests, CostScaleKind::kFixed, &summary);
  CHECK((fixed_tests.scale.low == 1 && fixed_tests.scale.high == 1e5 && std::isinf(fixed_tests.clamp_at)));
  const CostColours own_tests = cost_colours(CostView::kTests, CostScaleKind::kFrame, &summary);
  CHECK((own_tests.scale.low == 17 && own_tests.scale.high == 423));
  const CostColours fixed_time = cost_colours(CostView::kTime, CostScaleKind::kFixed, &summary);
  CHECK((fixed_time.scale.low == 10 && fixed_time.scale.high == 1e6 && fixed_time.clamp_at == 2100));
  const CostColours own_time = cost_colours(CostView::kTime, CostScaleKind::kFrame, &summary);
  CHECK((own_time.scale.low == 50 && own_time.scale.high == 2100 && own_time.clamp_at == 2100));
  // No summary yet: the fixed scale, unclamped, whichever was chosen.
  CHECK(std::isinf(cost_colours(CostView::kTime, CostScaleKind::kFrame, nullptr).clamp_at));

  // A ray slower than the clamp shows as the clamp: the 4.5 ms ray as 2.1 us on the fixed scale.
  Frame frame;
  frame.resize(2, 1, /*with_cost=*/true);
  frame.cost[0] = RayCost{0, 1, 4.5e6f};
  frame.cost[1] = RayCost{0, 1, 2100};
  const std::vector<std::uint8_t> time = cost_rgb8(frame, CostView::kTime, fixed_time);
  CHECK(std::equal(time.begin(), time.begin() + 3, time.begin() + 3));
  const Rgb8 expected = kTurbo[std::size_t(std::lround(std::log10(2100.0 / 10) / 5 * 255))];
  CHECK(std::equal(expected.begin(), expected.end(), time.begin()));

  // The bar of the frame's own scale: its ends and the power of ten between them.
  std::vector<std::string> labels;
  for (const auto& tick : cost_scale_bar(CostView::kTests, own_tests).ticks) labels.push_back(tick.second);
  CHECK(labels == std::vector<std::string>{"17", "100", "423"});
}

TEST_CASE("Cost: costs are written in tests, ns, us and ms, never as a raw count of nanoseconds", "[render][cost]") {
  CHECK(cost_value_text(423, CostView::kTests) == "423");
  CHECK(cost_value_text(1234, CostView::kTests) == "1.23k");
  CHECK(cost_value_text(1e5, CostView::kTests) == "100k");
  CHECK(cost_value_text(850, CostView::kTime) == "850 ns");
  CHECK(cost_value_text(2100, CostView::kTime) == "2.1 us");
  CHECK(cost_value_text(4667973, CostView::kTime) == "4.67 ms");
}
