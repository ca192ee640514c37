// Mesh files that Debian's Assimp hangs, crashes or aborts on (tests/data/broken/, see its
// README): each is a scene error naming the scene, the line and what is wrong, within seconds,
// and the process that loaded it carries on.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "core/sanitizers.h"
#include "scene/scene_file.h"

using namespace raycast;

namespace {

const std::string kBroken = std::string(RAYCAST_TEST_DATA_DIR) + "/broken/";

// The error of a scene whose line 3 is `mesh FILE`.
std::string scene_error_for(const std::string& mesh_file) {
  const std::filesystem::path scene =
      std::filesystem::temp_directory_path() / ("raycast_broken_" + std::to_string(::getpid()) + ".scn");
  std::ofstream(scene) << "screen 8 6\ncamera 0 0 5 0.5\nmesh " << kBroken + mesh_file << " 0 0 0 1\n";
  std::vector<std::string> warnings;
  std::string message = "(loaded)";
  try {
    load_scene(scene.string(), warnings);
  } catch (const SceneError& error) {
    message = error.what();
  }
  std::filesystem::remove(scene);
  return message.find(scene.string() + ":3: mesh: cannot read mesh '" + kBroken + mesh_file + "': ") == 0
             ? message.substr(message.find("': ") + 3)
             : "(not a line-3 mesh error) " + message;
}

struct Case {
  const char* file;
  const char* reason;  // the start of what the message says is wrong
};

}  // namespace

TEST_CASE("Broken meshes: each is a clear error at its scene line within seconds", "[mesh][isolation]") {
  const Case cases[] = {
    {"no-end-header.ply", "the PLY header has no end_header line"},
    {"truncated-bunny.ply", "the PLY header has no end_header line"},
    {"no-end-header-crlf.ply", "the PLY header has no end_header line"},
    {"end-header-with-trailing-text.ply", "the PLY header has no end_header line"},
    {"segv-in-reader.ply", "the PLY header has no end_header line"},
    {"triangulate-assert.ply", "the reader (Assimp) failed: it aborted"},
    {"triangulate-assert.x", "the reader (Assimp) failed: it aborted"},
#if !defined(RAYCAST_UNDER_ASAN)  // under ASan the child has no address-space limit
    {"huge-allocation.x", "the reader (Assimp) failed: it needs more memory than the"},
#endif
  };
  for (const Case& c : cases) {
    INFO(c.file);
    const auto start = std::chrono::steady_clock::now();
    const std::string reason = scene_error_for(c.file);
    CHECK(reason.rfind(c.reason, 0) == 0);
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
  }
}

TEST_CASE("Broken meshes: an empty file, and a binary PLY that promises more than it holds, are refused by name",
          "[mesh][isolation]") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("raycast_ply_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "empty.ply");
  std::ofstream(dir / "short.ply", std::ios::binary)
      << "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nproperty float y\n"
         "property float z\nend_header\n"
      << std::string(12, '\0');  // one vertex of the promised thousand
  std::vector<std::string> warnings;
  for (const auto& [file, reason] : {std::pair<std::string, std::string>{"empty.ply", "the file is empty"},
                                     {"short.ply", "the PLY header promises 1000 vertex elements"}}) {
    const std::filesystem::path scene = dir / (file + ".scn");
    std::ofstream(scene) << "screen 8 6\ncamera 0 0 5 0.5\nmesh " << file << " 0 0 0 1\n";
    INFO(file);
    try {
      load_scene(scene.string(), warnings);
      FAIL("loaded");
    } catch (const SceneError& error) {
      const std::string message = error.what();
      CHECK(message.find(scene.string() + ":3: ") == 0);
      CHECK(message.find(reason) != std::string::npos);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("Broken meshes: the header check takes a good PLY with Windows line ends and a blank after end_header",
          "[mesh][isolation]") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("raycast_ply_crlf_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "triangle.ply", std::ios::binary)
      << "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\n"
         "element face 1\r\nproperty list uchar int vertex_indices\r\nend_header \r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n"
         "3 0 1 2\r\n";
  std::ofstream(dir / "scene.scn") << "screen 8 6\ncamera 0 0 5 0.5\nmesh triangle.ply 0 0 0 1\n";
  std::vector<std::string> warnings;
  const Scene scene = load_scene((dir / "scene.scn").string(), warnings);
  CHECK(scene.triangle_count == 1);
  std::filesystem::remove_all(dir);
}
