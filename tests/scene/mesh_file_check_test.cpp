// check_mesh_file on its own: the bytes a binary PLY header promises, added up by hand, against
// the bytes after it; the end_header line; and what it lets through untouched.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "scene/mesh_file_check.h"
#include "scene/mesh_loader.h"
#include "temp_dir.h"

using namespace raycast;
using Catch::Contains;
using Catch::StartsWith;
namespace fs = std::filesystem;

namespace {

// Three float vertices (12 bytes each) and one face, a list of a uchar count and int indices:
// at least 3 * 12 + 1 * 1 = 37 bytes after the header, and 3 * 12 + 1 + 3 * 4 = 49 for the face
// it means.
const std::string kTriangleHeader =
    "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

fs::path write_file(const fs::path& dir, const std::string& name, const std::string& bytes) {
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string refusal(const fs::path& path) {
  try {
    check_mesh_file(path.string());
  } catch (const MeshError& error) {
    return error.what();
  }
  return "";
}

}  // namespace

TEST_CASE("Mesh file check: a file that is not PLY passes unread, with its size", "[scene][mesh_file_check]") {
  const fs::path dir = fresh_temp_dir("raycast_mesh_check", "not_ply");
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  CHECK(check_mesh_file(write_file(dir, "a.obj", obj).string()) == obj.size());
  CHECK(check_mesh_file(write_file(dir, "b.x", "xof 0303txt 0032\n").string()) == 17);
  CHECK(check_mesh_file(write_file(dir, "c.bin", std::string(5, '\0')).string()) == 5);
  CHECK(check_mesh_file(write_file(dir, "pl", "pl").string()) == 2);  // too short for the magic
  fs::remove_all(dir);
}

TEST_CASE("Mesh file check: a missing or empty file is a MeshError naming it", "[scene][mesh_file_check]") {
  const fs::path dir = fresh_temp_dir("raycast_mesh_check", "missing");
  const std::string missing = (dir / "gone.ply").string();
  CHECK_THROWS_AS(check_mesh_file(missing), MeshError);
  CHECK_THAT(refusal(missing), StartsWith("cannot read mesh '" + missing + "': "));
  const fs::path empty = write_file(dir, "empty.ply", "");
  CHECK(refusal(empty) == "cannot read mesh '" + empty.string() + "': the file is empty");
  fs::remove_all(dir);
}

TEST_CASE("Mesh file check: a binary PLY needs at least the bytes its elements take, and passes with them",
          "[scene][mesh_file_check]") {
  const fs::path dir = fresh_temp_dir("raycast_mesh_check", "binary");
  const std::string whole = kTriangleHeader + std::string(49, '\0');
  CHECK(check_mesh_file(write_file(dir, "whole.ply", whole).string()) == whole.size());
  // 37 bytes: an empty face list would fit, so the check, a lower bound, lets it by.
  CHECK_NOTHROW(check_mesh_file(write_file(dir, "least.ply", kTriangleHeader + std::string(37, '\0')).string()));
  const fs::path short_by_one = write_file(dir, "short.ply", kTriangleHeader + std::string(36, '\0'));
  CHECK(refusal(short_by_one) == "cannot read mesh '" + short_by_one.string() +
                                     "': the PLY header's elements need at least 37 bytes, but only 36 follow it: the "
                                     "file is cut short or damaged");
  // Big-endian files are checked the same way.
  std::string big_endian = kTriangleHeader + std::string(36, '\0');
  big_endian.replace(big_endian.find("little"), 6, "big");
  CHECK_THAT(refusal(write_file(dir, "big.ply", big_endian)), Contains("need at least 37 bytes, but only 36"));
  fs::remove_all(dir);
}

TEST_CASE("Mesh file check: an element count too large for the file is refused before the bytes are added up",
          "[scene][mesh_file_check]") {
  // 2^64 - 1 vertices of 12 bytes: their product would wrap around to a small number.
  const fs::path dir = fresh_temp_dir("raycast_mesh_check", "huge_count");
  std::string header = kTriangleHeader;
  header.replace(header.find("vertex 3"), 8, "vertex 18446744073709551615");
  const fs::path path = write_file(dir, "huge.ply", header + std::string(49, '\0'));
  CHECK(refusal(path) == "cannot read mesh '" + path.string() +
                             "': the PLY header promises 18446744073709551615 vertex elements, more than the 49 bytes "
                             "after the header can hold: the file is cut short or damaged");
  fs::remove_all(dir);
}

TEST_CASE("Mesh file check: an ASCII PLY's counts are not checked against its size, but its header still is",
          "[scene][mesh_file_check]") {
  const fs::path dir = fresh_temp_dir("raycast_mesh_check", "ascii");
  const std::string ascii = "ply\nformat ascii 1.0\nelement vertex 1000000\nproperty float x\nend_header\n0\n";
  CHECK(check_mesh_file(write_file(dir, "ascii.ply", ascii).string()) == ascii.size());
  const fs::path no_count = write_file(dir, "no_count.ply", "ply\nformat ascii 1.0\nelement vertex\nend_header\n");
  CHECK(refusal(no_count) == "cannot read mesh '" + no_count.string() +
                                 "': a PLY element line without a count: "
                                 "element vertex");
  fs::remove_all(dir);
}

TEST_CASE("Mesh file check: end_header must stand alone on a line, blanks and a CR after it allowed",
          "[scene][mesh_file_check]") {
  const fs::path dir = fresh_temp_dir("raycast_mesh_check", "end_header");
  const std::string start = "ply\nformat ascii 1.0\nelement vertex 0\n";
  CHECK_NOTHROW(check_mesh_file(write_file(dir, "blanks.ply", start + "end_header \t\r\n").string()));
  for (const char* ending : {"end_headerx\n", "end_header", "end header\n", " end_header\n", "comment end_header\n"}) {
    INFO("[" << ending << "]");
    CHECK_THAT(refusal(write_file(dir, "bad.ply", start + ending)), Contains("the PLY header has no end_header line"));
  }
  // The magic in any case is taken as PLY, as Assimp takes it.
  CHECK_THAT(refusal(write_file(dir, "upper.ply", "PlY\nformat ascii 1.0\n")),
             Contains("the PLY header has no end_header line"));
  fs::remove_all(dir);
}
