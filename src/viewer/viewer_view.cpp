// What the controller shows: the picture in the shown mode, the overlay's lines, the cost
// image's scale, v's boxes, the inspector's lines and the title, made from its state for the
// front-ends to draw.
#include <algorithm>
#include <cstdio>
#include <set>

#include "core/time_left.h"
#include "scene/scene_file.h"
#include "viewer/inspection_drawing.h"
#include "viewer/key_table.h"
#include "viewer/overlay_text.h"
#include "viewer/viewer.h"

namespace raycast {

ViewerView Viewer::view() {
  ViewerView view;
  view.width = input_.window_width;
  view.picture_height = input_.window_height;
  view.height = input_.window_height + strip_height();
  view.drawable = !input_.window_too_big;
  view.title = title();
  guarded("composing the window's picture", [&] {
    if (results_.image_stale) {
      ByteImage image =
          jobs_.render.snapshot(state_.mode, settings_.depth_range, shown_cost_view(), shown_cost_colours());
      if (image.width > 0) {  // nothing to show before the first pass has started
        results_.image = std::move(image);
        // Once per new picture, not per view: it reads every pixel.
        if (state_.mode == ImageMode::kDepth) results_.image_depth_span = jobs_.render.shown_depth_span();
        ++results_.image_version;
        results_.image_stale = false;
      }
    }
    if (results_.image.width > 0) view.image = &results_.image;
    view.image_version = results_.image_version;
    std::string boxes_line;
    view.boxes = boxes_to_draw(boxes_line);
    std::vector<std::string> inspect_lines;
    view.inspection = inspection_to_draw(inspect_lines);
    if (state_.inspecting) view.picture_brightness = kInspectedPictureBrightness;
    if (state_.overlay) add_overlay(view, boxes_line, inspect_lines);
  });
  return view;
}

// The overlay's lines, laid out for the window: the settings top left, the key list under them
// (or alone, in pages), the cost view's bar and lines in the strip under the picture.
void Viewer::add_overlay(ViewerView& view, const std::string& boxes_line,
                         const std::vector<std::string>& inspect_lines) {
  // The plain render's time, not the cost pass's, which measures every ray and is slower;
  // after `b`, no time until the new accelerator's frame ends.
  const PassResult* plain =
      results_.last_plain && results_.last_plain->label.accel == state_.accel ? &*results_.last_plain : nullptr;
  const PassResult* cost_pass = current_cost_pass();
  OverlayContent content;
  content.lines =
      overlay_lines(scene_name_, state_, plain ? plain->stats.render_ms : 0, plain ? rays_per_second(plain->stats) : 0,
                    status(), cost_pass ? cost_pass->stats.render_ms : 0);
  // Under the mode line, which it belongs to.
  if (const std::string line = depth_line(); !line.empty()) content.lines.insert(content.lines.begin() + 2, line);
  if (results_.warnings_to_show > 0)
    content.lines.insert(content.lines.begin() + 1,
                         warning_count_text(results_.warnings_to_show) + " (see terminal); any key hides this");
  for (const std::string* note : {&input_.render_size_note, &input_.window_size_note})
    if (!note->empty()) content.lines.insert(content.lines.begin() + 1, *note);
  if (const std::string line = watch_line(); !line.empty()) content.lines.push_back(line);
  if (!boxes_line.empty()) content.lines.push_back(boxes_line);
  content.lines.insert(content.lines.end(), inspect_lines.begin(), inspect_lines.end());
  if (state_.mode == ImageMode::kCost) {
    content.strip_lines = cost_lines();
    if (cost_pass) content.strip_lines.push_back(cost_pass_line(cost_pass->stats.render_ms));
    content.bar = cost_scale_bar(shown_cost_view(), shown_cost_colours());
    view.bar = content.bar;
  }
  if (state_.help) {
    for (const KeyBinding& binding : key_table()) content.help.emplace_back(binding.keys, binding.description);
    for (const MouseBinding& binding : mouse_table()) content.help.emplace_back(binding.gesture, binding.description);
    content.help_page = state_.help_page;
  }
  OverlayFit fit = lay_out_overlay(content, input_.window_width, input_.window_height);
  view.layout = std::move(fit.layout);
  // h steps through the pages this window's size makes.
  state_.help_pages = std::max(1, fit.help_pages);
  state_.help_page = std::min(state_.help_page, state_.help_pages - 1);
  view.overlay = content.lines;
  view.overlay.insert(view.overlay.end(), content.strip_lines.begin(), content.strip_lines.end());
  if (state_.help)
    for (const std::string& line : key_help_lines()) view.overlay.push_back(line);
}

int Viewer::strip_height() const {
  return state_.mode == ImageMode::kCost && state_.overlay ? cost_strip_height(input_.window_width) : 0;
}

// Whether the accelerator in use counts its tests (one not built yet is taken to: it says once built).
bool Viewer::accel_counts() const {
  const auto built = accelerators_.find(state_.accel);
  return built == accelerators_.end() || built->second.structure->counts_tests();
}

CostView Viewer::shown_cost_view() const { return accel_counts() ? state_.cost_view : CostView::kTime; }

// The last cost pass, if it is the shown accelerator's latest full pass.
const PassResult* Viewer::current_cost_pass() const {
  const bool current =
      results_.last_full && results_.last_full->label.accel == state_.accel && results_.last_full->cost;
  return current ? &*results_.last_full : nullptr;
}

CostColours Viewer::shown_cost_colours() const {
  const PassResult* pass = current_cost_pass();
  return cost_colours(shown_cost_view(), state_.cost_scale, pass ? &*pass->cost : nullptr);
}

std::string Viewer::watch_line() const {
  if (!watch_ || !watch_->watching()) return "";
  const std::size_t meshes = std::set<std::string>(scene_->mesh_files.begin(), scene_->mesh_files.end()).size();
  return "watching " + scene_name_ +
         (meshes == 0 ? "" : " and its " + std::to_string(meshes) + (meshes == 1 ? " mesh" : " meshes")) +
         ": a save reloads it";
}

std::vector<std::string> Viewer::cost_lines() const {
  if (state_.mode != ImageMode::kCost) return {};
  const PassResult* pass = current_cost_pass();
  return cost_overlay_lines(accel_name(state_.accel), accel_counts(), shown_cost_view(), state_.cost_scale,
                            shown_cost_colours(), pass ? pass->cost : std::nullopt);
}

std::string Viewer::depth_line() const {
  if (state_.mode != ImageMode::kDepth) return "";
  const std::optional<DepthSpan>& span = results_.image_depth_span;
  return depth_range_text(depth_range_in_use(settings_.depth_range, span), settings_.depth_range.automatic,
                          span.has_value());
}

const LineSet* Viewer::boxes_to_draw(std::string& line) {
  line.clear();
  if (!state_.show_boxes) return nullptr;
  const auto built = accelerators_.find(state_.accel);
  if (built == accelerators_.end()) return nullptr;
  const Accelerator* structure = built->second.structure.get();
  if (structure != results_.boxes_of || state_.box_level != results_.boxes.level) {
    results_.boxes = shown_boxes(*structure, state_.box_level);
    state_.box_level = results_.boxes.level;  // . past the leaves stays at the leaves
    results_.box_line_set = box_lines(results_.boxes.boxes);
    results_.boxes_of = structure;
  }
  line = boxes_line(accel_name(state_.accel), results_.boxes);
  project_lines(results_.box_line_set, state_.camera, input_.window_width, input_.window_height);
  return &results_.box_line_set;
}

namespace {

// "timing 40% (pass 2 kdbvh), 25 s left, about 42 s in all, Esc cancels".
std::string timing_status(const TimingJob& timing) {
  const double fraction = timing.fraction();
  char text[128];
  std::snprintf(text, sizeof text, "timing %d%% (%s)", int(100 * fraction + 1e-9), timing.stage().c_str());
  std::string status = text;
  const std::string left = time_left_text(fraction, timing.elapsed_s());
  if (!left.empty()) status += ", " + left;
  const std::optional<TimingEstimate> estimate = timing.estimate();
  if (estimate) status += ", about " + duration_text(estimate->total_ms() / 1000) + " in all";
  return status + ", Esc cancels" + (estimate ? skipped_notes(*estimate) : "");
}

}  // namespace

std::string Viewer::status() const {
  if (jobs_.timing.running()) return timing_status(jobs_.timing);
  char text[160];
  std::string status;
  // The job may end between any two of these calls, so each answer is checked on its own.
  if (jobs_.scene.reloading()) {
    std::snprintf(text, sizeof text, "reloading %s\xe2\x80\xa6 %.0f s", scene_name_.c_str(), jobs_.scene.elapsed_s());
    status = text;
  } else if (const std::optional<AccelKind> building = jobs_.scene.building()) {
    std::snprintf(text, sizeof text, "building %s\xe2\x80\xa6 %.1f s", accel_name(*building).c_str(),
                  jobs_.scene.elapsed_s());
    status = text;
  }
  if (jobs_.render.running()) {
    const double fraction = double(jobs_.render.rows_done()) / std::max(1, jobs_.render.rows_total());
    status +=
        (status.empty() ? "" : ", ") + progress_text(schedule_.stage() == Stage::kPreviewing ? "preview" : "rendering",
                                                     fraction, jobs_.render.elapsed_s());
  }
  return status.empty() ? results_.message : status;
}

std::string Viewer::title() const {
  std::string title = "raycast \xe2\x80\x94 " + scene_name_ + " \xe2\x80\x94 " + image_mode_name(state_.mode) +
                      " \xe2\x80\x94 " + accel_name(state_.accel) + " \xe2\x80\x94 ";
  char tail[64];
  const PassResult* plain =
      results_.last_plain && results_.last_plain->label.accel == state_.accel ? &*results_.last_plain : nullptr;
  // A frame another accelerator traced (b was just pressed) has no time to give this one.
  if (jobs_.render.running() || schedule_.pass_due() || !results_.last_full ||
      results_.last_full->label.accel != state_.accel)
    std::snprintf(tail, sizeof tail, "rendering %d%%",
                  100 * jobs_.render.rows_done() / std::max(1, jobs_.render.rows_total()));
  else if (plain)  // the plain render's time, also after a cost pass
    std::snprintf(tail, sizeof tail, "%.0f ms, %.0f fps", plain->stats.render_ms,
                  plain->stats.render_ms > 0 ? 1000.0 / plain->stats.render_ms : 0.0);
  else
    std::snprintf(tail, sizeof tail, "cost pass %.0f ms", results_.last_full->stats.render_ms);
  return title + tail;
}

}  // namespace raycast
