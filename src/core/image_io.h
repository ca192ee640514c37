// PNG and PFM files: writing the renderer's images, and reading them back (for tests).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace raycast {

// A PNG file's bytes: 8-bit RGB, top row first. Throws FileError if rgb is not width x height x 3.
std::string png_bytes(int width, int height, const std::vector<std::uint8_t>& rgb);

// A portable float map's bytes: channels is 1 (grey, "Pf") or 3 (colour, "PF"); values are
// bottom row first, as the format stores them, little-endian. Throws FileError on a size mismatch.
std::string pfm_bytes(int width, int height, int channels, const std::vector<float>& values);

// png_bytes and pfm_bytes written to one file atomically (atomic_file.h). Throw FileError.
void write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);
void write_pfm(const std::string& path, int width, int height, int channels, const std::vector<float>& values);

struct FloatImage {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<float> values;  // bottom row first
};

struct ByteImage {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::uint8_t> values;  // top row first
};

// Readers for tests, tools and --check; throw FileError naming the file and what was expected
// on anything malformed. read_pfm takes either byte order (the scale's sign).
FloatImage read_pfm(const std::string& path);
ByteImage read_png(const std::string& path);

}  // namespace raycast
