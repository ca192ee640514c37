// The .scn reader's state while it reads one file: shared by scene_file.cpp (the reading loop,
// the command table, the errors) and scene_commands.cpp (what each command does). Only those
// two include it; everyone else reads scenes through scene_file.h.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scene/line_reader.h"
#include "scene/number_fields.h"
#include "scene/scene.h"
#include "scene/warning_tally.h"

namespace raycast {

// Reads one scene file into a Scene, line by line. A line in error is noted and the reading goes
// on, so that read() can throw every error of the file at once in one SceneError.
class SceneReader {
 public:
  SceneReader(const std::string& path, std::vector<std::string>& warnings)
      : warnings_(warnings), grouped_(warnings), folder_(std::filesystem::path(path).parent_path()) {
    scene_.path = path;
  }

  Scene read();

  using Command = void (SceneReader::*)(LineReader&);
  // One command of the format: the one table the reader, its messages and not_a_scene read.
  struct CommandRow {
    Command read;
    NumberFields numbers;  // what each of its lines starts with (after mesh's file name)
    bool more_may_follow;  // at least these: brdf's KT IOR TEXTURE, camera's and mesh's ORIENT...
    const char* after;     // where the numbers start, for the message: "" or " after the file name"
  };
  static const std::map<std::string, CommandRow>& commands();  // the format's commands by name

 private:
  void read_line(const std::string& text, std::size_t line);
  void note_unknown(const std::string& name, std::size_t line);
  void add_error(const std::string& message);
  void stand_in_for(const std::string& command);
  void finish(std::size_t last_line);

  void screen(LineReader& reader);
  void camera(LineReader& reader);
  void ambient(LineReader& reader);
  void brdf(LineReader& reader);
  void light(LineReader& reader);
  void sphere(LineReader& reader);
  void box(LineReader& reader);
  void cylinder(LineReader& reader);
  void mesh(LineReader& reader);

  std::size_t current_material(const LineReader& reader);
  void add_shape(std::unique_ptr<Shape> shape, const LineReader& reader);
  void skip_degenerate(const std::string& kind, std::size_t count, std::size_t line);
  std::optional<std::filesystem::path> resolve(const std::string& file, const LineReader& reader) const;

  Scene scene_;
  std::vector<std::string>& warnings_;
  GroupedWarnings grouped_;              // the line reader's warnings, one per kind
  std::filesystem::path folder_;         // the scene file's folder, where meshes are looked for first
  std::optional<std::size_t> material_;  // index of the current material, none before brdf/light
  bool has_camera_ = false;
  std::map<std::string, LineTally> unknown_;                     // unknown command name -> where it appeared
  std::vector<std::pair<std::string, std::size_t>> degenerate_;  // kind -> how many skipped
  LineTally degenerate_lines_;
  std::vector<std::string> errors_;  // the first kPrintedMessages errors
  std::size_t error_count_ = 0;      // all of them
};

}  // namespace raycast
