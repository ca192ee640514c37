#include "app/overlay_text.h"

#include <cstdio>

namespace raycast {

std::vector<std::string> overlay_lines(const std::string& scene_name, const ViewerState& state, double render_ms,
                                       double rays_per_s, const std::string& status) {
  std::vector<std::string> lines;
  lines.push_back(scene_name);
  // Each setting on its own line, beside the keys that change it.
  lines.push_back("mode  " + image_mode_name(state.mode) + "  [1 2 3, m]");
  lines.push_back("accel " + accel_name(state.accel) + "  [b]");
  char timing[96];
  if (render_ms > 0)
    std::snprintf(timing, sizeof timing, "render %.1f ms, %.2f Mrays/s", render_ms, rays_per_s / 1e6);
  else
    std::snprintf(timing, sizeof timing, "render: not finished yet");
  lines.push_back(timing);
  if (!status.empty()) lines.push_back(status);
  lines.push_back(state.help ? "h: hide the keys" : "h: list the keys");
  return lines;
}

}  // namespace raycast
