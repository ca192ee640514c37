// The cost image: how much work each pixel's ray took, as box tests plus shape tests (what the
// accelerators we wrote count) or as nanoseconds (what every accelerator, Embree too, can be
// timed at), on a log colour scale that is the same for every accelerator, so that switching
// structure shows the same scene getting cheaper or dearer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/scale_bar.h"
#include "render/colour_map.h"
#include "render/frame.h"

namespace raycast {

enum class CostView { kTests, kTime };

// A logarithmic scale from low to high: low and below at 0, high and above at 1.
struct LogScale {
  double low;        // the value at the scale's start (> 0)
  double high;       // the value at its end
  const char* unit;  // what the numbers count, for the colour bar's label

  double position(double value) const;  // in [0, 1]
  std::vector<double> ticks() const;    // the powers of ten from low to high
};

// Box + shape tests per ray: from 1 (one shape, no box) to 100,000, above the linear list on the
// default scene (81,006 shapes, each tested by every ray).
constexpr LogScale kTestsScale{1, 1e5, "tests per ray"};
// Nanoseconds per ray: from 10 (a ray that misses a tree's root) to 1 ms (the linear list on the
// default scene takes about 470 us a ray).
constexpr LogScale kTimeScale{10, 1e6, "ns per ray"};

const LogScale& cost_scale(CostView view);

// The overlay's colour bar for view: the colour map from the scale's low end to its high end,
// and a labelled tick at every power of ten ("1", "10", ... "100k"; "10 ns" ... "1 ms").
ScaleBar cost_scale_bar(CostView view);

// The value a pixel shows in view: its tests, or its nanoseconds.
double cost_value(const RayCost& cost, CostView view);

// The frame's cost in view through Turbo on the view's scale, 8-bit RGB, top row first; every
// pixel is coloured, the background too (a ray that misses still did its box tests). Black
// where the frame has no cost (a pass made without RenderOptions::cost).
std::vector<std::uint8_t> cost_rgb8(const Frame& frame, CostView view);

// The mean and the largest cost per ray of a frame's cost pass (zero without one).
struct CostSummary {
  double box_tests_mean = 0, shape_tests_mean = 0, ns_mean = 0;
  std::uint32_t box_tests_max = 0, shape_tests_max = 0, tests_max = 0;  // tests: box + shape, of one ray
  float ns_max = 0;
};
CostSummary summarize_cost(const Frame& frame);

}  // namespace raycast
