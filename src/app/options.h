// The command line: one table of options drives both the parser (CLI11) and --help.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "accel/accel_kinds.h"
#include "core/image_size.h"
#include "render/image_mode.h"
#include "render/ray_inspection.h"
#include "scene/scene.h"

namespace raycast {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string scene_path;                // SCENE, or the default scene
  AccelKind accel = AccelKind::kKdBvh;   // --accel (its one structure)
  std::vector<AccelKind> accel_list;     // --accel's names, in its order: --time may take several
  std::optional<int> width, height;      // --size WxH, overriding the scene's `screen`
  int threads = 0;                       // --threads; 0 = all cores
  DepthRange depth_range;                // --depth-range NEAR FAR
  bool quiet = false;                    // --quiet: no progress bar, summary lines or --inspect table
  bool strict = false;                   // --strict: the scene file's warnings are errors
  bool help = false;                     // --help
  std::optional<std::string> write_dir;  // --write DIR: render once into DIR and exit
  std::optional<std::string> check_dir;  // --check DIR: compare the images in DIR with this program's
  std::optional<int> time_passes;        // --time P: the timing table of --accel's structures (default all)
  std::optional<int> fly_frames;         // --fly N: frames of the orbit benchmark
  bool json = false;                     // --json: the timing as one JSON object
  bool markdown = false;                 // --markdown: the timing as a Markdown table
  std::optional<std::string> headless;   // --headless[=osmesa|egl]: draw without a window ("" = default backend)
  std::string keys;                      // --keys SEQUENCE: key presses applied before a headless draw
  bool overlay = false;                  // --overlay: headless frames include the text overlay
  std::optional<PixelChoice> inspect;    // --inspect X,Y: the walk of that pixel's ray (from the top left)
  std::optional<Camera> camera;          // --camera "X Y Z RY ORIENT...": the view instead of the file's
  std::optional<int> scale;              // --scale N: window pixels per image pixel (default: fit about 800 wide)
  bool watch = true;                     // --no-watch: the window does not reload the scene file when it is saved
};

// --size if given, else the scene's `screen`.
ImageSize image_size(const Options& options, const Scene& scene);

// --inspect's pixel against the image that is rendered (size: --size, else the scene's
// screen): why it lies outside, naming the option and where the size came from; nothing when
// it lies inside or no pixel was asked for. Checked once the scene is read, before any render.
std::optional<std::string> inspect_pixel_outside(const Options& options, ImageSize size);

// Throws UsageError with a message naming the option and what it expects. A misspelt option's
// message suggests the nearest known one.
Options parse_options(int argc, char* argv[], const std::string& default_scene);

std::string usage_text(const std::string& program, const std::string& default_scene);

}  // namespace raycast
