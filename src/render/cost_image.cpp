#include "render/cost_image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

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

constexpr int kBarSteps = 64;           // colours in the overlay's bar: smooth at any size it is drawn
constexpr double kTickCrowding = 0.12;  // a power of ten nearer an end of the bar than this is not labelled
constexpr double kNoiseShare = 0.001;   // the slowest rays' share taken for the machine's noise

// The frame's own scale from low to high, widened where the frame holds one cost only (a log
// scale needs two ends).
LogScale frame_scale(double low, double high, const char* unit) {
  low = std::max(1.0, low);
  return LogScale{low, std::max(high, low * 2), unit};
}

}  // namespace

CostColours cost_colours(CostView view, CostScaleKind kind, const CostSummary* summary) {
  const double none = std::numeric_limits<double>::infinity();
  if (!summary) return CostColours{cost_scale(view), none};
  if (view == CostView::kTests) {
    if (kind == CostScaleKind::kFixed) return CostColours{kTestsScale, none};
    return CostColours{frame_scale(summary->tests_min, summary->tests_max, kTestsScale.unit), none};
  }
  const double clamp_at = summary->ns_p999;
  if (kind == CostScaleKind::kFixed) return CostColours{kTimeScale, clamp_at};
  return CostColours{frame_scale(summary->ns_min, clamp_at, kTimeScale.unit), clamp_at};
}

std::string cost_value_text(double value, CostView view) {
  char text[32];
  if (view == CostView::kTests) {
    if (value < 1000)
      std::snprintf(text, sizeof text, "%.0f", value);
    else if (value < 1e6)
      std::snprintf(text, sizeof text, "%.3gk", value / 1e3);
    else
      std::snprintf(text, sizeof text, "%.3gM", value / 1e6);
  } else if (value < 1000) {
    std::snprintf(text, sizeof text, "%.0f ns", value);
  } else if (value < 1e6) {
    std::snprintf(text, sizeof text, "%.3g us", value / 1e3);
  } else {
    std::snprintf(text, sizeof text, "%.3g ms", value / 1e6);
  }
  return text;
}

ScaleBar cost_scale_bar(CostView view, const CostColours& colours) {
  const LogScale& scale = colours.scale;
  ScaleBar bar;
  for (int i = 0; i < kBarSteps; ++i) bar.colours.push_back(turbo((i + 0.5) / kBarSteps));
  bar.ticks.emplace_back(0.0f, cost_value_text(scale.low, view));
  for (double tick = std::pow(10.0, std::floor(std::log10(scale.low)) + 1); tick < scale.high; tick *= 10) {
    const double position = scale.position(tick);
    if (position >= kTickCrowding && position <= 1 - kTickCrowding)
      bar.ticks.emplace_back(float(position), cost_value_text(tick, view));
  }
  bar.ticks.emplace_back(1.0f, cost_value_text(scale.high, view));
  return bar;
}

ScaleBar cost_scale_bar(CostView view) {
  return cost_scale_bar(view, cost_colours(view, CostScaleKind::kFixed, nullptr));
}

double cost_value(const RayCost& cost, CostView view) {
  return view == CostView::kTests ? double(cost.box_tests) + double(cost.shape_tests) : double(cost.ns);
}

std::vector<std::uint8_t> cost_rgb8(const Frame& frame, CostView view, const CostColours& colours) {
  std::vector<std::uint8_t> rgb(std::size_t(frame.width) * frame.height * 3, 0);
  if (frame.cost.size() != std::size_t(frame.width) * frame.height) return rgb;
  for (int y = 0; y < frame.height; ++y) {
    const int row_from_top = frame.height - 1 - y;
    for (int x = 0; x < frame.width; ++x) {
      const double value = std::min(cost_value(frame.cost[frame.index(x, y)], view), colours.clamp_at);
      const Rgb8 colour = turbo(colours.scale.position(value));
      std::copy(colour.begin(), colour.end(), &rgb[(std::size_t(row_from_top) * frame.width + x) * 3]);
    }
  }
  return rgb;
}

std::vector<std::uint8_t> cost_rgb8(const Frame& frame, CostView view) {
  return cost_rgb8(frame, view, cost_colours(view, CostScaleKind::kFixed, nullptr));
}

CostSummary summarize_cost(const Frame& frame) {
  CostSummary summary;
  if (frame.cost.empty()) return summary;
  double box = 0, shape = 0, ns = 0;
  summary.tests_min = std::numeric_limits<std::uint32_t>::max();
  summary.ns_min = std::numeric_limits<float>::infinity();
  std::vector<float> times;
  times.reserve(frame.cost.size());
  for (const RayCost& cost : frame.cost) {
    box += cost.box_tests;
    shape += cost.shape_tests;
    ns += cost.ns;
    times.push_back(cost.ns);
    summary.box_tests_max = std::max(summary.box_tests_max, cost.box_tests);
    summary.shape_tests_max = std::max(summary.shape_tests_max, cost.shape_tests);
    summary.tests_max = std::max(summary.tests_max, cost.box_tests + cost.shape_tests);
    summary.tests_min = std::min(summary.tests_min, cost.box_tests + cost.shape_tests);
    summary.ns_max = std::max(summary.ns_max, cost.ns);
    summary.ns_min = std::min(summary.ns_min, cost.ns);
  }
  const double count = double(frame.cost.size());
  summary.box_tests_mean = box / count;
  summary.shape_tests_mean = shape / count;
  summary.ns_mean = ns / count;
  // The slowest 0.1% of rays are above it (the nearest rank: one of the frame's own times).
  const auto rank = times.begin() + std::ptrdiff_t(std::ceil((1 - kNoiseShare) * count) - 1);
  std::nth_element(times.begin(), rank, times.end());
  summary.ns_p999 = *rank;
  return summary;
}

}  // namespace raycast
