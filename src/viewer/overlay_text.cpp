#include "viewer/overlay_text.h"

#include <cstdio>

#include "viewer/key_table.h"

namespace raycast {

std::vector<std::string> overlay_lines(const std::string& scene_name, const ViewerState& state, double render_ms,
                                       double rays_per_s, const std::string& status) {
  std::vector<std::string> lines;
  lines.push_back(scene_name);
  // Each setting on its own line, beside the keys that change it (from the key table).
  lines.push_back("mode  " + image_mode_name(state.mode) + "  [" + keys_for(KeyTopic::kMode) + "]");
  lines.push_back("accel " + accel_name(state.accel) + "  [" + keys_for(KeyTopic::kAccel) + "]");
  char step[96];
  std::snprintf(step, sizeof step, "step  %g per %s  [%s]", state.move_step, keys_for(KeyTopic::kCamera).c_str(),
                keys_for(KeyTopic::kStep).c_str());
  lines.push_back(step);
  char timing[96];
  if (render_ms > 0)
    std::snprintf(timing, sizeof timing, "render %.1f ms (%.0f fps), %.2f Mrays/s", render_ms, 1000.0 / render_ms,
                  rays_per_s / 1e6);
  else
    std::snprintf(timing, sizeof timing, "render: rendering\xe2\x80\xa6");
  lines.push_back(timing);
  if (!status.empty()) lines.push_back(status);
  const std::string help_keys = keys_for(KeyTopic::kHelp);
  lines.push_back(help_keys + (state.help ? ": hide the keys" : ": list the keys"));
  return lines;
}

std::vector<std::string> cost_overlay_lines(const std::string& accel, bool counted, CostView view,
                                            const std::optional<CostSummary>& cost) {
  std::vector<std::string> lines;
  if (!counted) lines.push_back(accel + " does not count its tests: time per ray instead");
  lines.push_back(std::string("cost: ") + cost_scale(view).unit + " (" +
                  (view == CostView::kTests ? "box + shape" : "cycle counter") + "), one log scale for all  [4]");
  char text[160];
  if (cost && view == CostView::kTests)
    std::snprintf(text, sizeof text, "tests per ray: mean %.1f (%.1f box + %.1f shape), max %u",
                  cost->box_tests_mean + cost->shape_tests_mean, cost->box_tests_mean, cost->shape_tests_mean,
                  cost->tests_max);
  else if (cost)
    std::snprintf(text, sizeof text, "ns per ray: mean %.0f, max %.0f", cost->ns_mean, double(cost->ns_max));
  else
    std::snprintf(text, sizeof text, "measuring every ray\xe2\x80\xa6");
  lines.push_back(text);
  return lines;
}

}  // namespace raycast
