// What a test sees in a folder: the names in it, and an open handle on it.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include <catch2/catch.hpp>

namespace raycast {

// Every name in the folder, hidden ones included.
inline std::set<std::string> names_in(const std::filesystem::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

// The names a user sees: not the output folder's own hidden lock and record of its set.
inline std::set<std::string> visible_names_in(const std::filesystem::path& folder) {
  std::set<std::string> names;
  for (const std::string& name : names_in(folder)) {
    if (name.front() != '.') names.insert(name);
  }
  return names;
}

// The folder's or file's inode: which one it is, whatever its name.
inline ino_t inode_of(const std::filesystem::path& path) {
  struct stat status;
  REQUIRE(::stat(path.c_str(), &status) == 0);
  return status.st_ino;
}

// An open folder, closed at the end of the test.
class OpenFolder {
 public:
  explicit OpenFolder(const std::filesystem::path& path) : fd_(::open(path.c_str(), O_RDONLY | O_DIRECTORY)) {
    REQUIRE(fd_ >= 0);
  }
  ~OpenFolder() { ::close(fd_); }
  OpenFolder(const OpenFolder&) = delete;
  OpenFolder& operator=(const OpenFolder&) = delete;
  int fd() const { return fd_; }

 private:
  int fd_;
};

}  // namespace raycast
