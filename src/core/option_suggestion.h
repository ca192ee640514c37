// "Did you mean --accel?": the message for an unknown command-line option, shared by raycast and
// raycast_bench, with the nearest known option when one is close enough to be a typo.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace raycast {

// Levenshtein distance: the fewest single-character insertions, deletions and substitutions
// that turn a into b.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The name in names fewest edits away from typed, if it is at most max(2, typed.size() / 3)
// edits away (a typo, not a different word); the earlier name wins a tie.
std::optional<std::string> nearest_name(const std::string& typed, const std::vector<std::string>& names);

// "unknown option '--acel' (did you mean --accel? see --help)", or without a near option
// "unknown option '--frobnicate' (see --help)". Only the part of word before any '=' is compared,
// so "--acel=linear" also finds --accel.
std::string unknown_option_message(const std::string& word, const std::vector<std::string>& known_options);

}  // namespace raycast
