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

// The mean, the smallest and the largest cost per ray of a frame's cost pass (zero without
// one), and the time below which 99.9% of its rays took: a ray's time also counts the machine's
// noise (an interrupt, a page fault), which lands on a few rays as a thousandfold.
struct CostSummary {
  double box_tests_mean = 0, shape_tests_mean = 0, ns_mean = 0;
  std::uint32_t box_tests_max = 0, shape_tests_max = 0, tests_max = 0;  // tests: box + shape, of one ray
  std::uint32_t tests_min = 0;
  float ns_max = 0, ns_min = 0;
  float ns_p999 = 0;  // the 99.9th percentile of the time per ray
};
CostSummary summarize_cost(const Frame& frame);

// Which scale the cost image uses: its view's fixed one, the same for every accelerator (so
// that `b` shows the same scene getting cheaper or dearer), or this frame's own, from its
// smallest cost to its largest, which spreads a cheap frame over all the colours.
enum class CostScaleKind { kFixed, kFrame };

// How a frame's costs become colours: a log scale, and the cost above which every cost is
// shown as that cost (infinity: none).
struct CostColours {
  LogScale scale;
  double clamp_at;
};

// The colours of view on kind's scale for a frame summary describes (none: the fixed scale,
// unclamped, as until a cost pass has ended). Times are clamped at the frame's 99.9th
// percentile on either scale, so that the machine's noise does not speckle the picture; the
// frame's own time scale ends there.
CostColours cost_colours(CostView view, CostScaleKind kind, const CostSummary* summary);

// The overlay's colour bar for colours: the colour map from the scale's low end to its high
// end, a labelled tick at each end and at every power of ten between that is not crowding an
// end ("1", "10", ... "100k"; "10 ns" ... "1 ms").
ScaleBar cost_scale_bar(CostView view, const CostColours& colours);
ScaleBar cost_scale_bar(CostView view);  // on the fixed scale

// A cost as the overlay writes it: tests as "423" or "1.2k", times in ns, us or ms ("4.67 ms").
std::string cost_value_text(double value, CostView view);

// The value a pixel shows in view: its tests, or its nanoseconds.
double cost_value(const RayCost& cost, CostView view);

// The frame's cost in view through Turbo on colours' scale, 8-bit RGB, top row first; every
// pixel is coloured, the background too (a ray that misses still did its box tests). Black
// where the frame has no cost (a pass made without RenderOptions::cost).
std::vector<std::uint8_t> cost_rgb8(const Frame& frame, CostView view, const CostColours& colours);
std::vector<std::uint8_t> cost_rgb8(const Frame& frame, CostView view);  // on the fixed scale, unclamped

}  // namespace raycast
