// Folding a scene file's warnings: the same kind of tolerated oddity on many lines is one
// warning that lists the lines, so that thirteen lines with extra values do not bury the rest.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace raycast {

constexpr std::size_t kListedLines = 10;  // a warning names at most this many line numbers

// The lines where one kind of tolerated oddity happened, reported together in one warning.
struct LineTally {
  std::size_t count = 0;           // how many times it happened
  std::size_t line_count = 0;      // on how many distinct lines
  std::vector<std::size_t> lines;  // the first kListedLines of those lines
  std::size_t last_line = 0;       // the latest line added, 0 before any
  std::size_t warning = 0;         // index of its warning, rewritten as lines are added

  void add(std::size_t line);
  std::string line_list() const;  // "3,5,9", or "3,...,12,..." past kListedLines lines
};

// Warnings into out, one per kind: "FILE:3,5,9: sphere: ignored extra values '0' (and the like
// on 2 more lines)", the first occurrence's text standing for all.
class GroupedWarnings {
 public:
  explicit GroupedWarnings(std::vector<std::string>& out) : out_(out) {}
  void add(const std::string& file, std::size_t line, const std::string& kind, const std::string& message);

 private:
  struct Group {
    LineTally tally;
    std::string first;  // the first occurrence's message
  };
  std::map<std::string, Group> groups_;
  std::vector<std::string>& out_;
};

}  // namespace raycast
