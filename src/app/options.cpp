#include "app/options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <vector>

namespace raycast {
namespace {

struct OptionSpec {
  const char* name;       // as typed, e.g. "--size"
  std::string arguments;  // shown in --help, e.g. "WxH"; "" for a flag
  const char* help;       // one line
  int argument_count;
  std::function<void(Options&, const std::vector<std::string>&)> apply;
};

int parse_int(const std::string& option, const std::string& text, int min_value, int max_value) {
  errno = 0;
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || value < min_value || value > max_value)
    throw UsageError(option + ": expected a whole number from " + std::to_string(min_value) + " to " +
                     std::to_string(max_value) + ", found '" + text + "'");
  return int(value);
}

double parse_double(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
    throw UsageError(option + ": expected a number, found '" + text + "'");
  return value;
}

const std::vector<OptionSpec>& option_table() {
  static const std::vector<OptionSpec> table = {
      {"--accel", accel_names("|"), "acceleration structure (default kdbvh)", 1,
       [](Options& o, const std::vector<std::string>& a) {
         const std::optional<AccelKind> kind = parse_accel_name(a[0]);
         if (!kind) throw UsageError("--accel: expected " + accel_names(" or ") + ", found '" + a[0] + "'");
         o.accel = *kind;
       }},
      {"--size", "WxH", "image size in pixels, overriding the scene's screen", 1,
       [](Options& o, const std::vector<std::string>& a) {
         const std::size_t x = a[0].find('x');
         if (x == std::string::npos) throw UsageError("--size: expected WxH (e.g. 400x300), found '" + a[0] + "'");
         o.width = parse_int("--size", a[0].substr(0, x), 1, 16384);
         o.height = parse_int("--size", a[0].substr(x + 1), 1, 16384);
       }},
      {"--threads", "N", "render threads (default: all cores; --time: 1)", 1,
       [](Options& o, const std::vector<std::string>& a) { o.threads = parse_int("--threads", a[0], 1, 1024); }},
      {"--depth-range", "NEAR FAR", "t shown black and white in the depth image (default 5 9)", 2,
       [](Options& o, const std::vector<std::string>& a) {
         o.depth_range.near_t = parse_double("--depth-range", a[0]);
         o.depth_range.far_t = parse_double("--depth-range", a[1]);
         if (!(o.depth_range.far_t > o.depth_range.near_t))
           throw UsageError("--depth-range: expected NEAR < FAR, found " + a[0] + " " + a[1]);
       }},
      {"--write", "DIR", "render once, write the images and render.json into DIR, exit", 1,
       [](Options& o, const std::vector<std::string>& a) { o.write_dir = a[0]; }},
      {"--time", "P", "time P passes with the linear list and P with the KdBVH, print the table", 1,
       [](Options& o, const std::vector<std::string>& a) { o.time_passes = parse_int("--time", a[0], 1, 1000); }},
      {"--json", "", "with --time: print one JSON object instead of the table", 0,
       [](Options& o, const std::vector<std::string>&) { o.json = true; }},
      {"--headless", "[=osmesa|egl]", "draw the window's frames without a window, into --write DIR (default out/)", 0,
       [](Options& o, const std::vector<std::string>&) { o.headless = ""; }},
      {"--keys", "SEQUENCE", "with --headless: feed these key presses to the key handler first", 1,
       [](Options& o, const std::vector<std::string>& a) { o.keys = a[0]; }},
      {"--overlay", "", "with --headless: draw the text overlay too", 0,
       [](Options& o, const std::vector<std::string>&) { o.overlay = true; }},
      {"--quiet", "", "no progress bar and no summary lines", 0,
       [](Options& o, const std::vector<std::string>&) { o.quiet = true; }},
      {"--help", "", "show this help and exit", 0, [](Options& o, const std::vector<std::string>&) { o.help = true; }},
  };
  return table;
}

}  // namespace

ImageSize image_size(const Options& options, const Scene& scene) {
  return ImageSize{options.width.value_or(scene.width), options.height.value_or(scene.height)};
}

Options parse_options(int argc, char* argv[], const std::string& default_scene) {
  Options options;
  options.scene_path = default_scene;
  bool scene_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.rfind("--", 0) != 0 || word == "--") {
      if (scene_given) throw UsageError("expected one scene file, found a second: '" + word + "'");
      options.scene_path = word;
      scene_given = true;
      continue;
    }
    // --headless=BACKEND is the one option that takes its value after '='.
    if (word.rfind("--headless=", 0) == 0) {
      options.headless = word.substr(std::string("--headless=").size());
      if (*options.headless != "osmesa" && *options.headless != "egl")
        throw UsageError("--headless: expected osmesa or egl after '=', found '" + *options.headless + "'");
      continue;
    }
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& candidate : option_table())
      if (word == candidate.name) spec = &candidate;
    if (!spec) throw UsageError("unknown option '" + word + "' (see --help)");
    if (i + spec->argument_count >= argc) throw UsageError(word + ": expected " + spec->arguments + " after it");
    std::vector<std::string> arguments(argv + i + 1, argv + i + 1 + spec->argument_count);
    spec->apply(options, arguments);
    i += spec->argument_count;
  }
  if (options.json && !options.time_passes) throw UsageError("--json: only goes with --time P");
  if ((!options.keys.empty() || options.overlay) && !options.headless)
    throw UsageError(std::string(options.overlay ? "--overlay" : "--keys") + ": only goes with --headless");
  return options;
}

std::string usage_text(const std::string& program, const std::string& default_scene) {
  std::string text = "usage: " + program + " [SCENE] [options]\n" + "Casts one ray per pixel through SCENE (default " +
                     default_scene + ") and shows or writes\nits diffuse, depth and normal images.\n\noptions:\n";
  for (const OptionSpec& spec : option_table()) {
    const std::string arguments = spec.arguments;
    const std::string separator = arguments.empty() || arguments[0] == '[' ? "" : " ";
    std::string left = std::string("  ") + spec.name + separator + arguments;
    left.resize(std::max<std::size_t>(left.size() + 2, 26), ' ');
    text += left + spec.help + "\n";
  }
  return text;
}

}  // namespace raycast
