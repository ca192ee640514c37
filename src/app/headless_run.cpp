#include "app/headless_run.h"

#include <GL/glew.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/render_once.h"
#include "core/atomic_file.h"
#include "core/image_io.h"
#include "core/json_text.h"
#include "core/output_folder.h"
#include "gl/display.h"
#include "gl/headless_context.h"
#include "render/frame_files.h"
#include "scene/camera_line.h"
#include "viewer/box_lines.h"
#include "viewer/key_table.h"
#include "viewer/overlay_text.h"

namespace raycast {
namespace {

constexpr const char* kDefaultWriteDir = "out";

std::string key_name(unsigned char key) {
  if (key == '\t') return "Tab";
  if (key == 27) return "Esc";
  if (key == 8) return "Backspace";
  if (key < 32 || key > 126) return "code " + std::to_string(int(key));
  return std::string(1, char(key));
}

// Feeds keys to the window's handler. The render happens once, after every key, so keys that
// re-render or move the camera simply shape that one render. Keys that act on the world outside
// the frame say what they do here instead; a quit key ends the sequence.
void apply_keys(ViewerState& state, const std::string& keys, int width, int height) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const unsigned char key = static_cast<unsigned char>(keys[i]);
    const std::string name = key_name(key);
    switch (handle_key(state, key, /*busy=*/false)) {
      case ViewerAction::kNone:
        std::fprintf(stderr, "raycast: --keys: '%s' is not a key; ignored\n", name.c_str());
        break;
      case ViewerAction::kRedraw:
      case ViewerAction::kRender:
      case ViewerAction::kMoveRender:
      case ViewerAction::kCancel:  // nothing is running before the one render
        break;
      case ViewerAction::kTime:
        std::fprintf(stderr, "raycast: --keys: '%s' (timing) is ignored headlessly; use --time\n", name.c_str());
        break;
      case ViewerAction::kWrite:
        std::fprintf(stderr, "raycast: --keys: '%s' (write): --headless writes the images anyway\n", name.c_str());
        break;
      case ViewerAction::kReload:
        std::fprintf(stderr, "raycast: --keys: '%s' (reload): the scene was just read; ignored\n", name.c_str());
        break;
      case ViewerAction::kPrintCamera:  // the view as the keys before it left it
        std::fputs(view_text(state.camera, width, height).c_str(), stdout);
        break;
      case ViewerAction::kQuit:
        if (i + 1 < keys.size())
          std::fprintf(stderr, "raycast: --keys: '%s' (quit): the %zu keys after it are not applied\n", name.c_str(),
                       keys.size() - i - 1);
        return;
    }
  }
}

std::string window_json(const ViewerState& state, const std::string& backend, int width, int height) {
  Json json;
  json["mode"] = image_mode_name(state.mode);
  json["accel"] = accel_name(state.accel);
  json["backend"] = backend;
  json["width"] = width;
  json["height"] = height;
  json["camera"] = camera_line(state.camera);
  json["screen"] = screen_line(width, height);
  return json_text(json) + "\n";
}

// Draws every image mode through the display, as the window would show it after 1, 2, 3 or 4
// (the cost image as --keys left its view), and adds what the framebuffer holds to folder as
// window-<mode>.png.
void add_window_images(Display& display, const Scene& scene, const ViewerState& state, const RenderedFrame& result,
                       const DepthRange& depth_range, OutputFolder& folder) {
  const Frame& frame = result.frame;
  const RenderStats& stats = result.record.stats;
  const std::string scene_name = std::filesystem::path(scene.path).filename().string();
  // v's boxes, over every image, as the window draws them.
  const ShownBoxes boxes = shown_boxes(*result.built.structure, state.box_level);
  LineSet box_line_set = box_lines(boxes.boxes);
  project_lines(box_line_set, state.camera, frame.width, frame.height);
  const CostView cost_view = frame.cost_counted ? state.cost_view : CostView::kTime;
  const ScaleBar bar = cost_scale_bar(cost_view);
  for (ImageMode mode : kViewModes) {
    if (mode == ImageMode::kCost && frame.cost.empty()) continue;
    ViewerState shown = state;
    shown.mode = mode;
    std::vector<std::string> lines;
    if (shown.overlay) {
      lines = overlay_lines(scene_name, shown, stats.render_ms, rays_per_second(stats), "");
      if (mode == ImageMode::kCost)
        for (const std::string& line :
             cost_overlay_lines(accel_name(shown.accel), frame.cost_counted, cost_view, result.record.cost))
          lines.push_back(line);
      if (shown.show_boxes) lines.push_back(boxes_line(accel_name(shown.accel), boxes));
      if (shown.help)
        for (const std::string& line : key_help_lines()) lines.push_back(line);
    }
    display.set_image(frame.width, frame.height,
                      mode == ImageMode::kCost ? cost_rgb8(frame, cost_view) : to_rgb8(frame, mode, depth_range));
    display.draw(frame.width, frame.height, lines, mode == ImageMode::kCost && shown.overlay ? &bar : nullptr,
                 shown.show_boxes ? &box_line_set : nullptr);
    folder.write("window-" + image_mode_name(mode) + ".png",
                 png_bytes(frame.width, frame.height, Display::read_pixels(frame.width, frame.height)));
  }
}

}  // namespace

int run_headless(const Scene& scene, const Options& options, const std::string& executable_path) {
  const auto [width, height] = image_size(options, scene);
  const std::string dir = options.write_dir.value_or(kDefaultWriteDir);

  ViewerState state;
  state.accel = options.accel;
  state.camera = state.home_camera = scene.camera;  // main has put --camera's view in
  state.overlay = options.overlay;  // headless frames match the renderer's PNGs unless asked; `o` toggles
  apply_keys(state, options.keys, width, height);

  try {
    // The context first: if there is none, say so before spending time on the render.
    const std::unique_ptr<HeadlessContext> context =
        make_headless_context(options.headless.value_or(""), width, height);
    Display display(find_shader_dir(executable_path));

    OutputFolder folder(dir);  // before the render: a folder we cannot use is said at once
    const RenderedFrame result =
        render_once(scene, state.camera, state.accel, width, height, options.threads, options.quiet);
    add_frame_files(folder, result.frame, options.depth_range, result.record);
    add_window_images(display, scene, state, result, options.depth_range, folder);
    folder.write("window.json", window_json(state, context->name(), width, height));
    folder.commit();

    if (!options.quiet)
      std::fprintf(stderr,
                   "raycast: headless (%s, %s): %dx%d, mode %s, accel %s, render %.1f ms, cost pass %.1f ms -> %s\n",
                   context->name().c_str(), reinterpret_cast<const char*>(glGetString(GL_RENDERER)), width, height,
                   image_mode_name(state.mode).c_str(), accel_name(state.accel).c_str(), result.record.stats.render_ms,
                   result.record.cost_pass_ms, dir.c_str());
  } catch (const GlError& error) {  // no context, or GLEW could not load it
    std::fprintf(stderr, "raycast: %s\n", error.what());
    return 1;
  } catch (const DisplayError& error) {
    std::fprintf(stderr, "raycast: %s\n", error.what());
    return 1;
  } catch (const FileError& error) {
    std::fprintf(stderr, "raycast: %s\n", error.what());
    return 1;
  }
  return 0;
}

}  // namespace raycast
