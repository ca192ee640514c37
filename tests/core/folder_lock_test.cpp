// The folder lock on its own: one holder at a time, between threads and between processes,
// let go when its holder ends or dies, and still one lock after the file was taken back.
#include <catch2/catch.hpp>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/folder_lock.h"
#include "run_raycast.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

int open_folder(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  REQUIRE(fd >= 0);
  return fd;
}

// Whether someone holds the lock of the file now at folder/.raycast-lock: a try from an open of
// its own (flock belongs to the open file, so this process's holders exclude it too).
bool lock_is_held(const fs::path& folder) {
  const int fd = ::open((folder / kLockFileName).c_str(), O_RDONLY | O_CLOEXEC);
  REQUIRE(fd >= 0);
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

void spin_until(const std::atomic<bool>& flag) {
  while (!flag) std::this_thread::yield();
}

}  // namespace

TEST_CASE("Folder lock: the lock file is made in the folder, held while the lock lives and let go after",
          "[core][folder_lock]") {
  const fs::path scratch = fresh_temp_dir("raycast_lock", "held");
  const int dir_fd = open_folder(scratch);
  {
    const FolderLock lock(dir_fd, scratch.string());
    REQUIRE(fs::is_regular_file(scratch / kLockFileName));
    CHECK(lock_is_held(scratch));
  }
  CHECK(fs::exists(scratch / kLockFileName));  // kept for the next writer
  CHECK_FALSE(lock_is_held(scratch));
  { const FolderLock again(dir_fd, scratch.string()); }  // an existing lock file is taken as it is
  ::close(dir_fd);
  fs::remove_all(scratch);
}

TEST_CASE("Folder lock: writers on threads of one process hold it one at a time", "[core][folder_lock]") {
  const fs::path scratch = fresh_temp_dir("raycast_lock", "threads");
  const int dir_fd = open_folder(scratch);
  std::atomic<int> inside{0}, most_inside{0}, entries{0};
  std::vector<std::thread> writers;
  for (int w = 0; w < 4; ++w)
    writers.emplace_back([&] {
      for (int i = 0; i < 200; ++i) {
        const FolderLock lock(dir_fd, scratch.string());
        const int now = ++inside;
        int most = most_inside.load();
        while (now > most && !most_inside.compare_exchange_weak(most, now)) {
        }
        ++entries;
        --inside;
      }
    });
  for (std::thread& writer : writers) writer.join();
  CHECK(entries == 800);
  CHECK(most_inside == 1);
  ::close(dir_fd);
  fs::remove_all(scratch);
}

TEST_CASE("Folder lock: a second holder waits for the first, and gets the lock once the first lets go",
          "[core][folder_lock]") {
  const fs::path scratch = fresh_temp_dir("raycast_lock", "waits");
  const int dir_fd = open_folder(scratch);
  auto first = std::make_unique<FolderLock>(dir_fd, scratch.string());
  std::atomic<bool> second_holds{false}, first_gone{false}, release{false};
  bool second_saw_first_gone = false;
  std::thread second([&] {
    const FolderLock lock(dir_fd, scratch.string());
    second_saw_first_gone = first_gone;  // read only once the lock is taken
    second_holds = true;
    spin_until(release);
  });
  CHECK_FALSE(second_holds);  // cannot be set while the first holds the lock
  first_gone = true;
  first.reset();
  spin_until(second_holds);
  CHECK(second_saw_first_gone);
  CHECK(lock_is_held(scratch));
  release = true;
  second.join();
  CHECK_FALSE(lock_is_held(scratch));
  ::close(dir_fd);
  fs::remove_all(scratch);
}

TEST_CASE("Folder lock: a lock file removed by its holder still gives one lock: a waiter takes the new file's",
          "[core][folder_lock]") {
  const fs::path scratch = fresh_temp_dir("raycast_lock", "removed");
  const int dir_fd = open_folder(scratch);
  auto first = std::make_unique<FolderLock>(dir_fd, scratch.string());
  std::atomic<bool> second_holds{false}, release{false};
  std::thread second([&] {
    // Whether it opened the old file before its removal or makes a new one after, it must end
    // up holding the lock of the file that is there now.
    const FolderLock lock(dir_fd, scratch.string());
    second_holds = true;
    spin_until(release);
  });
  // The second may make a new file the moment the old name is gone, so whether the name exists
  // now is not the first's to tell; the lone writer below checks the removal itself.
  first->remove_lock_file();
  first.reset();
  spin_until(second_holds);
  REQUIRE(fs::exists(scratch / kLockFileName));
  CHECK(lock_is_held(scratch));  // a third writer, opening the name now, would wait
  release = true;
  second.join();
  CHECK_FALSE(lock_is_held(scratch));
  {
    FolderLock alone(dir_fd, scratch.string());
    alone.remove_lock_file();
    CHECK_FALSE(fs::exists(scratch / kLockFileName));
  }
  ::close(dir_fd);
  fs::remove_all(scratch);
}

TEST_CASE("Folder lock: a holder in another process excludes this one, and a killed holder lets the lock go",
          "[core][folder_lock]") {
  const fs::path scratch = fresh_temp_dir("raycast_lock", "process");
  const std::string shown = scratch.string();
  const int dir_fd = open_folder(scratch);
  int locked[2], go[2];
  REQUIRE(::pipe(locked) == 0);
  REQUIRE(::pipe(go) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    try {
      const FolderLock lock(dir_fd, shown);
      const char byte = 'L';
      if (::write(locked[1], &byte, 1) != 1) ::_exit(2);
      char ignored;
      while (::read(go[0], &ignored, 1) < 0 && errno == EINTR) {
      }
    } catch (...) {
      ::_exit(3);  // the parent then reads no byte and fails
    }
    ::_exit(0);  // not reached in the test: the child is killed first
  }
  ::close(locked[1]);
  ::close(go[0]);
  char byte = 0;
  REQUIRE(::read(locked[0], &byte, 1) == 1);
  CHECK(lock_is_held(scratch));
  ::kill(child, SIGKILL);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFSIGNALED(status));
  CHECK_FALSE(lock_is_held(scratch));
  { const FolderLock mine(dir_fd, shown); }
  ::close(locked[0]);
  ::close(go[1]);
  ::close(dir_fd);
  fs::remove_all(scratch);
}

TEST_CASE("Folder lock: a folder or a symbolic link at the lock's name is a FileError naming it, and is not followed",
          "[core][folder_lock]") {
  const fs::path scratch = fresh_temp_dir("raycast_lock", "refused");
  const fs::path out = scratch / "out";
  fs::create_directories(out);
  const int dir_fd = open_folder(out);
  SECTION("a folder") {
    fs::create_directory(out / kLockFileName);
    REQUIRE_THROWS_AS(FolderLock(dir_fd, "shown"), FileError);
    REQUIRE_THROWS_WITH(FolderLock(dir_fd, "shown"),
                        std::string("shown/.raycast-lock: cannot open the folder's lock: ") + std::strerror(EISDIR));
  }
  SECTION("a symbolic link") {
    fs::create_symlink(scratch / "elsewhere", out / kLockFileName);
    REQUIRE_THROWS_WITH(FolderLock(dir_fd, "shown"),
                        std::string("shown/.raycast-lock: cannot open the folder's lock: ") + std::strerror(ELOOP));
    CHECK_FALSE(fs::exists(scratch / "elsewhere"));  // the link's target was not made
  }
  ::close(dir_fd);
  fs::remove_all(scratch);
}
