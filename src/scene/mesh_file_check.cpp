#include "scene/mesh_file_check.h"

#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "scene/mesh_loader.h"

namespace raycast {
namespace {

constexpr std::size_t kMaxHeaderBytes = 1 << 16;  // far above any real PLY header

// Bytes of a PLY scalar type, 0 for a name PLY does not have.
std::size_t ply_type_bytes(const std::string& type) {
  static const std::map<std::string, std::size_t> sizes = {{"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},
                                                           {"short", 2}, {"ushort", 2},  {"int16", 2},  {"uint16", 2},
                                                           {"int", 4},   {"uint", 4},    {"int32", 4},  {"uint32", 4},
                                                           {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto found = sizes.find(type);
  return found == sizes.end() ? 0 : found->second;
}

struct PlyElement {
  std::string name;
  std::uintmax_t count = 0;
  std::size_t least_bytes = 0;  // per element in binary: fixed properties, and each list's count
};

[[noreturn]] void refuse(const std::string& file_path, const std::string& reason) {
  throw MeshError("cannot read mesh '" + file_path + "': " + reason);
}

// A PLY header must end in an end_header line (Assimp's reader waits for it forever), and a
// binary file must hold at least the bytes its elements need.
void check_ply(const std::string& file_path, std::ifstream& in, std::uintmax_t file_bytes) {
  std::string header(kMaxHeaderBytes, '\0');
  in.read(&header[0], std::streamsize(header.size()));
  header.resize(std::size_t(in.gcount()));
  // The word alone on its line (trailing blanks and a Windows '\r' allowed): Assimp waits for
  // that token, so "end_headerx" hangs it just as a missing line does.
  std::size_t end = std::string::npos, line_end = std::string::npos;
  for (std::size_t at = header.find("\nend_header"); at != std::string::npos;
       at = header.find("\nend_header", at + 1)) {
    const std::size_t next = header.find('\n', at + 1);
    if (next == std::string::npos) break;
    const std::size_t word_end = at + std::strlen("\nend_header");
    if (header.find_first_not_of(" \t\r", word_end) == next) {
      end = at;
      line_end = next;
      break;
    }
  }
  if (end == std::string::npos)
    refuse(file_path,
           "the PLY header has no end_header line: the file is cut short (an interrupted download?) "
           "or not a PLY file");
  std::istringstream lines(header.substr(0, end));
  std::string line, format;
  std::vector<PlyElement> elements;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      words >> format;
    } else if (keyword == "element") {
      PlyElement element;
      if (!(words >> element.name >> element.count)) refuse(file_path, "a PLY element line without a count: " + line);
      elements.push_back(element);
    } else if (keyword == "property" && !elements.empty()) {
      std::string type;
      words >> type;
      // A list costs at least its count (it may be empty), whose type comes next; a scalar its own size.
      if (type == "list") words >> type;
      elements.back().least_bytes += ply_type_bytes(type);
    }
  }
  if (format.rfind("binary", 0) != 0) return;  // ASCII: element sizes vary too much to say
  const std::uintmax_t after_header = file_bytes - (line_end + 1);
  std::uintmax_t needed = 0;
  for (const PlyElement& element : elements) {
    if (element.least_bytes > 0 && element.count > (after_header + 1) / element.least_bytes)
      refuse(file_path, "the PLY header promises " + std::to_string(element.count) + " " + element.name +
                            " elements, more than the " + std::to_string(after_header) +
                            " bytes after the header can hold: the file is cut short or damaged");
    needed += element.count * element.least_bytes;
  }
  if (needed > after_header)
    refuse(file_path, "the PLY header's elements need at least " + std::to_string(needed) + " bytes, but only " +
                          std::to_string(after_header) + " follow it: the file is cut short or damaged");
}

// What Assimp's PLY reader takes for its format: "ply" in any case, whatever follows (Windows
// line ends too); it hangs on any of them just the same.
bool starts_like_ply(const char magic[3]) {
  for (int i = 0; i < 3; ++i)
    if (std::tolower(static_cast<unsigned char>(magic[i])) != "ply"[i]) return false;
  return true;
}

}  // namespace

std::uintmax_t check_mesh_file(const std::string& file_path) {
  std::error_code error;
  const std::uintmax_t file_bytes = std::filesystem::file_size(file_path, error);
  if (error) refuse(file_path, error.message());
  if (file_bytes == 0) refuse(file_path, "the file is empty");
  std::ifstream in(file_path, std::ios::binary);
  char magic[3] = {};
  in.read(magic, sizeof magic);
  if (in.gcount() == 3 && starts_like_ply(magic)) {
    in.seekg(0);
    check_ply(file_path, in, file_bytes);
  }
  return file_bytes;
}

}  // namespace raycast
