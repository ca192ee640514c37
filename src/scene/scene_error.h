// A scene file that cannot be used, with every error the reader found in it: one run of
// raycast lists them all, so that fixing a file takes one run rather than one per mistake.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace raycast {

// At most this many errors, and as many warnings, are printed one by one: a file that is not
// a scene at all can draw thousands, and what follows them must stay on the screen.
constexpr std::size_t kPrintedMessages = 20;

// what() is the first error, "FILE:LINE: what was expected, what was found" (or "FILE: ..."
// when no line is to blame), so that a caller showing one line shows the one to fix first.
class SceneError : public std::runtime_error {
 public:
  explicit SceneError(const std::string& message);
  // listed: the first errors in the file's order (at most kPrintedMessages are kept);
  // count: all of them, listed or not. listed must not be empty.
  SceneError(std::vector<std::string> listed, std::size_t count);

  const std::vector<std::string>& listed() const { return listed_; }
  std::size_t count() const { return count_; }

 private:
  std::vector<std::string> listed_;
  std::size_t count_;
};

// The errors as raycast prints them on stderr, one line each after prefix ("raycast: "), and
// past the listed ones a line counting the rest: "raycast: ... and 12 more errors".
std::string error_lines(const SceneError& error, const std::string& prefix);

// The first kPrintedMessages of messages after prefix, one a line, then, when total is more,
// "PREFIX... and N more NOUNs" (noun singular: "warning", "error"). Errors and warnings both.
std::string capped_lines(const std::vector<std::string>& messages, std::size_t total, const std::string& prefix,
                         const std::string& noun);

}  // namespace raycast
