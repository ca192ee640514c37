#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <sys/stat.h>
#include <unistd.h>

namespace raycast {

int write_all_and_sync(int fd, const std::string& bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    written += std::size_t(n);
  }
  return ::fsync(fd) == 0 ? 0 : errno;
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  // mkstemp gives a fresh name in the same folder, so the rename stays on one file system
  // (and is therefore atomic) and two writers never share a temporary file.
  std::string temp_path = path + ".XXXXXX";
  const int fd = mkstemp(temp_path.data());
  if (fd < 0) throw FileError(path + ": cannot create a temporary file: " + std::strerror(errno));

  if (const int error = write_all_and_sync(fd, bytes); error != 0) {
    ::close(fd);
    std::remove(temp_path.c_str());
    throw FileError(path + ": cannot write: " + std::strerror(error));
  }
  // mkstemp creates the file 0600; images are meant to be shared like any other output.
  fchmod(fd, 0644);
  if (::close(fd) != 0 || std::rename(temp_path.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp_path.c_str());
    throw FileError(path + ": cannot write: " + reason);
  }
}

}  // namespace raycast
