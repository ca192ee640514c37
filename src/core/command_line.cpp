#include "core/command_line.h"

#include <CLI/CLI.hpp>

namespace raycast {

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
      for (const BoundOption& option : options)
        if (name == option.name) throw OptionFailure(option.missing_message);
    }
    throw OptionFailure(what);
  }
  take_leftovers(app.remaining());
}

}  // namespace raycast
