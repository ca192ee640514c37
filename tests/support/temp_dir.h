// A fresh, empty scratch folder per test, named after the test file and this process, so
// parallel CTest runs never share one.
#pragma once

#include <filesystem>
#include <string>

#include <unistd.h>

namespace raycast {

inline std::filesystem::path fresh_temp_dir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (prefix + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace raycast
