#include "app/options.h"

#include <algorithm>
#include <functional>
#include <vector>

#include "core/command_line.h"
#include "core/parse_number.h"
#include "scene/camera_line.h"
#include "scene/scene_file.h"
#include "viewer/window_scale.h"

namespace raycast {
namespace {

using Words = OptionWords;
using OptionSpec = OptionRow<Options>;

// Every option's message is an OptionFailure; parse_options rethrows it as a UsageError.
[[noreturn]] void fail(const std::string& message) { fail_option(message); }

std::string whole_number_message(const std::string& option, const std::string& text, int min_value, int max_value) {
  return option + ": expected a whole number from " + std::to_string(min_value) + " to " + std::to_string(max_value) +
         ", found '" + text + "'";
}

int parse_int(const std::string& option, const std::string& text, int min_value, int max_value) {
  const std::optional<long long> value = parse_whole_number(text, min_value, max_value);
  if (!value) fail(whole_number_message(option, text, min_value, max_value));
  return int(*value);
}

double parse_double(const std::string& option, const std::string& text) {
  const std::optional<double> value = parse_finite_number(text);
  if (!value) fail(option + ": expected a number, found '" + text + "'");
  return *value;
}

AccelKind parse_one_accel(const std::string& name) {
  for (const std::string& missing : accels_not_built_in())
    if (name == missing)
      fail("--accel: " + missing + " is not built in (its library was not found when raycast was configured; " +
           "scripts/setup installs it)");
  const std::optional<AccelKind> kind = parse_accel_name(name);
  if (!kind) fail("--accel: expected one of " + accel_names(", ") + ", found '" + name + "'");
  return *kind;
}

// "bvh,embree": each name once; one name is the common case.
std::vector<AccelKind> parse_accel_list(const std::string& text) {
  std::vector<AccelKind> kinds;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string name = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (name.empty() && text.find(',') != std::string::npos)
      fail("--accel: expected a structure's name before and after each comma, found '" + text + "'");
    const AccelKind kind = parse_one_accel(name);
    if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end())
      fail("--accel: " + name + " is named twice in '" + text + "'");
    kinds.push_back(kind);
    if (comma == std::string::npos) return kinds;
    start = comma + 1;
  }
}

const std::vector<OptionSpec>& option_table() {
  static const std::vector<OptionSpec> table = {
      {"--accel", accel_names("|"),
       "acceleration structure (default kdbvh); with --time a comma-separated list, e.g. bvh,embree (default: all)", 1,
       [](Options& o, const Words& a) { o.accel_list = parse_accel_list(a[0]); }},
      {"--size", "WxH", "image size in pixels, overriding the scene's screen", 1,
       [](Options& o, const Words& a) {
         const ImageSizeText parsed = parse_image_size(a[0]);
         if (!parsed.has_x) fail("--size: expected WxH (e.g. 400x300), found '" + a[0] + "'");
         if (!parsed.size) fail(whole_number_message("--size", parsed.bad_side, 1, kMaxImageSide));
         o.width = parsed.size->width;
         o.height = parsed.size->height;
       }},
      {"--threads", "N", "render threads (default: all cores; --time: 1)", 1,
       [](Options& o, const Words& a) { o.threads = parse_int("--threads", a[0], 1, 1024); }},
      {"--depth-range", "NEAR FAR|auto",
       "t shown black and white in the depth image (default 5 9; auto: each frame's nearest and farthest hit)", 2,
       [](Options& o, const Words& a) {
         o.depth_range.automatic = a[0] == "auto";
         if (o.depth_range.automatic) return;
         o.depth_range.near_t = parse_double("--depth-range", a[0]);
         o.depth_range.far_t = parse_double("--depth-range", a[1]);
         if (!(o.depth_range.far_t > o.depth_range.near_t))
           fail("--depth-range: expected NEAR < FAR, found " + a[0] + " " + a[1]);
       },
       "auto"},
      {"--camera", "\"X Y Z RY ORIENT...\"",
       "the view instead of the scene file's camera line, in its syntax (the window's l prints one)", 1,
       [](Options& o, const Words& a) {
         try {
           o.camera = parse_camera_values(a[0]);
         } catch (const SceneError& error) {
           fail(error.what());
         }
       }},
      {"--scale", "N",
       // kComfortableWindowWidth's value: the row's texts are literals.
       "the window shows each pixel as NxN window pixels (default: the least N making it about 800 wide; 1: none)", 1,
       [](Options& o, const Words& a) { o.scale = parse_int("--scale", a[0], 1, kMaxWindowScale); }},
      {"--no-watch", "", "the window does not read the scene file again when it (or a mesh it names) is saved", 0,
       [](Options& o, const Words&) { o.watch = false; }},
      {"--write", "DIR", "render once, write the images and render.json into DIR, exit", 1,
       [](Options& o, const Words& a) {
         if (a[0].empty()) fail("--write: expected a folder, found an empty name");
         o.write_dir = a[0];
       }},
      {"--check", "DIR",
       "compare your depth and normal images in DIR with this program's, report where they differ (exit 1)", 1,
       [](Options& o, const Words& a) {
         if (a[0].empty()) fail("--check: expected a folder, found an empty name");
         o.check_dir = a[0];
       }},
      {"--time", "P",
       "time P passes with each structure of --accel (default all, the linear list first), print the table", 1,
       [](Options& o, const Words& a) { o.time_passes = parse_int("--time", a[0], 1, 1000); }},
      {"--fly", "N", "render N frames on an orbit around the scene as the window would; print frame times", 1,
       [](Options& o, const Words& a) { o.fly_frames = parse_int("--fly", a[0], 1, 100000); }},
      {"--json", "", "with --time or --fly: print one JSON object instead of the table", 0,
       [](Options& o, const Words&) { o.json = true; }},
      {"--markdown", "", "with --time: print the table as a Markdown table, for a report", 0,
       [](Options& o, const Words&) { o.markdown = true; }},
      // The one option whose value comes only after '=': "--headless SCENE" keeps SCENE a scene.
      {"--headless", "[=osmesa|egl]", "draw the window's frames without a window, into --write DIR (default out/)", 0,
       [](Options& o, const Words& a) {
         if (!a[0].empty() && a[0] != "osmesa" && a[0] != "egl")
           fail("--headless: expected osmesa or egl after '=', found '" + a[0] + "'");
         o.headless = a[0];  // "" = the default backend
       }},
      {"--keys", "SEQUENCE", "with --headless: feed these key presses to the key handler first", 1,
       [](Options& o, const Words& a) { o.keys = a[0]; }},
      {"--overlay", "", "with --headless: draw the text overlay too", 0,
       [](Options& o, const Words&) { o.overlay = true; }},
      {"--inspect", "X,Y",
       "with --write or --headless: write the walk of pixel X,Y's ray (0,0 the top left) to inspect.json, print it", 1,
       [](Options& o, const Words& a) {
         std::string error;
         o.inspect = parse_pixel(a[0], error);
         if (!o.inspect) fail("--inspect: " + error);
       }},
      {"--quiet", "", "no progress bar, no summary lines and no --inspect table", 0,
       [](Options& o, const Words&) { o.quiet = true; }},
      {"--strict", "", "every warning about the scene file is an error (exit 2): for checking your own scenes", 0,
       [](Options& o, const Words&) { o.strict = true; }},
      {"--help", "", "show this help and exit", 0, [](Options& o, const Words&) { o.help = true; }},
  };
  return table;
}

