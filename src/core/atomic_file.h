// Writing a file so that readers see either the old file or the whole new one, never a part.
#pragma once

#include <stdexcept>
#include <string>

namespace raycast {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes bytes to a temporary file in path's folder, then renames it over path.
// Throws FileError naming the path and the system's reason; leaves no temporary file behind.
void write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace raycast
