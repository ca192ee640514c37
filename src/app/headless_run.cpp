#include "app/headless_run.h"

#include <GL/glew.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>
#include <utility>

#include "app/inspect_file.h"
#include "app/render_once.h"
#include "core/atomic_file.h"
#include "core/image_io.h"
#include "core/json_text.h"
#include "core/output_folder.h"
#include "gl/headless_context.h"
#include "render/frame_files.h"
#include "scene/camera_line.h"
#include "viewer/key_table.h"
#include "viewer/overlay_layout.h"
#include "viewer/viewer.h"
#include "window/view_painter.h"

namespace raycast {
namespace {

constexpr const char* kDefaultWriteDir = "out";

// Feeds keys to the viewer as the window would get them; a quit key ends the sequence.
void press_keys(Viewer& viewer, const std::string& keys) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    viewer.key(static_cast<unsigned char>(keys[i]));
    if (viewer.quit_asked()) {  // not quitting(): a headless viewer goes on to draw its frames
      if (i + 1 < keys.size())
        std::fprintf(stderr, "raycast: --keys: '%s' (quit): the %zu keys after it are not applied\n",
                     key_name(static_cast<unsigned char>(keys[i])).c_str(), keys.size() - i - 1);
      return;
    }
  }
}

// What the window's timer does, until the viewer has nothing left to do.
void tick_until_idle(Viewer& viewer) {
  viewer.tick(Clock::now());
  while (!viewer.idle()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    viewer.tick(Clock::now());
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

// Shows every image mode as the window does after 1, 2, 3 and 4 (the cost image as the keys
// left its view: 4 toggles it only when pressed in the cost mode), and adds the drawn pixels to
// folder as window-<mode>.png.
void add_window_images(Viewer& viewer, ViewPainter& painter, OutputFolder& folder) {
  for (ImageMode mode : kViewModes) {
    viewer.key(mode_key(mode));
    tick_until_idle(viewer);
    const ViewerView view = viewer.view();
    painter.paint(view);
    folder.write("window-" + image_mode_name(mode) + ".png",
                 png_bytes(view.width, view.height, Display::read_pixels(view.width, view.height)));
  }
}

ViewerSettings headless_settings(const Options& options, ImageSize size) {
  ViewerSettings settings;
  settings.width = size.width;
  settings.height = size.height;
  settings.accel = options.accel;
  settings.threads = options.threads;
  settings.depth_range = options.depth_range;
  settings.quiet = true;               // the files' render is reported below, not the viewer's passes
  settings.overlay = options.overlay;  // headless frames match the renderer's PNGs unless asked; `o` toggles
  settings.headless = true;
  settings.scale = options.scale.value_or(1);  // no screen to fit: the image's own size unless asked
  return settings;                             // the scene's camera: main has put --camera's view in
}

}  // namespace

int run_headless(Scene scene, const Options& options, const std::string& executable_path) {
  const ImageSize size = image_size(options, scene);
  const std::string dir = options.write_dir.value_or(kDefaultWriteDir);
  Viewer viewer(std::move(scene), headless_settings(options, size));
  press_keys(viewer, options.keys);
  const ViewerState keys_left = viewer.state();

  try {
    // The context first: if there is none, say so before spending time on the render.
    // Tall enough for the cost view's strip under the picture; each view is drawn into its bottom rows.
    const ImageSize picture = viewer.picture_size();
    const std::unique_ptr<HeadlessContext> context = make_headless_context(
        options.headless.value_or(""), picture.width, picture.height + cost_strip_height(picture.width));
    ViewPainter painter(find_shader_dir(executable_path));

    OutputFolder folder(dir);  // before the render: a folder we cannot use is said at once
    double render_ms = 0, cost_pass_ms = 0;
    std::optional<PixelInspection> inspection;
    {  // --write's files, for the view the keys left; their buffers go before the viewer renders
      const RenderedFrame result = render_once(viewer.scene(), keys_left.camera, keys_left.accel, size.width,
                                               size.height, options.threads, options.quiet);
      add_frame_files(folder, result.frame, options.depth_range, result.record);
      if (options.inspect)  // the structure and view of the files beside it: the ones the keys left
        inspection = add_inspect_file(folder, viewer.scene(), keys_left.camera, size, *result.built.structure,
                                      keys_left.accel, *options.inspect);
      render_ms = result.record.stats.render_ms;
      cost_pass_ms = result.record.cost_pass_ms;
    }
    tick_until_idle(viewer);
    // The window's inspector on the same pixel, at its last step, in every window-*.png.
    if (options.inspect) viewer.inspect(options.inspect->x, options.inspect->y);
    add_window_images(viewer, painter, folder);
    folder.write("window.json", window_json(keys_left, context->name(), size.width, size.height));
    folder.commit();

    if (!options.quiet)
      std::fprintf(stderr,
                   "raycast: headless (%s, %s): %dx%d, mode %s, accel %s, render %.1f ms, cost pass %.1f ms -> %s\n",
                   context->name().c_str(), reinterpret_cast<const char*>(glGetString(GL_RENDERER)), size.width,
                   size.height, image_mode_name(keys_left.mode).c_str(), accel_name(keys_left.accel).c_str(), render_ms,
                   cost_pass_ms, dir.c_str());
    if (inspection) print_walk(viewer.scene(), *inspection, options.quiet);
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
