#include "core/numbered_folder.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <sys/stat.h>

#include "core/atomic_file.h"

namespace raycast {
namespace {

constexpr int kDigits = 4;  // 0001: sorts in order in a file manager up to 9999 sets

// The number a folder name stands for, or -1 if it is not all digits (at least kDigits of them).
long long folder_number(const std::string& name) {
  if (name.size() < std::size_t(kDigits) || name.size() > 12) return -1;
  if (!std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); })) return -1;
  return std::stoll(name);
}

long long highest_number(const std::string& base) {
  long long highest = 0;
  std::error_code error;
  for (std::filesystem::directory_iterator it(base, error), end; !error && it != end; it.increment(error)) {
    if (it->is_directory(error)) highest = std::max(highest, folder_number(it->path().filename().string()));
    error.clear();  // an entry that vanished meanwhile is simply not counted
  }
  return highest;
}

std::string numbered(const std::string& base, long long number) {
  char name[32];
  std::snprintf(name, sizeof name, "%0*lld", kDigits, number);
  return (std::filesystem::path(base) / name).string();
}

}  // namespace

std::string claim_numbered_folder(const std::string& base) {
  std::error_code error;
  std::filesystem::create_directories(base, error);
  if (error) throw FileError(base + ": cannot create the folder: " + error.message());
  for (long long number = highest_number(base) + 1;; ++number) {
    const std::string folder = numbered(base, number);
    if (::mkdir(folder.c_str(), 0777) == 0) return folder;
    if (errno != EEXIST) throw FileError(folder + ": cannot create the folder: " + std::strerror(errno));
  }
}

}  // namespace raycast
