// The lock that serialises raycast's writers of one output folder, in one process or several:
// flock(2) on DIR/.raycast-lock. flock belongs to the open file, not the process, so it works
// in PID namespaces (where every run may have the same PID), between two writers in one
// process, on tmpfs, bind mounts and overlayfs, and it is let go when a writer dies.
#pragma once

#include <string>

namespace raycast {

constexpr const char* kLockFileName = ".raycast-lock";

class FolderLock {
 public:
  // Waits for the lock of the folder open as dir_fd. Throws FileError naming shown_dir.
  FolderLock(int dir_fd, const std::string& shown_dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  // Removes the lock file while holding it (a folder raycast made and is taking back). A writer
  // that opened the old file meanwhile sees that it is gone once it holds it, and opens anew.
  void remove_lock_file();

 private:
  int dir_fd_;
  int fd_ = -1;
};

}  // namespace raycast
