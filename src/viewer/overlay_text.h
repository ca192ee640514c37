// The lines of the on-screen overlay, shared by the window and --headless --overlay.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/cost_image.h"
#include "viewer/viewer_state.h"

namespace raycast {

// Scene name, the image mode and accelerator beside the keys that change them, the last
// render's time and speed, status (progress or timing results; nothing when empty) and the
// hint that h lists the keys. The caller appends key_help_lines() when state.help is set.
// render_ms is the last plain render's (0: none yet); cost_pass_ms a cost pass's made since, if
// there is no plain render to give the time of.
std::vector<std::string> overlay_lines(const std::string& scene_name, const ViewerState& state, double render_ms,
                                       double rays_per_s, const std::string& status, double cost_pass_ms = 0);

// The cost pass's time, said apart from the render's: it measures every ray, and is slower.
std::string cost_pass_line(double cost_pass_ms);

// The lines about the cost image, in the strip under the picture: for an accelerator that
// cannot count (Embree), that it shows time instead; what the image shows on which scale
// (colours, from cost_colours), beside the keys that change them; and the frame's mean and
// largest tests (or time) per ray, with the time the colours are clamped at if the slowest rays
// are noise, or that the pass measuring them is still running.
std::vector<std::string> cost_overlay_lines(const std::string& accel, bool counted, CostView view, CostScaleKind kind,
                                            const CostColours& colours, const std::optional<CostSummary>& cost);

}  // namespace raycast
