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
std::vector<std::string> overlay_lines(const std::string& scene_name, const ViewerState& state, double render_ms,
                                       double rays_per_s, const std::string& status);

// The lines about the cost image, under the colour bar's scale: what it shows; for an
// accelerator that cannot count (Embree), that it shows time instead; and the frame's mean and
// largest tests (or ns) per ray, or that the pass measuring them is still running.
std::vector<std::string> cost_overlay_lines(const std::string& accel, bool counted, CostView view,
                                            const std::optional<CostSummary>& cost);

}  // namespace raycast
