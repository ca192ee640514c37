// The readers under test take a path, not bytes: each input is written to a file in a folder of
// this process's own, which goes when the process exits normally.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace raycast {

// The folder, made at the first call in the system's temporary folder, named after this process.
const std::filesystem::path& scratch_folder();

// Writes the bytes to scratch_folder() / name, replacing what was there; returns its path.
std::string write_scratch_file(const std::string& name, const std::uint8_t* data, std::size_t size);

}  // namespace raycast
