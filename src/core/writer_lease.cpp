#include "core/writer_lease.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/atomic_file.h"

namespace raycast {
namespace {

constexpr const char* kLeasePrefix = ".raycast-";
constexpr std::size_t kPrefixLength = 9;  // strlen(kLeasePrefix)
constexpr std::size_t kIdLength = 8;      // 32 random bits in hex

bool is_hex(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); }

// The lease a name belongs to (".raycast-XXXXXXXX", followed by nothing, '-' or '.'), or "".
std::string lease_of(const std::string& name) {
  const std::size_t end = kPrefixLength + kIdLength;
  if (name.size() < end || name.compare(0, kPrefixLength, kLeasePrefix) != 0) return "";
  for (std::size_t i = kPrefixLength; i < end; ++i)
    if (!is_hex(name[i])) return "";
  if (name.size() > end && name[end] != '-' && name[end] != '.') return "";
  return name.substr(0, end);
}

std::vector<std::string> entry_names(int dir_fd) {
  std::vector<std::string> names;
  const int fd = ::dup(dir_fd);
  if (fd < 0) return names;
  DIR* folder = ::fdopendir(fd);
  if (!folder) {
    ::close(fd);
    return names;
  }
  ::rewinddir(folder);
  while (const dirent* entry = ::readdir(folder)) names.emplace_back(entry->d_name);
  ::closedir(folder);
  return names;
}

bool is_regular_file(int dir_fd, const std::string& name) {
  struct stat status;
  return ::fstatat(dir_fd, name.c_str(), &status, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(status.st_mode);
}

}  // namespace

WriterLease::WriterLease(int dir_fd, const std::string& shown_dir) : dir_fd_(dir_fd) {
  std::random_device seed;
  std::mt19937 random(seed());
  for (;;) {
    char name[32];
    std::snprintf(name, sizeof name, "%s%08x", kLeasePrefix, unsigned(random()));
    fd_ = ::openat(dir_fd_, name, O_RDONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd_ >= 0) {
      lease_name_ = name;
      break;
    }
    if (errno != EEXIST) throw FileError(shown_dir + ": cannot write into it: " + std::strerror(errno));
  }
  ::flock(fd_, LOCK_EX);  // a new file: nobody else can hold it yet
}

WriterLease::~WriterLease() {
  for (const std::string& name : temporaries_) ::unlinkat(dir_fd_, name.c_str(), 0);
  ::unlinkat(dir_fd_, lease_name_.c_str(), 0);
  ::close(fd_);
}

std::string WriterLease::temporary_name(const std::string& name) {
  temporaries_.push_back(lease_name_ + (name.front() == '.' ? "" : "-") + name);
  return temporaries_.back();
}

void remove_abandoned_temporaries(int dir_fd) {
  std::map<std::string, std::vector<std::string>> by_lease;  // lease -> its temporary files
  for (const std::string& name : entry_names(dir_fd)) {
    const std::string lease = lease_of(name);
    if (!lease.empty()) by_lease[lease];
    if (!lease.empty() && name != lease) by_lease[lease].push_back(name);
  }
  for (const auto& [lease, temporaries] : by_lease) {
    // A lease nobody holds, or temporary files whose lease is gone, belong to a writer that died.
    const int fd = ::openat(dir_fd, lease.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      continue;  // held: a writer at work
    }
    for (const std::string& name : temporaries)
      if (is_regular_file(dir_fd, name)) ::unlinkat(dir_fd, name.c_str(), 0);
    if (fd >= 0) {
      if (is_regular_file(dir_fd, lease)) ::unlinkat(dir_fd, lease.c_str(), 0);
      ::close(fd);
    }
  }
}

}  // namespace raycast
