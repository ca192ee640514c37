#include "app/options.h"

#include <algorithm>
#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/option_suggestion.h"
#include "core/parse_number.h"

namespace raycast {
namespace {

using Words = std::vector<std::string>;  // an option's arguments, as CLI11 counted them

// One row per option: CLI11 counts its arguments, apply reads them, usage_text prints the row.
struct OptionSpec {
  const char* name;       // as typed, e.g. "--size"
  std::string arguments;  // shown in --help, e.g. "WxH"; "" for a flag
  const char* help;       // one line
  int argument_count;     // words after the option; a flag (0) gets one word, what followed '=' or ""
  std::function<void(Options&, const Words&)> apply;  // throws CLI::ValidationError with our message
};

// Our messages travel through CLI11 as ValidationErrors; parse_options turns them into UsageErrors.
[[noreturn]] void fail(const std::string& message) { throw CLI::ValidationError(message); }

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

const std::vector<OptionSpec>& option_table() {
  static const std::vector<OptionSpec> table = {
      {"--accel", accel_names("|"), "acceleration structure (default kdbvh)", 1,
       [](Options& o, const Words& a) {
         const std::optional<AccelKind> kind = parse_accel_name(a[0]);
         if (!kind) fail("--accel: expected " + accel_names(" or ") + ", found '" + a[0] + "'");
         o.accel = *kind;
       }},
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
      {"--depth-range", "NEAR FAR", "t shown black and white in the depth image (default 5 9)", 2,
       [](Options& o, const Words& a) {
         o.depth_range.near_t = parse_double("--depth-range", a[0]);
         o.depth_range.far_t = parse_double("--depth-range", a[1]);
         if (!(o.depth_range.far_t > o.depth_range.near_t))
           fail("--depth-range: expected NEAR < FAR, found " + a[0] + " " + a[1]);
       }},
      {"--write", "DIR", "render once, write the images and render.json into DIR, exit", 1,
       [](Options& o, const Words& a) { o.write_dir = a[0]; }},
      {"--time", "P", "time P passes with the linear list and P with the KdBVH, print the table", 1,
       [](Options& o, const Words& a) { o.time_passes = parse_int("--time", a[0], 1, 1000); }},
      {"--json", "", "with --time: print one JSON object instead of the table", 0,
       [](Options& o, const Words&) { o.json = true; }},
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
      {"--quiet", "", "no progress bar and no summary lines", 0, [](Options& o, const Words&) { o.quiet = true; }},
      {"--help", "", "show this help and exit", 0, [](Options& o, const Words&) { o.help = true; }},
  };
  return table;
}

const std::vector<std::string>& option_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> list;
    for (const OptionSpec& spec : option_table()) list.push_back(spec.name);
    return list;
  }();
  return names;
}

void add_to_app(CLI::App& app, Options& options, const OptionSpec& spec) {
  const CLI::callback_t callback = [&options, &spec](const CLI::results_t& words) {
    // CLI11 would take "--quiet=VALUE" too; before CLI11 that whole word was an unknown option, and
    // it still is. Only a flag whose help shows "[=...]" takes a value there.
    if (spec.argument_count == 0 && spec.arguments.empty() && !words[0].empty())
      fail(unknown_option_message(std::string(spec.name) + "=" + words[0], option_names()));
    spec.apply(options, words);
    return true;
  };
  app.add_option(spec.name, callback, spec.help)
      ->type_size(spec.argument_count)  // CLI11 takes these words even when they start with "--"
      ->trigger_on_parse();             // apply in command-line order: the first mistake is the one reported
}

// Our own ValidationErrors carry our message. The one ArgumentMismatch CLI11 throws here, "NAME:
// N required TYPE missing", comes when the command line ends before an option's arguments do;
// NAME is the name we registered.
std::string parse_error_message(const CLI::ParseError& error) {
  const std::string what = error.what();
  if (!dynamic_cast<const CLI::ArgumentMismatch*>(&error)) return what;
  const std::string name = what.substr(0, what.find(':'));
  for (const OptionSpec& spec : option_table())
    if (name == spec.name) return name + ": expected " + spec.arguments + " after it";
  return what;
}

// What CLI11 could not place, in command-line order: unknown options, words after the one SCENE,
// single-dash words (which were scene file names before CLI11, and still are), and "--", which
// ends the options: every word after it is a scene file name.
void take_leftovers(const std::vector<std::string>& words, bool scene_given, Options& options) {
  bool options_ended = false;
  for (const std::string& word : words) {
    if (word == "--" && !options_ended) {
      options_ended = true;
      continue;
    }
    if (!options_ended && word.rfind("--", 0) == 0) throw UsageError(unknown_option_message(word, option_names()));
    if (scene_given) throw UsageError("expected one scene file, found a second: '" + word + "'");
    options.scene_path = word;
    scene_given = true;
  }
}

}  // namespace

ImageSize image_size(const Options& options, const Scene& scene) {
  return ImageSize{options.width.value_or(scene.width), options.height.value_or(scene.height)};
}

Options parse_options(int argc, char* argv[], const std::string& default_scene) {
  Options options;
  options.scene_path = default_scene;
  CLI::App app;
  app.set_help_flag();  // --help is a row of our table, and usage_text is our help
  app.allow_extras();   // unknown options and a second scene file are left over for our messages
  for (const OptionSpec& spec : option_table()) add_to_app(app, options, spec);
  CLI::Option* scene = app.add_option("SCENE", CLI::callback_t([&options](const CLI::results_t& words) {
                                        options.scene_path = words[0];
                                        return true;
                                      }));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // CLI11 reads left to right: what it left over so far stood before this mistake, so a
    // mistake among those is the first one and is reported instead.
    take_leftovers(app.remaining(), scene->count() > 0, options);
    throw UsageError(parse_error_message(error));
  }
  take_leftovers(app.remaining(), scene->count() > 0, options);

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
