#include "scene/not_a_scene.h"

#include <cctype>
#include <set>

#include "scene/line_reader.h"

namespace raycast {
namespace {

// The statements of Wavefront OBJ, none of which is a scene command.
bool is_obj_statement(const std::string& word) {
  static const std::set<std::string> kStatements = {"v", "vt", "vn", "vp", "f",      "l",
                                                    "p", "o",  "g",  "s",  "mtllib", "usemtl"};
  return kStatements.count(word) > 0;
}

std::string mesh_message(const std::string& path, const std::string& why) {
  return path + ": this looks like a mesh file, not a scene: " + why +
         "; to draw it, name it in a scene file after a camera line, as in: mesh " + quoted_file_name(path) +
         " 0 0 0 1";
}

// What the command lines (not blank, not comments) among the first lines start with.
struct FirstWords {
  std::size_t lines = 0;         // command lines
  std::size_t scene = 0;         // ... starting with a scene command
  std::size_t obj = 0;           // ... with an OBJ statement
  std::size_t not_a_word = 0;    // ... with something other than a letter (a number, punctuation)
  std::size_t example_line = 0;  // the first of the last kind, 1-based
  std::string example;           // and its first token
};

FirstWords first_words(const std::string& head, const std::function<bool(const std::string&)>& is_scene_command) {
  FirstWords words;
  // A head cut at kSceneHeadBytes ends in part of a line, which is not counted.
  const std::size_t end = head.size() < kSceneHeadBytes ? head.size() : head.rfind('\n') + 1;
  std::size_t line = 0;
  for (std::size_t start = 0; start < end;) {
    std::size_t stop = head.find('\n', start);
    if (stop == std::string::npos || stop > end) stop = end;
    ++line;
    const std::vector<std::string> tokens = split_tokens(head.substr(start, stop - start));
    start = stop + 1;
    if (tokens.empty() || tokens[0][0] == '#') continue;
    ++words.lines;
    const std::string& word = tokens[0];
    if (is_scene_command(word)) {
      ++words.scene;
    } else if (is_obj_statement(word)) {
      ++words.obj;
    } else if (!std::isalpha(static_cast<unsigned char>(word[0]))) {
      if (words.not_a_word++ == 0) {
        words.example_line = line;
        words.example = word;
      }
    }
  }
  return words;
}

}  // namespace

std::optional<std::string> not_a_scene(const std::string& path, const std::string& head,
                                       const std::function<bool(const std::string&)>& is_scene_command) {
  const std::string first_line = head.substr(0, head.find('\n'));
  if (first_line == "ply" || first_line == "ply\r")
    return mesh_message(path, "its first line is 'ply', the start of a PLY file");
  if (head.compare(0, 4, "xof ") == 0)
    return mesh_message(path, "it starts with 'xof ', the start of a DirectX .x file");
  const std::size_t nul = head.find('\0');
  if (nul != std::string::npos)
    return path + ": this looks like a binary file, not a scene: byte " + std::to_string(nul + 1) +
           " is a NUL, which a text file does not hold";

  const FirstWords words = first_words(head, is_scene_command);
  if (words.lines == 0 || words.scene > 0) return std::nullopt;
  const std::string of = " of its first " + std::to_string(words.lines) + " command lines ";
  if (2 * words.obj > words.lines)
    return mesh_message(path,
                        std::to_string(words.obj) + of + "are OBJ statements (v, f, ...) and none is a scene command");
  if (2 * words.not_a_word > words.lines)
    return path + ": this does not look like a scene file: " + std::to_string(words.not_a_word) + of +
           "start with no command word (line " + std::to_string(words.example_line) + ": " + quoted(words.example) +
           ") and none is a scene command (screen, camera, sphere, ...)";
  return std::nullopt;
}

}  // namespace raycast
