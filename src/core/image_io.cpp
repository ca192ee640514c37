#include "core/image_io.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include "core/atomic_file.h"
#include "core/parse_number.h"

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

namespace {

// The header's next white-space separated word, skipping any run of white space before it.
std::string next_header_word(const std::string& bytes, std::size_t& at) {
  while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
  const std::size_t start = at;
  while (at < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[at])) && at - start < 32) ++at;
  return bytes.substr(start, at - start);
}

// Each float's four bytes in the reverse order.
void swap_bytes(std::vector<float>& values) {
  for (float& value : values) {
    std::uint32_t word;
    std::memcpy(&word, &value, sizeof word);
    word = (word >> 24) | ((word >> 8) & 0xff00u) | ((word << 8) & 0xff0000u) | (word << 24);
    std::memcpy(&value, &word, sizeof word);
  }
}

}  // namespace

// The header is "PF" (three channels) or "Pf" (one), the width, the height and the scale, as
// text separated by white space, then exactly one white-space byte before the floats; a
// negative scale means little-endian floats, a positive one big-endian.
FloatImage read_pfm(const std::string& path) {
  const std::string bytes = read_whole_file(path);
  const std::string expected = "; expected a PFM file: PF or Pf, the width, the height and the scale, then the floats";
  std::size_t at = 0;
  const std::string magic = next_header_word(bytes, at);
  if (magic != "PF" && magic != "Pf")
    throw FileError(path + ": starts with '" + magic.substr(0, 8) + "', not PF or Pf" + expected);
  FloatImage image;
  image.channels = magic == "PF" ? 3 : 1;
  const std::string width = next_header_word(bytes, at), height = next_header_word(bytes, at);
  const std::optional<long long> w = parse_whole_number(width, 1, 1 << 20), h = parse_whole_number(height, 1, 1 << 20);
  if (!w || !h) throw FileError(path + ": size '" + width + " " + height + "' is not two whole numbers" + expected);
  const std::string scale_text = next_header_word(bytes, at);
  const std::optional<double> scale = parse_finite_number(scale_text);
  if (!scale || *scale == 0)
    throw FileError(path + ": scale '" + scale_text + "' is not a non-zero number (negative: little-endian)" +
                    expected);
  if (at >= bytes.size()) throw FileError(path + ": ends after its header, before the floats" + expected);
  const std::size_t offset = at + 1;  // one white-space byte ends the header
  image.width = int(*w);
  image.height = int(*h);
  const std::size_t count = std::size_t(*w) * std::size_t(*h) * std::size_t(image.channels);
  if (bytes.size() - offset != count * sizeof(float))
    throw FileError(path + ": holds " + std::to_string(bytes.size() - offset) + " bytes of floats, expected " +
                    std::to_string(count * sizeof(float)) + " (" + width + " x " + height + " x " +
                    std::to_string(image.channels) + " channel" + (image.channels == 1 ? "" : "s") + " x 4 bytes)");
  image.values.resize(count);
  std::memcpy(image.values.data(), bytes.data() + offset, count * sizeof(float));
  const std::uint16_t probe = 1;
  const bool little_endian_machine = *reinterpret_cast<const std::uint8_t*>(&probe) == 1;
  if ((*scale > 0) == little_endian_machine) swap_bytes(image.values);  // a big-endian file here, or the reverse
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
