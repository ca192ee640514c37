#include "scene/mesh_name_hint.h"

#include <algorithm>
#include <optional>
#include <system_error>
#include <vector>

#include "core/option_suggestion.h"
#include "scene/line_reader.h"

namespace raycast {

namespace fs = std::filesystem;

std::string mesh_name_hint(const fs::path& scene_folder, const std::string& file) {
  const fs::path given(file);
  if (given.filename().string().size() > kHintedNameLength) return "";
  fs::path folder = given.is_absolute() ? given.parent_path() : scene_folder / given.parent_path();
  if (folder.empty()) folder = ".";  // a scene named without a folder is in the current one
  std::vector<std::string> names;
  std::error_code error;
  for (fs::directory_iterator entry(folder, error), end; !error && entry != end && names.size() < kHintedEntries;
       entry.increment(error)) {
    std::error_code type_error;
    if (entry->is_regular_file(type_error)) names.push_back(entry->path().filename().string());
  }
  std::sort(names.begin(), names.end());  // the directory's order is arbitrary; a tie takes the first name
  const std::optional<std::string> nearest = nearest_name(given.filename().string(), names);
  if (!nearest) return "";
  // In full, however long: a name cut short would hide the very part that differs.
  const std::string meant = (given.parent_path() / *nearest).string();
  return " (did you mean " + quoted(meant, meant.size()) + "?)";
}

}  // namespace raycast
