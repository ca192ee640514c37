#include "viewer/overlay_text.h"

#include <cstdio>

#include "viewer/key_table.h"

namespace raycast {
namespace {

constexpr double kNoiseFactor = 2;  // a slowest ray this many times the 99.9th percentile: noise

}  // namespace

std::vector<std::string> overlay_lines(const std::string& scene_name, const ViewerState& state, double render_ms,
                                       double rays_per_s, const std::string& status, double cost_pass_ms) {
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
  else if (cost_pass_ms > 0)
    std::snprintf(timing, sizeof timing, "render: not timed yet (only a cost pass, %.0f ms)", cost_pass_ms);
  else
    std::snprintf(timing, sizeof timing, "render: rendering\xe2\x80\xa6");
  lines.push_back(timing);
  if (!status.empty()) lines.push_back(status);
  const std::string help_keys = keys_for(KeyTopic::kHelp);
  lines.push_back(help_keys + (state.help ? ": hide the keys" : ": list the keys"));
  return lines;
}

std::string cost_pass_line(double cost_pass_ms) {
  char text[96];
  std::snprintf(text, sizeof text, "cost pass %.0f ms (%.1f fps): timing each ray slows it", cost_pass_ms,
                cost_pass_ms > 0 ? 1000.0 / cost_pass_ms : 0.0);
  return text;
}

std::vector<std::string> cost_overlay_lines(const std::string& accel, bool counted, CostView view, CostScaleKind kind,
                                            const CostColours& colours, const std::optional<CostSummary>& cost) {
  std::vector<std::string> lines;
  if (!counted) lines.push_back(accel + " does not count its tests: time per ray instead");
  const std::string scale =
      cost_value_text(colours.scale.low, view) + " to " + cost_value_text(colours.scale.high, view);
  // "fixed": the same for every accelerator; the frame's own needs the frame measured first.
  lines.push_back(std::string(view == CostView::kTests ? "tests per ray, box + shape" : "time per ray (cycles)") +
                  ": log " + scale + (kind == CostScaleKind::kFixed || !cost ? ", fixed" : ", this frame's") +
                  "  [4, " + keys_for(KeyTopic::kCostScale) + "]");
  char text[160];
  if (cost && view == CostView::kTests) {
    std::snprintf(text, sizeof text, "tests per ray: mean %.1f (%.1f box + %.1f shape), max %u",
                  cost->box_tests_mean + cost->shape_tests_mean, cost->box_tests_mean, cost->shape_tests_mean,
                  cost->tests_max);
    lines.push_back(text);
  } else if (cost) {
    std::string line =
        "time per ray: mean " + cost_value_text(cost->ns_mean, view) + ", max " + cost_value_text(cost->ns_max, view);
    // The slowest rays, a thousandfold slower than their neighbours, are the machine's noise.
    if (cost->ns_max > kNoiseFactor * cost->ns_p999)
      line += ", noisy: clamped at " + cost_value_text(cost->ns_p999, view);
    lines.push_back(line);
  } else {
    lines.push_back("measuring every ray\xe2\x80\xa6");
  }
  return lines;
}

}  // namespace raycast
