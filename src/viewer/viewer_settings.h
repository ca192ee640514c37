// What the window is started with: the command line's choices that it needs, and nothing else.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "accel/accel_kinds.h"
#include "render/image_mode.h"
#include "scene/camera.h"

namespace raycast {

constexpr double kLinearSkipS = 120;  // `t` leaves out a linear list expected to take longer (`T` does not)

struct ViewerSettings {
  int width = 0;                        // the window's first size, pixels: the scene's `screen` or --size
  int height = 0;                       // pixels
  bool size_given = false;              // --size chose width x height: `t` times at it, not at the scene's screen
  AccelKind accel = AccelKind::kKdBvh;  // the first accelerator (`b` changes it)
  int threads = 0;                      // render threads; 0 = all cores (the timing uses 1)
  DepthRange depth_range;               // t shown black and white in the depth image
  bool quiet = false;                   // no render times on stdout
  std::string write_dir = "out";        // `p` writes into numbered folders inside it: out/0001/, ...
  std::optional<Camera> camera;         // --camera: the view instead of the file's, also after `r`
  bool strict = false;                  // --strict: a reload whose file has warnings fails
  std::size_t warning_count = 0;        // the first load's warnings, noted in the overlay
  bool overlay = true;                  // the overlay starts on (`o` toggles it)
  int scale = 1;                        // window pixels per image pixel, each way (--scale); the
                                        // window takes 0 as: chosen for the screen (window_scale)
  bool watch = true;                    // reload when the scene file or a mesh it names is saved
  double linear_skip_s = kLinearSkipS;  // `t`'s limit for the linear list, seconds (tests lower it)
  // --headless --keys: keys that act outside the frame (t, p, r) say so instead, help is not
  // printed, and `b` prints no time.
  bool headless = false;
};

}  // namespace raycast
