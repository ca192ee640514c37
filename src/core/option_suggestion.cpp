#include "core/option_suggestion.h"

#include <algorithm>
#include <numeric>

namespace raycast {

// The textbook two-row dynamic programme: row[j] is the distance from the first i characters of
// a to the first j characters of b.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];  // distance(a[0, i-1), b[0, j-1)) before row[j-1] is overwritten
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
}

std::optional<std::string> nearest_name(const std::string& typed, const std::vector<std::string>& names) {
  const std::size_t allowed = std::max<std::size_t>(2, typed.size() / 3);
  std::optional<std::string> nearest;
  std::size_t nearest_distance = allowed + 1;
  for (const std::string& name : names) {
    const std::size_t distance = edit_distance(typed, name);
    if (distance < nearest_distance) {
      nearest = name;
      nearest_distance = distance;
    }
  }
  return nearest;
}

std::string unknown_option_message(const std::string& word, const std::vector<std::string>& known_options) {
  const std::optional<std::string> nearest = nearest_name(word.substr(0, word.find('=')), known_options);
  const std::string hint = nearest ? "did you mean " + *nearest + "? see --help" : "see --help";
  return "unknown option '" + word + "' (" + hint + ")";
}

}  // namespace raycast
