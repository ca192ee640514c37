// What the ray inspector draws over the dimmed picture, as plain data for the display: the
// walk's steps up to the one shown, as lines in world space (projected later by the camera, as
// v's boxes are), one set per colour; and the overlay's lines about the walk.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/line_set.h"
#include "render/ray_inspection.h"

namespace raycast {

constexpr float kInspectedPictureBrightness = 0.4f;  // the picture under the inspector's lines, dimmed to this
constexpr double kHitMarkShare = 1.0 / 200;          // the hit's cross: this share of the scene's diagonal a side
constexpr double kNormalShare = 1.0 / 50;            // the hit's normal: this share of the scene's diagonal long

// The inspector's line sets, in the order they are drawn (the later over the earlier).
enum class InspectionLines {
  kOpenedBoxes,    // green: boxes the ray entered and whose children were tested
  kSkippedBoxes,   // orange: boxes it entered, passed over because the best hit was nearer
  kMissedBoxes,    // red: boxes it does not enter
  kMissedShapes,   // grey: shapes tested that the ray does not hit, by their bounding boxes
  kFartherShapes,  // magenta: shapes it hits, but not nearer than the best so far
  kBestShapes,     // cyan: shapes that became the best hit when tested
  kRay,            // white: the ray, from the eye to the best hit so far
  kHitMark,        // yellow: a cross at the best hit so far, and its normal
  kCurrentStep,    // white: the box or shape of the step shown
};
constexpr std::size_t kInspectionLineSets = 9;

// The colour each set is drawn in, RGB 0..1, in InspectionLines' order.
const std::array<std::array<float, 3>, kInspectionLineSets>& inspection_colours();

// The lines of inspection's steps shown[0 .. position] (indices into its walk's steps), with
// marks sized for the box around every shape of scene, scene_box. Only the steps shown are
// drawn: the linear list's shapes that the ray hits, never its tens of thousands of misses. A
// walk whose steps are unknown (Embree) draws only the ray and its hit. Not projected yet.
std::vector<LineSet> inspection_lines(const Scene& scene, const PixelInspection& inspection,
                                      const std::vector<std::size_t>& shown, std::size_t position,
                                      const Box3& scene_box);

// The overlay's lines: the walk's summary, "step K of N: ..." and the keys.
std::vector<std::string> inspection_overlay_lines(const Scene& scene, const PixelInspection& inspection,
                                                  const std::vector<std::size_t>& shown, std::size_t position);

}  // namespace raycast
