#include "render/cost_image.h"

#include <algorithm>
#include <cmath>

namespace raycast {

double LogScale::position(double value) const {
  if (!(value > low)) return 0.0;  // NaN too
  return std::min(1.0, std::log(value / low) / std::log(high / low));
}

std::vector<double> LogScale::ticks() const {
  std::vector<double> ticks;
  for (double tick = low; tick <= high * (1 + 1e-9); tick *= 10) ticks.push_back(tick);
  return ticks;
}

const LogScale& cost_scale(CostView view) { return view == CostView::kTests ? kTestsScale : kTimeScale; }

namespace {

constexpr int kBarSteps = 64;  // colours in the overlay's bar: smooth at any size it is drawn

// "1", "10", "100", "1k", "10k", "100k" for tests; "10 ns" ... "100 us", "1 ms" for times.
std::string tick_label(double value, CostView view) {
  const long long whole = std::llround(value);
  if (view == CostView::kTests) return whole >= 1000 ? std::to_string(whole / 1000) + "k" : std::to_string(whole);
  if (whole >= 1000000) return std::to_string(whole / 1000000) + " ms";
  if (whole >= 1000) return std::to_string(whole / 1000) + " us";
  return std::to_string(whole) + " ns";
}

}  // namespace

ScaleBar cost_scale_bar(CostView view) {
  const LogScale& scale = cost_scale(view);
  ScaleBar bar;
  for (int i = 0; i < kBarSteps; ++i) bar.colours.push_back(turbo((i + 0.5) / kBarSteps));
  for (double tick : scale.ticks()) bar.ticks.emplace_back(float(scale.position(tick)), tick_label(tick, view));
  return bar;
}

double cost_value(const RayCost& cost, CostView view) {
  return view == CostView::kTests ? double(cost.box_tests) + double(cost.shape_tests) : double(cost.ns);
}

std::vector<std::uint8_t> cost_rgb8(const Frame& frame, CostView view) {
  std::vector<std::uint8_t> rgb(std::size_t(frame.width) * frame.height * 3, 0);
  if (frame.cost.size() != std::size_t(frame.width) * frame.height) return rgb;
  const LogScale& scale = cost_scale(view);
  for (int y = 0; y < frame.height; ++y) {
    const int row_from_top = frame.height - 1 - y;
    for (int x = 0; x < frame.width; ++x) {
      const Rgb8 colour = turbo(scale.position(cost_value(frame.cost[frame.index(x, y)], view)));
      std::copy(colour.begin(), colour.end(), &rgb[(std::size_t(row_from_top) * frame.width + x) * 3]);
    }
  }
  return rgb;
}

CostSummary summarize_cost(const Frame& frame) {
  CostSummary summary;
  if (frame.cost.empty()) return summary;
  double box = 0, shape = 0, ns = 0;
  for (const RayCost& cost : frame.cost) {
    box += cost.box_tests;
    shape += cost.shape_tests;
    ns += cost.ns;
    summary.box_tests_max = std::max(summary.box_tests_max, cost.box_tests);
    summary.shape_tests_max = std::max(summary.shape_tests_max, cost.shape_tests);
    summary.tests_max = std::max(summary.tests_max, cost.box_tests + cost.shape_tests);
    summary.ns_max = std::max(summary.ns_max, cost.ns);
  }
  const double count = double(frame.cost.size());
  summary.box_tests_mean = box / count;
  summary.shape_tests_mean = shape / count;
  summary.ns_mean = ns / count;
  return summary;
}

}  // namespace raycast
