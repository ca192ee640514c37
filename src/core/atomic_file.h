// Writing a file so that readers see either the old file or the whole new one, never a part.
#pragma once

#include <stdexcept>
#include <string>

namespace raycast {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes bytes to a temporary file in path's folder, flushes it to the disk, then renames it
// over path. Throws FileError naming the path and the system's reason; leaves no temporary file
// behind. (A set of files that belong together goes through OutputFolder instead.)
void write_file_atomically(const std::string& path, const std::string& bytes);

// Writes all of bytes to the open file fd and flushes them to the disk (fsync), so that a
// rename after it never publishes a file whose data a crash could still lose. Returns 0, or the
// errno of the first failure.
int write_all_and_sync(int fd, const std::string& bytes);

}  // namespace raycast