// What CLI11 could not place, in command-line order: unknown options, words after the one SCENE,
// single-dash words (which were scene file names before CLI11, and still are), and "--", which
// ends the options: every word after it is a scene file name.
void take_leftovers(const std::vector<std::string>& words, Options& options) {
  bool options_ended = false;
  bool scene_given = false;
  for (const std::string& word : words) {
    if (word == "--" && !options_ended) {
      options_ended = true;
      continue;
    }
    if (!options_ended && word.rfind("--", 0) == 0)
      throw UsageError(unknown_option_message(word, option_names(option_table())));
    if (scene_given) throw UsageError("expected one scene file, found a second: '" + word + "'");
    options.scene_path = word;
    scene_given = true;
  }
}

// The inspection goes into the folder that --write or --headless writes; a run that takes over
// from them (main's order: --time, --fly, --headless, --check, --write) writes no such folder.
void check_inspect_goes_with(const Options& options) {
  const char* instead = options.time_passes                      ? "--time P"
                        : options.fly_frames                     ? "--fly N"
                        : options.check_dir && !options.headless ? "--check DIR"
                                                                 : nullptr;
  if (instead)
    throw UsageError(std::string("--inspect: only goes with --write DIR or --headless, not with ") + instead);
  if (!options.write_dir && !options.headless)
    throw UsageError("--inspect: only goes with --write DIR or --headless (it writes inspect.json into that folder)");
}

}  // namespace

ImageSize image_size(const Options& options, const Scene& scene) {
  return ImageSize{options.width.value_or(scene.width), options.height.value_or(scene.height)};
}

std::optional<std::string> inspect_pixel_outside(const Options& options, ImageSize size) {
  std::string error;
  if (!options.inspect || pixel_inside(*options.inspect, size.width, size.height, error)) return std::nullopt;
  return "--inspect: " + error + (options.width ? "; the size is --size's" : "; the size is the scene's screen line");
}

Options parse_options(int argc, char* argv[], const std::string& default_scene) {
  Options options;
  options.scene_path = default_scene;
  parse_command_line<UsageError>(
      argc, argv, option_table(), options,
      [](const OptionSpec& spec) { return std::string(spec.name) + ": expected " + spec.arguments + " after it"; },
      [&options](const std::vector<std::string>& leftovers) { take_leftovers(leftovers, options); });
  if (options.json && !options.time_passes && !options.fly_frames)
    throw UsageError("--json: only goes with --time P or --fly N");
  if (options.markdown && !options.time_passes) throw UsageError("--markdown: only goes with --time P");
  if (options.markdown && options.json) throw UsageError("--markdown: does not go with --json (choose one)");
  if (options.accel_list.size() > 1 && !options.time_passes) {
    std::string names;
    for (const AccelKind kind : options.accel_list) names += (names.empty() ? "" : ",") + accel_name(kind);
    throw UsageError("--accel: a list of structures (" + names +
                     ") only goes with --time P; the window, --write, --headless and --fly take one");
  }
  if (options.accel_list.size() == 1) options.accel = options.accel_list.front();
  if ((!options.keys.empty() || options.overlay) && !options.headless)
    throw UsageError(std::string(options.overlay ? "--overlay" : "--keys") + ": only goes with --headless");
  if (options.inspect) check_inspect_goes_with(options);
  return options;
}

std::string usage_text(const std::string& program, const std::string& default_scene) {
  std::string text =
      "usage: " + program + " [SCENE] [options]\n" + "Casts one ray per pixel through SCENE (default " + default_scene +
      ") and shows or writes\nits diffuse, depth, normal and id images, or checks yours (--check).\n\noptions:\n";
  text += option_help_lines(option_table(), 26, /*wrap_long=*/false);
  return text;
}

}  // namespace raycast
