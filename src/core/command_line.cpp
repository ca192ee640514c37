#include "core/command_line.h"

#include <algorithm>

#include <CLI/CLI.hpp>

namespace raycast {
namespace {

// argv's words after the program name, with each option's lone word (OptionRow::alone) repeated
// to the option's full count, so that CLI11, which counts words, takes exactly it. The walk
// skips every option's own arguments, so a word that is another option's value is left alone,
// and stops at "--", after which every word is a scene file name.
std::vector<std::string> with_lone_words_spread(int argc, char* argv[], const std::vector<BoundOption>& options) {
  std::vector<std::string> words(argc > 1 ? argv + 1 : argv, argc > 1 ? argv + argc : argv);
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i] == "--") break;
    const auto option = std::find_if(options.begin(), options.end(), [&](const BoundOption& candidate) {
      return words[i] == candidate.name || words[i].rfind(candidate.name + "=", 0) == 0;
    });
    if (option == options.end()) continue;
    const bool joined = words[i].size() > option->name.size();  // "--name=value"
    const std::size_t lone_at = joined ? i : i + 1;
    const std::string lone =
        joined ? words[i].substr(option->name.size() + 1) : (i + 1 < words.size() ? words[i + 1] : "");
    if (!option->alone.empty() && option->argument_count > 1 && lone == option->alone) {
      words.erase(words.begin() + std::ptrdiff_t(i), words.begin() + std::ptrdiff_t(lone_at) + 1);
      words.insert(words.begin() + std::ptrdiff_t(i), std::size_t(option->argument_count), lone);
      words.insert(words.begin() + std::ptrdiff_t(i), option->name);
      i += std::size_t(option->argument_count);
      continue;
    }
    if (!joined)
      i += std::size_t(option->argument_count);
    else if (option->argument_count > 1)
      i += std::size_t(option->argument_count - 1);
  }
  return words;
}

}  // namespace

void parse_bound_options(int argc, char* argv[], const std::vector<BoundOption>& options,
                         const std::function<void(const std::vector<std::string>&)>& take_leftovers) {
  CLI::App app;
  app.set_help_flag();  // --help is a row of the table, and each program prints its own help
  app.allow_extras();   // unknown options and positional words are left over for our messages
  std::vector<std::string> names;
  for (const BoundOption& option : options) names.push_back(option.name);
  for (const BoundOption& option : options) {
    // Our failures travel through CLI11 as its own errors, so that the catch below meets them in
    // command-line order, with the words left over before them.
    const CLI::callback_t callback = [&option, &names](const CLI::results_t& words) {
      // CLI11 would take "--quiet=VALUE" too; only a flag whose help shows "[=...]" takes a value.
      if (option.argument_count == 0 && !option.takes_value_after_equals && !words[0].empty())
        throw CLI::ValidationError(unknown_option_message(option.name + "=" + words[0], names));
      try {
        option.apply(words);
      } catch (const OptionFailure& failure) {
        throw CLI::ValidationError(failure.what());
      }
      return true;
    };
    app.add_option(option.name, callback)
        ->type_size(option.argument_count)  // CLI11 takes these words even when they start with "--"
        ->trigger_on_parse();               // apply in command-line order: the first mistake is the one reported
  }
  try {
    std::vector<std::string> words = with_lone_words_spread(argc, argv, options);
    std::reverse(words.begin(), words.end());  // CLI11 takes a vector's words from its end
    app.parse(words);
  } catch (const CLI::ParseError& error) {
    // CLI11 reads left to right: what it left over so far stood before this mistake, so a
    // mistake among those is the first one and is reported instead.
    take_leftovers(app.remaining());
    // The one ArgumentMismatch CLI11 throws here, "NAME: N required TYPE missing", comes when the
    // command line ends before an option's arguments do; NAME is the name we registered.
    const std::string what = error.what();
    if (dynamic_cast<const CLI::ArgumentMismatch*>(&error)) {
      const std::string name = what.substr(0, what.find(':'));
      for (const BoundOption& option : options)
        if (name == option.name) throw OptionFailure(option.missing_message);
    }
    throw OptionFailure(what);
  }
  take_leftovers(app.remaining());
}

}  // namespace raycast
