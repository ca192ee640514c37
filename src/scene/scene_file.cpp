#include "scene/scene_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <utility>

#include "core/option_suggestion.h"
#include "scene/line_reader.h"
#include "scene/not_a_scene.h"
#include "scene/scene_reader.h"
#include "scene/warning_tally.h"

namespace raycast {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kLongestTypo = 32;  // longer unknown command names are not compared with the commands

// Sure enough to be meant misspelt that the line is an error, not a command of a later project:
// one edit in a short name, up to a third of the letters in a longer one (spehre), or two
// neighbouring letters swapped (brfd), which the edit distance counts as two. "fog" is two edits
// from box, but as likely a command of its own.
bool surely_misspelt(const std::string& typed, const std::string& meant) {
  if (edit_distance(typed, meant) <= std::max<std::size_t>(1, typed.size() / 3)) return true;
  if (typed.size() != meant.size()) return false;
  std::size_t first = 0;  // the first letter that differs
  while (first < typed.size() && typed[first] == meant[first]) ++first;
  return first + 1 < typed.size() && typed[first] == meant[first + 1] && typed[first + 1] == meant[first] &&
         typed.compare(first + 2, std::string::npos, meant, first + 2, std::string::npos) == 0;
}

}  // namespace

Scene SceneReader::read() {
  const std::string& path = scene_.path;
  // No line to name yet: "FILE: ..." and the system's reason.
  std::error_code error;
  if (!fs::exists(path, error))
    throw SceneError(path + ": cannot open the scene file: " + (error ? error.message() : std::strerror(ENOENT)));
  if (!fs::is_regular_file(path, error)) throw SceneError(path + ": cannot open the scene file: not a regular file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw SceneError(path +
                     ": cannot open the scene file: " + (errno != 0 ? std::strerror(errno) : "it cannot be read"));

  // A mesh or a binary file is refused before its lines draw thousands of warnings.
  std::string head(kSceneHeadBytes, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  const auto is_command = [](const std::string& word) { return commands().count(word) > 0; };
  if (const std::optional<std::string> refused = not_a_scene(path, head, is_command)) throw SceneError(*refused);
  in.clear();
  in.seekg(0);

  std::string text;
  std::size_t line = 0;
  while (std::getline(in, text)) read_line(text, ++line);
  if (in.bad()) {
    add_error(path + ":" + std::to_string(line) + ": read error in the scene file");
    throw SceneError(errors_, error_count_);
  }
  finish(line);
  return std::move(scene_);
}

const std::map<std::string, SceneReader::CommandRow>& SceneReader::commands() {
  using K = FieldKind;
  static const std::map<std::string, CommandRow> kCommands = {
      {"screen", {&SceneReader::screen, {{"width", K::kNumber}, {"height", K::kNumber}}, false, ""}},
      {"camera", {&SceneReader::camera, {{"eye", K::kPoint}, {"ry", K::kNumber}}, true, ""}},
      {"ambient", {&SceneReader::ambient, {{"colour", K::kColour}}, false, ""}},
      {"brdf", {&SceneReader::brdf, {{"kd", K::kColour}, {"ks", K::kColour}, {"alpha", K::kFloat}}, true, ""}},
      {"light", {&SceneReader::light, {{"colour", K::kColour}}, false, ""}},
      {"sphere", {&SceneReader::sphere, {{"centre", K::kPoint}, {"radius", K::kNumber}}, false, ""}},
      {"box", {&SceneReader::box, {{"corner", K::kPoint}, {"diagonal", K::kPoint}}, false, ""}},
      {"cylinder",
       {&SceneReader::cylinder, {{"base", K::kPoint}, {"axis", K::kPoint}, {"radius", K::kNumber}}, false, ""}},
      {"mesh", {&SceneReader::mesh, {{"translation", K::kPoint}, {"scale", K::kNumber}}, true, " after the file name"}},
  };
  return kCommands;
}

void SceneReader::read_line(const std::string& text, std::size_t line) {
  std::vector<std::string> tokens = split_tokens(text);
  if (tokens.empty() || tokens[0][0] == '#') return;
  const auto command = commands().find(tokens[0]);
  if (command == commands().end()) {
    note_unknown(tokens[0], line);
    return;
  }
  LineReader reader(scene_.path, line, std::move(tokens), grouped_);
  // A line in error is reported and the reading goes on, so that one run lists every error.
  try {
    (this->*command->second.read)(reader);
  } catch (const SceneError& error) {
    add_error(error.what());
    stand_in_for(command->first);
  }
}

// A command surely misspelt (spehre) would quietly leave out the shape it meant: an error that
// names the command. Any other is a command of a later project, which course files carry: one
// warning per name keeps the list short, with the nearest command when there is one.
void SceneReader::note_unknown(const std::string& name, std::size_t line) {
  std::vector<std::string> known;
  for (const auto& command : commands()) known.push_back(command.first);
  // A word far longer than any command is no typo of one (the distance is at least the
  // difference in length), and comparing a megabyte of junk with each would take long.
  const std::optional<std::string> meant = name.size() <= kLongestTypo ? nearest_name(name, known) : std::nullopt;
  const std::string hint = meant ? " (did you mean " + *meant + "?)" : "";
  if (meant && surely_misspelt(name, *meant)) {
    add_error(scene_.path + ":" + std::to_string(line) + ": unknown command " + quoted(name) + hint);
    stand_in_for(*meant);  // "camra ...": no "no camera command" too
    return;
  }
  LineTally& tally = unknown_[name];
  if (tally.count == 0) {
    tally.warning = warnings_.size();
    warnings_.emplace_back();
  }
  tally.add(line);
  warnings_[tally.warning] =
      scene_.path + ":" + tally.line_list() + ": unknown command " + quoted(name) + " skipped" + hint;
}

void SceneReader::add_error(const std::string& message) {
  if (errors_.size() < kPrintedMessages) errors_.push_back(message);
  ++error_count_;
}

// What a line in error meant to set counts as set, so that the lines after it are not blamed
// for its absence: no "no camera command" after a bad camera line, no default material's
// warning for the shapes after a bad brdf or light (or a misspelt one, such as brfd).
void SceneReader::stand_in_for(const std::string& command) {
  if (command == "camera") has_camera_ = true;
  if (command == "brdf" || command == "light") {
    material_ = scene_.materials.size();
    scene_.materials.emplace_back();
  }
}

void SceneReader::finish(std::size_t last_line) {
  if (!has_camera_) {
    add_error(scene_.path + ":" + std::to_string(last_line) +
              ": no camera command (expected 'camera X Y Z RY ORIENT...' in the file)");
  }
  if (error_count_ > 0) throw SceneError(errors_, error_count_);
  if (degenerate_.empty()) return;
  std::size_t total = 0;
  std::string kinds;
  for (const auto& [kind, count] : degenerate_) {
    total += count;
    kinds += (kinds.empty() ? "" : ", ") + kind + ": " + std::to_string(count);
  }
  warnings_.push_back(scene_.path + ":" + degenerate_lines_.line_list() + ": skipped " + std::to_string(total) +
                      " degenerate shapes (" + kinds + ")");
}

std::string warnings_summary(const std::string& path, std::size_t warning_count) {
  return warning_count_text(warning_count) + " in " + path + ": the picture may not be what the file means";
}

std::string warning_count_text(std::size_t warning_count) {
  return std::to_string(warning_count) + (warning_count == 1 ? " warning" : " warnings");
}

std::string warning_lines(const std::vector<std::string>& warnings, bool strict) {
  return capped_lines(warnings, warnings.size(), strict ? "raycast: error (--strict): " : "warning: ", "warning");
}

Numbers read_command_numbers(LineReader& reader) {
  const SceneReader::CommandRow& row = SceneReader::commands().at(reader.command());
  return reader.next_numbers(row.numbers, row.more_may_follow, row.after);
}

Scene load_scene(const std::string& path, std::vector<std::string>& warnings) {
  return SceneReader(path, warnings).read();
}

}  // namespace raycast