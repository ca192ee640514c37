#include "scratch_file.h"

#include <fstream>
#include <stdexcept>

#include "../support/temp_dir.h"

namespace raycast {
namespace {

struct ScratchFolder {
  std::filesystem::path path = fresh_temp_dir("raycast_fuzz", "inputs");
  // The mesh loader's child process leaves with _exit, so only this process removes the folder.
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

}  // namespace

const std::filesystem::path& scratch_folder() {
  static const ScratchFolder folder;
  return folder.path;
}

std::string write_scratch_file(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path path = scratch_folder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  out.close();
  // A short file would be a different input than the one libFuzzer saves: stop rather than mislead.
  if (!out) throw std::runtime_error("cannot write the fuzz input to " + path.string());
  return path.string();
}

}  // namespace raycast
