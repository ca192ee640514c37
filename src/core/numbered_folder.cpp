#include "core/numbered_folder.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace raycast {
namespace {

constexpr int kDigits = 4;  // 0001: sorts in order in a file manager up to 9999 sets

// The number a folder name stands for, or -1 if it is not all digits (at least kDigits of them).
long long folder_number(const std::string& name) {
  if (name.size() < std::size_t(kDigits) || name.size() > 12) return -1;
  if (!std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); })) return -1;
  return std::stoll(name);
}

}  // namespace

std::string next_numbered_folder(const std::string& base) {
  long long highest = 0;
  std::error_code error;  // a base that does not exist (yet) holds no numbered folder
  for (std::filesystem::directory_iterator it(base, error), end; !error && it != end; it.increment(error)) {
    if (it->is_directory(error)) highest = std::max(highest, folder_number(it->path().filename().string()));
    error.clear();  // an entry that vanished meanwhile is simply not counted
  }
  char name[32];
  std::snprintf(name, sizeof name, "%0*lld", kDigits, highest + 1);
  return (std::filesystem::path(base) / name).string();
}

}  // namespace raycast
