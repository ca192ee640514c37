#include "scene/scene_error.h"

#include <algorithm>
#include <utility>

namespace raycast {

SceneError::SceneError(const std::string& message) : SceneError(std::vector<std::string>{message}, 1) {}

SceneError::SceneError(std::vector<std::string> listed, std::size_t count)
    : std::runtime_error(listed.empty() ? std::string() : listed.front()),
      listed_(std::move(listed)),
      count_(std::max(count, listed_.size())) {
  if (listed_.size() > kPrintedMessages) listed_.resize(kPrintedMessages);
}

std::string error_lines(const SceneError& error, const std::string& prefix) {
  return capped_lines(error.listed(), error.count(), prefix, "error");
}

std::string capped_lines(const std::vector<std::string>& messages, std::size_t total, const std::string& prefix,
                         const std::string& noun) {
  const std::size_t shown = std::min({messages.size(), total, kPrintedMessages});
  std::string text;
  for (std::size_t i = 0; i < shown; ++i) text += prefix + messages[i] + "\n";
  const std::size_t more = total - shown;
  if (more > 0) text += prefix + "... and " + std::to_string(more) + " more " + noun + (more == 1 ? "\n" : "s\n");
  return text;
}

}  // namespace raycast
