#include "bench/scene_folder.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace raycast {

std::vector<std::string> scene_files(const std::string& file_or_folder) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(file_or_folder, error)) return {file_or_folder};  // a file: its reader says what is wrong
  std::vector<std::string> files;
  for (fs::directory_iterator entry(file_or_folder, error), end; !error && entry != end; entry.increment(error))
    if (entry->path().extension() == ".scn" && !entry->is_directory(error)) files.push_back(entry->path().string());
  if (error) throw std::runtime_error(file_or_folder + ": cannot read the folder: " + error.message());
  if (files.empty()) throw std::runtime_error(file_or_folder + ": the folder holds no .scn file");
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace raycast
