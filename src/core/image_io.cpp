#include "core/image_io.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "core/atomic_file.h"

namespace raycast {
namespace {

void append_to_string(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path + ": cannot open for reading");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace

std::string png_bytes(int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (rgb.size() != std::size_t(width) * height * 3) throw FileError("PNG: image size mismatch");
  std::string bytes;
  if (!stbi_write_png_to_func(append_to_string, &bytes, width, height, 3, rgb.data(), width * 3))
    throw FileError("PNG encoding failed");
  return bytes;
}

std::string pfm_bytes(int width, int height, int channels, const std::vector<float>& values) {
  if ((channels != 1 && channels != 3) || values.size() != std::size_t(width) * height * channels)
    throw FileError("PFM: image size mismatch");
  // A negative scale in the header declares little-endian floats, the machine's own order here.
  std::string bytes =
      (channels == 3 ? "PF\n" : "Pf\n") + std::to_string(width) + " " + std::to_string(height) + "\n-1.0\n";
  const std::size_t header = bytes.size();
  bytes.resize(header + values.size() * sizeof(float));
  std::memcpy(&bytes[header], values.data(), values.size() * sizeof(float));
  return bytes;
}

void write_png(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  write_file_atomically(path, png_bytes(width, height, rgb));
}

void write_pfm(const std::string& path, int width, int height, int channels, const std::vector<float>& values) {
  write_file_atomically(path, pfm_bytes(width, height, channels, values));
}

FloatImage read_pfm(const std::string& path) {
  const std::string bytes = read_whole_file(path);
  std::istringstream header(bytes);
  std::string magic;
  FloatImage image;
  double scale = 0;
  header >> magic >> image.width >> image.height >> scale;
  if (!header || (magic != "PF" && magic != "Pf") || image.width <= 0 || image.height <= 0 || scale >= 0)
    throw FileError(path + ": not a little-endian PFM file");
  image.channels = magic == "PF" ? 3 : 1;
  const std::size_t offset = std::size_t(header.tellg()) + 1;  // one white-space byte ends the header
  image.values.resize(std::size_t(image.width) * image.height * image.channels);
  if (bytes.size() != offset + image.values.size() * sizeof(float))
    throw FileError(path + ": PFM data size does not match its header");
  std::memcpy(image.values.data(), bytes.data() + offset, image.values.size() * sizeof(float));
  return image;
}

ByteImage read_png(const std::string& path) {
  ByteImage image;
  unsigned char* pixels = stbi_load(path.c_str(), &image.width, &image.height, &image.channels, 0);
  if (!pixels) throw FileError(path + ": cannot read PNG: " + stbi_failure_reason());
  image.values.assign(pixels, pixels + std::size_t(image.width) * image.height * image.channels);
  stbi_image_free(pixels);
  return image;
}

}  // namespace raycast
