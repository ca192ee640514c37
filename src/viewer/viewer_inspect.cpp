// The controller's ray inspector: a click or inspect() picks an image pixel, whose ray is
// walked on the window's thread through the structure in use, for the camera and size of the
// last full pass: again whenever a pass of another view ends or `b` changes the structure, so
// that the drawing matches the picture. Never waits for a job: a structure still being built
// is said in the overlay and walked once it is ready.
#include <algorithm>
#include <cstdio>
#include <utility>

#include "viewer/box_lines.h"
#include "viewer/inspection_drawing.h"
#include "viewer/key_table.h"
#include "viewer/viewer.h"

namespace raycast {

void Viewer::inspect(int image_x, int image_y) {
  guarded("inspecting a pixel", [&] {
    if (schedule_.quitting()) return;
    pick_pixel(ImagePixel{std::max(0, image_x), std::max(0, image_y)});
  });
}

void Viewer::pick_pixel(ImagePixel pixel) {
  state_.inspecting = true;
  inspector_.pick(pixel);
  state_.inspect_step = kLastInspectStep;  // the walk's outcome first; [ and Home go back from it
  results_.print_walk = true;
  results_.redraw = true;
  walk_inspected_pixel();
}

bool Viewer::within_click(int x, int y) const {
  const long long dx = x - input_.press_x, dy = y - input_.press_y;
  return dx * dx + dy * dy <= kClickRadius * kClickRadius;
}

// A click on the picture picks the image pixel shown under it: the last full pass's image,
// stretched over the picture's part of the window (--scale, or a render smaller than the window).
void Viewer::click(int x, int y) {
  if (x < 0 || y < 0 || x >= input_.window_width || y >= input_.window_height) return;  // the strip under it
  const ImageSize image = results_.last_full ? ImageSize{results_.last_full->width, results_.last_full->height}
                                             : ImageSize{input_.render_width, input_.render_height};
  pick_pixel(image_pixel_under(x, y, {input_.window_width, input_.window_height}, image));
}

void Viewer::walk_inspected_pixel() {
  if (!state_.inspecting || !inspector_.pixel() || !results_.last_full) return;
  const PassResult& pass = *results_.last_full;
  const InspectedView view{state_.accel, pass.camera, pass.width, pass.height};
  if (!inspector_.walk_due(view)) return;
  const BuiltAccelerator* structure = built(state_.accel);
  if (!structure) return;  // a build runs (b): the overlay says so, and the next tick walks
  inspector_.walk(*scene_, view, *structure->structure);
  state_.inspect_step = kLastInspectStep;  // a new walk: its steps are not the old one's
  clamp_inspect_step();
  results_.redraw = true;
  if (std::exchange(results_.print_walk, false) && !settings_.quiet) {
    std::fputs(walk_table(*scene_, *inspector_.inspection()).c_str(), stdout);
    std::fflush(stdout);
  }
}

void Viewer::clamp_inspect_step() {
  if (!inspector_.inspection()) return;  // no walk yet: End or a step waits for one
  const int last = std::max(0, int(inspector_.shown_steps().size()) - 1);
  state_.inspect_step = std::clamp(state_.inspect_step, 0, last);
}

void Viewer::inspector_replaced_scene() {
  inspector_.forget_walk();
  results_.scene_box.reset();
}

std::vector<std::string> Viewer::inspector_waiting_lines() const {
  const std::string keys = "  [" + keys_for(KeyTopic::kInspect) + "]";
  const std::optional<ImagePixel>& pixel = inspector_.pixel();
  if (!pixel) return {"inspector: click a pixel to see its ray walk the structure" + keys};
  const std::string name = "pixel " + std::to_string(pixel->x) + ", " + std::to_string(pixel->y);
  if (!built(state_.accel)) return {"inspector: walking " + name + " once " + accel_name(state_.accel) + " is built"};
  if (!results_.last_full) return {"inspector: walking " + name + " once the picture is rendered"};
  return {};
}

const std::vector<LineSet>* Viewer::inspection_to_draw(std::vector<std::string>& lines) {
  lines.clear();
  if (!state_.inspecting) return nullptr;
  lines = inspector_waiting_lines();
  const std::optional<PixelInspection>& inspection = inspector_.inspection();
  if (!inspection) return nullptr;
  const std::vector<std::size_t>& shown = inspector_.shown_steps();
  const std::size_t step = std::size_t(std::max(0, state_.inspect_step));
  for (const std::string& line : inspection_overlay_lines(*scene_, *inspection, shown, step)) lines.push_back(line);
  if (results_.lines_of_walk != inspector_.walks() || results_.lines_of_step != state_.inspect_step ||
      results_.inspection_line_sets.empty()) {
    if (!results_.scene_box) {
      Box3 box;
      for (const auto& shape : scene_->shapes) box.extend(shape->bounds());
      results_.scene_box = box;
    }
    results_.inspection_line_sets = inspection_lines(*scene_, *inspection, shown, step, *results_.scene_box);
    results_.lines_of_walk = inspector_.walks();
    results_.lines_of_step = state_.inspect_step;
  }
  for (LineSet& set : results_.inspection_line_sets)
    project_lines(set, state_.camera, input_.window_width, input_.window_height);
  return &results_.inspection_line_sets;
}

}  // namespace raycast
