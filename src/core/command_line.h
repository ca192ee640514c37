// The one way raycast and raycast_bench read their command lines: a table of option rows that
// CLI11 parses (it counts each option's words and finds unknown ones) and that --help prints.
// Our own messages, not CLI11's: a row's apply throws OptionFailure with the text to show.
// CLI11 itself is only in command_line.cpp, so it is compiled once, not in every program's table.
#pragma once

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/option_suggestion.h"

namespace raycast {

using OptionWords = std::vector<std::string>;  // an option's arguments, as CLI11 counted them

template <typename Options>
struct OptionRow {
  using Function = std::function<void(Options&, const OptionWords&)>;

  const char* name;        // as typed, e.g. "--size"
  std::string arguments;   // shown in --help, e.g. "WxH"; "" for a flag; "[=...]" for a value after '=' only
  const char* help;        // one line
  int argument_count = 0;  // words after the option; a flag (0) gets one word, what followed '=' or ""
  Function apply;          // throws OptionFailure with our message
  // A word that may stand alone for all argument_count words ("--depth-range auto"); apply then
  // gets it argument_count times. Null: none.
  const char* alone = nullptr;
};

// A row's apply throws this with our message; the parser rethrows it as the program's error.
class OptionFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
[[noreturn]] inline void fail_option(const std::string& message) { throw OptionFailure(message); }

template <typename Options>
std::vector<std::string> option_names(const std::vector<OptionRow<Options>>& rows) {
  std::vector<std::string> names;
  for (const OptionRow<Options>& row : rows) names.push_back(row.name);
  return names;
}

// One row with its options bound: what the CLI11 side of the parser (command_line.cpp) needs.
struct BoundOption {
  std::string name;
  int argument_count = 0;
  bool takes_value_after_equals = false;  // a flag whose help shows "[=...]"
  std::function<void(const OptionWords&)> apply;
  std::string missing_message;  // when the command line ends before its arguments do
  std::string alone;            // OptionRow::alone, "" for none
};

// Parses argv with CLI11, applying each option in command-line order. Words CLI11 cannot place
// (unknown options, positional words, "--"), in command-line order, go to take_leftovers, which
// throws for a mistake among them. Throws OptionFailure for any other mistake.
void parse_bound_options(int argc, char* argv[], const std::vector<BoundOption>& options,
                         const std::function<void(const std::vector<std::string>&)>& take_leftovers);

// Parses argv into options, throwing Error with the message of the first mistake.
// missing(row) is the message for an option whose arguments the command line ends before.
template <typename Error, typename Options, typename Missing, typename Leftovers>
void parse_command_line(int argc, char* argv[], const std::vector<OptionRow<Options>>& rows, Options& options,
                        const Missing& missing, const Leftovers& take_leftovers) {
  std::vector<BoundOption> bound;
  for (const OptionRow<Options>& row : rows)
    bound.push_back({row.name, row.argument_count, row.argument_count == 0 && !row.arguments.empty(),
                     [&options, &row](const OptionWords& words) { row.apply(options, words); }, missing(row),
                     row.alone ? row.alone : ""});
  try {
    parse_bound_options(argc, argv, bound, take_leftovers);
  } catch (const OptionFailure& failure) {
    throw Error(failure.what());
  }
}

// The --help lines of the rows: "  NAME ARGUMENTS", padded to column, then the help. A left part
// that reaches the column gets two spaces (wrap_long: the help on a line of its own instead).
template <typename Options>
std::string option_help_lines(const std::vector<OptionRow<Options>>& rows, std::size_t column, bool wrap_long) {
  std::string text;
  for (const OptionRow<Options>& row : rows) {
    const std::string separator = row.arguments.empty() || row.arguments[0] == '[' ? "" : " ";
    std::string left = std::string("  ") + row.name + separator + row.arguments;
    if (wrap_long ? left.size() < column : left.size() + 2 <= column)
      left.resize(column, ' ');
    else
      left += wrap_long ? "\n" + std::string(column, ' ') : "  ";
    text += left + row.help + "\n";
  }
  return text;
}

}  // namespace raycast
