// What a timing will take, known before its first timed pass: each structure's build (measured)
// and its full frame extrapolated from a sample of the frame's pixels traced with it. One
// structure's frame says nothing of another's: on a big scene the linear list is a thousand
// times slower than the trees, so each is sampled.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "accel/accel_kinds.h"
#include "scene/scene.h"

namespace raycast {

// The sample is every kSampleStep-th pixel of every kSampleStep-th row: 1/64 of the frame,
// which costs the slowest structure 1/(64 * passes) of its passes. The linear list tests every
// shape for every ray, so its sample's pace is its frame's (testscene.scn at 160x120: 21 s
// expected, 21 s taken). A tree's sample rays lie 8 pixels apart and share fewer cached nodes
// than a frame's neighbours do, so its estimate runs high (up to 2.5 times on the bunny), which
// matters little beside the list's.
constexpr int kSampleStep = 8;

struct AccelEstimate {
  AccelKind kind = AccelKind::kLinear;
  double build_ms = 0;   // building the structure, measured
  double sample_ms = 0;  // tracing the sample, measured
  double frame_ms = 0;   // one full pass, extrapolated from the sample
  bool skipped = false;  // left out of the passes (TimingOptions::skip): only built and sampled
};

struct TimingEstimate {
  int passes = 0;                           // timed passes of each structure
  int sample_width = 0, sample_height = 0;  // the sample's columns and rows, pixels
  std::vector<AccelEstimate> accels;        // in accel_table() order; those sampled

  int sample_pixels() const { return sample_width * sample_height; }
  const AccelEstimate* find(AccelKind kind) const;  // null if kind was not sampled
  // Its build, its sample and its passes: what it would take timed, skipped or not.
  double planned_ms(const AccelEstimate& accel) const;
  double accel_ms(const AccelEstimate& accel) const;  // planned_ms, without the passes of a skipped one
  double total_ms() const;                            // the whole timing: every accel_ms
};

// The sample's columns (or rows) of an image pixels wide (or high): every kSampleStep-th one.
int sample_extent(int pixels);

// Traces the sample of a width x height frame on the calling thread (the rays only: shading
// and storing a pixel cost little beside finding its hit). Returns its milliseconds, or
// nothing if cancel became true first.
std::optional<double> trace_sample_ms(const Scene& scene, const Accelerator& accelerator, int width, int height,
                                      const std::atomic<bool>* cancel);

// A full frame's milliseconds on threads threads, from a sample's: per pixel as the sample,
// the rows shared out evenly.
double frame_ms_from_sample(double sample_ms, int width, int height, int threads);

// "expected about 42 s: linear 38 s, kdbvh 1.5 s, ... (each: build and 5 passes)"; the
// skipped kinds are not listed.
std::string estimate_line(const TimingEstimate& estimate);

}  // namespace raycast
