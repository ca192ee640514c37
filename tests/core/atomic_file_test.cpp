// write_file_atomically: a reader sees the old file or the whole new one, never a part, and a
// failed write leaves the old file as it was and no temporary file behind.
#include <catch2/catch.hpp>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "folder_names.h"
#include "run_raycast.h"
#include "temp_dir.h"

using namespace raycast;
namespace fs = std::filesystem;

namespace {

// Bytes of every value, NULs and newlines among them: what is written must not be read as text.
std::string all_bytes(std::size_t size) {
  std::string bytes(size, '\0');
  for (std::size_t i = 0; i < size; ++i) bytes[i] = char(i * 7 % 256);
  return bytes;
}

// While it lives, no file of this process may grow past limit bytes, and a write that would
// fails with EFBIG instead of raising SIGXFSZ: a full disk, made to order.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t limit) {
    previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    ::getrlimit(RLIMIT_FSIZE, &previous_);
    rlimit lowered = previous_;
    lowered.rlim_cur = limit;
    ::setrlimit(RLIMIT_FSIZE, &lowered);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previous_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit previous_{};
  void (*previous_handler_)(int) = nullptr;
};

}  // namespace

TEST_CASE("Atomic file: a new file holds exactly the bytes written and nothing else is left in the folder",
          "[core][atomic_file]") {
  const fs::path scratch = fresh_temp_dir("raycast_atomic", "new");
  const std::string bytes = all_bytes(300000);
  write_file_atomically((scratch / "image.pfm").string(), bytes);
  CHECK(names_in(scratch) == std::set<std::string>{"image.pfm"});
  CHECK(fs::file_size(scratch / "image.pfm") == bytes.size());
  CHECK(read_text(scratch / "image.pfm") == bytes);
  write_file_atomically((scratch / "empty.txt").string(), "");
  CHECK(fs::file_size(scratch / "empty.txt") == 0);
  CHECK(names_in(scratch) == std::set<std::string>{"image.pfm", "empty.txt"});
  fs::remove_all(scratch);
}

TEST_CASE("Atomic file: a file written over is a new file renamed into place, so an open old one stays whole",
          "[core][atomic_file]") {
  const fs::path scratch = fresh_temp_dir("raycast_atomic", "replace");
  const fs::path path = scratch / "render.json";
  write_file_atomically(path.string(), "old contents");
  const ino_t old_inode = inode_of(path);
  // A reader that opened the old file (here: a second name for it) keeps reading the old bytes.
  fs::create_hard_link(path, scratch / "reader.json");
  write_file_atomically(path.string(), "new");
  CHECK(read_text(path) == "new");
  CHECK(inode_of(path) != old_inode);
  CHECK(read_text(scratch / "reader.json") == "old contents");
  CHECK(names_in(scratch) == std::set<std::string>{"render.json", "reader.json"});
  fs::remove_all(scratch);
}

TEST_CASE("Atomic file: the file may be read by others (0644), not only by its owner as mkstemp makes it",
          "[core][atomic_file]") {
  const fs::path scratch = fresh_temp_dir("raycast_atomic", "mode");
  const fs::path path = scratch / "a.png";
  write_file_atomically(path.string(), "png");
  struct stat status;
  REQUIRE(::stat(path.c_str(), &status) == 0);
  CHECK((status.st_mode & 07777) == 0644);
  CHECK(S_ISREG(status.st_mode));
  fs::remove_all(scratch);
}

TEST_CASE("Atomic file: a folder that does not exist is a FileError naming the path, and nothing is made",
          "[core][atomic_file]") {
  const fs::path scratch = fresh_temp_dir("raycast_atomic", "no_folder");
  const std::string path = (scratch / "missing" / "a.txt").string();
  REQUIRE_THROWS_AS(write_file_atomically(path, "x"), FileError);
  REQUIRE_THROWS_WITH(write_file_atomically(path, "x"),
                      path + ": cannot create a temporary file: " + std::strerror(ENOENT));
  CHECK(names_in(scratch).empty());
  fs::remove_all(scratch);
}

TEST_CASE("Atomic file: when the new file cannot be moved into place, what is there stays and no temporary is left",
          "[core][atomic_file]") {
  // A folder at the file's name: the data is written and synced, and only the rename fails.
  const fs::path scratch = fresh_temp_dir("raycast_atomic", "rename_fails");
  fs::create_directories(scratch / "out.txt");
  write_text(scratch / "out.txt" / "inside", "kept");
  const std::string path = (scratch / "out.txt").string();
  REQUIRE_THROWS_WITH(write_file_atomically(path, "new"), path + ": cannot write: " + std::strerror(EISDIR));
  CHECK(names_in(scratch) == std::set<std::string>{"out.txt"});
  CHECK(read_text(scratch / "out.txt" / "inside") == "kept");
  fs::remove_all(scratch);
}

TEST_CASE("Atomic file: when the disk fills during the write, the old file is intact and no temporary is left",
          "[core][atomic_file]") {
  const fs::path scratch = fresh_temp_dir("raycast_atomic", "disk_full");
  const fs::path path = scratch / "frame.pfm";
  write_file_atomically(path.string(), "the previous frame");
  {
    const FileSizeLimit limit(1000);  // the new file stops growing at 1000 bytes
    REQUIRE_THROWS_WITH(write_file_atomically(path.string(), all_bytes(5000)),
                        path.string() + ": cannot write: " + std::strerror(EFBIG));
  }
  CHECK(read_text(path) == "the previous frame");
  CHECK(names_in(scratch) == std::set<std::string>{"frame.pfm"});
  fs::remove_all(scratch);
}

TEST_CASE("Atomic file: write_all_and_sync writes every byte or returns the first failure's errno",
          "[core][atomic_file]") {
  const fs::path scratch = fresh_temp_dir("raycast_atomic", "write_all");
  const fs::path path = scratch / "data.bin";
  const std::string bytes = all_bytes(70000);  // more than one pipe buffer's worth, in one call
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  REQUIRE(fd >= 0);
  CHECK(write_all_and_sync(fd, bytes) == 0);
  ::close(fd);
  CHECK(read_text(path) == bytes);

  const int read_only = ::open(path.c_str(), O_RDONLY);
  REQUIRE(read_only >= 0);
  CHECK(write_all_and_sync(read_only, "x") == EBADF);
  ::close(read_only);
  CHECK(read_text(path) == bytes);

  const int limited = ::open(path.c_str(), O_WRONLY | O_TRUNC);
  REQUIRE(limited >= 0);
  {
    const FileSizeLimit limit(100);
    CHECK(write_all_and_sync(limited, bytes) == EFBIG);
  }
  ::close(limited);
  CHECK(fs::file_size(path) == 100);  // what fitted went out before the failure was told
  fs::remove_all(scratch);
}
