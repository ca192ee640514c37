#include "core/folder_lock.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/atomic_file.h"

namespace raycast {

FolderLock::FolderLock(int dir_fd, const std::string& shown_dir) : dir_fd_(dir_fd) {
  const auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    throw FileError(shown_dir + "/" + kLockFileName + ": cannot " + what + ": " + reason);
  };
  for (;;) {
    // Read-only is enough for flock, so another user who may write the folder can lock it too.
    fd_ = ::openat(dir_fd_, kLockFileName, O_RDONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd_ < 0) fail("open the folder's lock");
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) fail("lock the folder");
    // The file may have been removed (or replaced) while this writer waited for it: then the
    // lock it holds guards nothing, and it must take the lock of the file that is there now.
    struct stat held, named;
    if (::fstat(fd_, &held) != 0) fail("lock the folder");
    if (::fstatat(dir_fd_, kLockFileName, &named, AT_SYMLINK_NOFOLLOW) == 0 && named.st_ino == held.st_ino &&
        named.st_dev == held.st_dev)
      return;
    ::close(fd_);
    fd_ = -1;
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing lets the lock go
}

void FolderLock::remove_lock_file() { ::unlinkat(dir_fd_, kLockFileName, 0); }

}  // namespace raycast
