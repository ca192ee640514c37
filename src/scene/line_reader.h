// One line of a scene file split into tokens, read left to right with FILE:LINE diagnostics.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/math.h"
#include "scene/number_fields.h"
#include "scene/warning_tally.h"

namespace raycast {

// The white-space separated tokens of a line (the same white space std::strtod skips). A token
// that starts with a double quote runs to the closing quote (a quote after a backslash does not
// close it) and on to the next white space, so that a quoted file name may hold spaces; it keeps
// its quotes and backslashes, which LineReader::next_file_name takes off.
std::vector<std::string> split_tokens(const std::string& line);

// name as a scene file's quoted file name: in double quotes, each '"' and '\' after a backslash.
std::string quoted_file_name(const std::string& name);

// Messages quote at most this many bytes of a token, so a megabyte of junk stays one line.
constexpr std::size_t kQuotedLength = 40;

// A token made safe to quote in a message: unprintable bytes become '?', and past longest bytes
// it is cut.
std::string quoted(const std::string& token, std::size_t longest = kQuotedLength);

// Reads the values of one command line. tokens[0] is the command; reading starts after it.
// Errors throw SceneError "FILE:LINE: COMMAND: ..."; tolerated oddities append a warning.
// The largest magnitude a scene file's number may have. Intersection tests square coordinates
// and multiply squares (|o - c|^2 - r^2, a quaternion's norm, a cylinder axis's length): beyond
// about 1e154 a square overflows to infinity and the picture goes quietly wrong, so numbers are
// refused well before that, where even a product of four stays finite.
constexpr double kLargestSceneNumber = 1e100;

class LineReader {
 public:
  LineReader(std::string file, std::size_t line, std::vector<std::string> tokens, GroupedWarnings& warnings);

  const std::string& command() const { return tokens_[0]; }
  std::string where() const;  // "FILE:LINE"
  std::size_t line() const { return line_; }
  std::size_t remaining() const { return tokens_.size() - next_; }
  bool at_end() const { return next_ == tokens_.size(); }
  const std::string& peek() const { return tokens_[next_]; }  // only when !at_end()

  // Throws unless at least count tokens remain: "COMMAND: expected WHAT, found N".
  void require(std::size_t count, const std::string& what) const;
  std::string next_word();  // only when !at_end()
  // A file name: the next token as it is, or if it starts with '"', what lies between its quotes
  // with \" read as " and \\ as \. A missing closing quote, text after it, or any other
  // backslash escape is an error. Only when !at_end().
  std::string next_file_name();
  // The next token's leading number, finite and of magnitude at most kLargestSceneNumber, or an
  // error naming what was expected; trailing characters after the number are tolerated with a
  // warning.
  double next_number(const std::string& what);
  float next_float(const std::string& what);  // as next_number, within float range
  Vec3 next_vec3(const std::string& what);    // three numbers, "WHAT x", "WHAT y", "WHAT z"
  Vec3f next_color(const std::string& what);  // three floats, "WHAT red", "WHAT green", "WHAT blue"
  // The numbers of fields in order, each read as next_number (next_float for a float kind)
  // under its name. Fewer tokens than they need is an error naming what is missing:
  // "COMMAND: expected [at least ]N numbers[ after] (FIELDS), found K: MISSING missing" ("at
  // least" when more_may_follow; after: " after the file name", say).
  Numbers next_numbers(const NumberFields& fields, bool more_may_follow, const std::string& after = "");
  // How many of the next tokens in a row have a leading number (next_number reads them).
  std::size_t numbers_ahead() const;
  // Whether the next token is a number and nothing else.
  bool next_is_whole_number() const;

  // Warns about the tokens left over: the command takes no more values.
  void ignore_rest();

  [[noreturn]] void fail(const std::string& message) const;  // "FILE:LINE: COMMAND: message"
  // The same, into the warnings; those of one kind (a short name) on many lines become one.
  void warn(const std::string& kind, const std::string& message) const;

 private:
  std::string file_;                 // scene file path as given, for messages
  std::size_t line_;                 // 1-based line number in that file
  std::vector<std::string> tokens_;  // the command and its values
  std::size_t next_ = 1;             // index of the next token to read
  GroupedWarnings* warnings_;        // where tolerated oddities are reported
};

}  // namespace raycast
