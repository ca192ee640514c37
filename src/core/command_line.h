// The one way raycast and raycast_bench read their command lines: a table of option rows that
// CLI11 parses (it counts each option's words and finds unknown ones) and that --help prints.
// Our own messages, not CLI11's: a row's apply throws CLI::ValidationError with the text to show.
// Header-only (a template over each program's options), so only the programs link CLI11.
#pragma once

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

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
  Function apply;          // throws CLI::ValidationError with our message
};

// Our messages travel through CLI11 as ValidationErrors; the parser rethrows them as Error.
[[noreturn]] inline void fail_option(const std::string& message) { throw CLI::ValidationError(message); }

template <typename Options>
std::vector<std::string> option_names(const std::vector<OptionRow<Options>>& rows) {
  std::vector<std::string> names;
  for (const OptionRow<Options>& row : rows) names.push_back(row.name);
  return names;
}

// Parses argv into options. Words CLI11 cannot place (unknown options, positional words, "--"),
// in command-line order, go to take_leftovers, which throws Error for a mistake among them.
// missing(row) is the message for an option whose arguments the command line ends before.
template <typename Error, typename Options, typename Missing, typename Leftovers>
void parse_command_line(int argc, char* argv[], const std::vector<OptionRow<Options>>& rows, Options& options,
                        const Missing& missing, const Leftovers& take_leftovers) {
  CLI::App app;
  app.set_help_flag();  // --help is a row of the table, and each program prints its own help
  app.allow_extras();   // unknown options and positional words are left over for our messages
  const std::vector<std::string> names = option_names(rows);
  for (const OptionRow<Options>& row : rows) {
    const CLI::callback_t callback = [&options, &row, &names](const CLI::results_t& words) {
      // CLI11 would take "--quiet=VALUE" too; only a flag whose help shows "[=...]" takes a value.
      if (row.argument_count == 0 && row.arguments.empty() && !words[0].empty())
        fail_option(unknown_option_message(std::string(row.name) + "=" + words[0], names));
      row.apply(options, words);
      return true;
    };
    app.add_option(row.name, callback, row.help)
        ->type_size(row.argument_count)  // CLI11 takes these words even when they start with "--"
        ->trigger_on_parse();            // apply in command-line order: the first mistake is the one reported
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // CLI11 reads left to right: what it left over so far stood before this mistake, so a
    // mistake among those is the first one and is reported instead.
    take_leftovers(app.remaining());
    // The one ArgumentMismatch CLI11 throws here, "NAME: N required TYPE missing", comes when the
    // command line ends before an option's arguments do; NAME is the name we registered.
    const std::string what = error.what();
    if (dynamic_cast<const CLI::ArgumentMismatch*>(&error)) {
      const std::string name = what.substr(0, what.find(':'));
      for (const OptionRow<Options>& row : rows)
        if (name == row.name) throw Error(missing(row));
    }
    throw Error(what);
  }
  take_leftovers(app.remaining());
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
