// raycast: options -> scene -> window, files or timing table.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "app/batch.h"
#include "app/check_run.h"
#include "app/fly.h"
#include "app/headless_run.h"
#include "app/options.h"
#include "app/thread_note.h"
#include "core/image_memory.h"
#include "scene/scene_file.h"
#include "window/glut_window.h"

namespace {

constexpr int kExitBadInput = 2;  // usage errors and unusable scene files

// The window's share of the command line.
raycast::ViewerSettings viewer_settings(const raycast::Options& options, const raycast::Scene& scene) {
  raycast::ViewerSettings settings;
  const raycast::ImageSize size = image_size(options, scene);
  settings.width = size.width;
  settings.height = size.height;
  settings.size_given = options.width.has_value();
  settings.accel = options.accel;
  settings.threads = options.threads;
  settings.depth_range = options.depth_range;
  settings.quiet = options.quiet;
  settings.strict = options.strict;
  settings.camera = options.camera;
  settings.scale = options.scale.value_or(0);  // 0: the window chooses for its screen
  settings.watch = options.watch;
  return settings;
}

// What the run that options ask for holds per pixel at its peak (core/image_memory.h).
std::uint64_t peak_bytes_per_pixel(const raycast::Options& options) {
  if (options.time_passes) return raycast::kTimeBytesPerPixel;
  if (options.fly_frames) return raycast::kFlyBytesPerPixel;
  if (options.headless) return raycast::kHeadlessBytesPerPixel;
  if (options.write_dir || options.check_dir) return raycast::kWriteBytesPerPixel;  // --check: no cost pass
  return raycast::kWindowBytesPerPixel;
}

}  // namespace

int main(int argc, char* argv[]) {
  using namespace raycast;
  Options options;
  try {
    options = parse_options(argc, argv, RAYCAST_DEFAULT_SCENE);
  } catch (const UsageError& error) {
    std::fprintf(stderr, "raycast: %s\n", error.what());
    return kExitBadInput;
  }
  if (options.help) {
    std::fputs(usage_text("raycast", RAYCAST_DEFAULT_SCENE).c_str(), stdout);
    return 0;
  }

  try {
    std::vector<std::string> warnings;
    Scene scene;
    try {
      scene = load_scene(options.scene_path, warnings);
    } catch (const SceneError& error) {
      std::fputs(warning_lines(warnings, /*strict=*/false).c_str(), stderr);
      std::fputs(error_lines(error, "raycast: ").c_str(), stderr);
      return kExitBadInput;
    }
    if (!warnings.empty()) {
      std::fputs(warning_lines(warnings, options.strict).c_str(), stderr);
      if (options.strict) return kExitBadInput;
      // Also with --quiet: a tolerated typo can change the picture.
      std::fprintf(stderr, "raycast: %s\n", warnings_summary(options.scene_path, warnings.size()).c_str());
    }
    if (options.camera) scene.camera = *options.camera;
    if (const std::optional<std::string> outside = inspect_pixel_outside(options, image_size(options, scene))) {
      std::fprintf(stderr, "raycast: %s\n", outside->c_str());
      return kExitBadInput;
    }
    const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
    if (const std::optional<std::string> note = thread_note(options.threads, image_size(options, scene).height, cores))
      std::fprintf(stderr, "raycast: %s\n", note->c_str());
    // Refused before a buffer is allocated, rather than failing halfway through a render (or
    // being killed by the kernel without a word). The window checks its resizes itself.
    if (const std::optional<MemoryAvailable> available = available_memory()) {
      if (const std::optional<std::string> too_big =
              image_too_big(image_size(options, scene), peak_bytes_per_pixel(options), *available)) {
        std::fprintf(stderr, "raycast: %s\n", too_big->c_str());
        return kExitBadInput;
      }
    }

    if (options.time_passes) return print_timing(scene, options);
    if (options.fly_frames) return run_fly(scene, options);
    if (options.headless) return run_headless(std::move(scene), options, argv[0]);
    if (options.check_dir) return run_check(scene, options);
    if (options.write_dir) return write_images(scene, options);
    ViewerSettings settings = viewer_settings(options, scene);
    settings.warning_count = warnings.size();
    return run_window(std::move(scene), settings, argv[0], argc, argv);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "raycast: internal error: %s\n", error.what());
    return 1;
  }
}
