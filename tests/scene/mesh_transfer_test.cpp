// The mesh as bytes through the loader's pipe: what is encoded decodes to the very same mesh, the
// encoding's size is what its layout says, and anything but a whole encoding is refused.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "scene/mesh_transfer.h"

using namespace raycast;

namespace {

// A closed tetrahedron over four shared vertices, with values a text round trip would change:
// -0, a denormal, the largest double, a NaN normal.
TriangleMesh tetrahedron() {
  TriangleMesh mesh;
  mesh.positions = {Vec3(0, 0, 0), Vec3(1, -0.0, 1e-310), Vec3(0.1, 0.2, std::numeric_limits<double>::max()),
                    Vec3(-3, 1.0 / 3, 7)};
  mesh.normals = {Vec3(0, 0, 1), Vec3(0.6, 0.8, 0), Vec3::Zero(), Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0)};
  mesh.faces = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
  return mesh;
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

bool same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
  if (a.positions.size() != b.positions.size() || a.normals.size() != b.normals.size() || a.faces != b.faces)
    return false;
  for (std::size_t i = 0; i < a.positions.size(); ++i)
    if (!same_bits(a.positions[i], b.positions[i]) || !same_bits(a.normals[i], b.normals[i])) return false;
  return true;
}

std::string encoded(const TriangleMesh& mesh, std::size_t degenerate_skipped) {
  std::string bytes;
  encode_mesh(mesh, degenerate_skipped, bytes);
  return bytes;
}

}  // namespace

TEST_CASE("Mesh transfer: a mesh encoded and decoded is the same mesh bit for bit, with its skipped count",
          "[scene][mesh_transfer]") {
  const TriangleMesh mesh = tetrahedron();
  TriangleMesh decoded;
  std::size_t skipped = 0;
  REQUIRE(decode_mesh(encoded(mesh, 12345), decoded, skipped));
  CHECK(same_mesh(decoded, mesh));
  CHECK(skipped == 12345);
  CHECK(decoded.faces[3] == TriangleMesh::Face{2, 3, 0});
}

TEST_CASE("Mesh transfer: the encoding is three counts, then positions, normals and faces as they lie in memory",
          "[scene][mesh_transfer]") {
  // 3 counts of 8 bytes, 4 positions and 4 normals of 24, 4 faces of 12: 24 + 192 + 48.
  const std::string bytes = encoded(tetrahedron(), 7);
  CHECK(bytes.size() == 264);
  std::uint64_t counts[3];
  std::memcpy(counts, bytes.data(), sizeof counts);
  CHECK(counts[0] == 4);
  CHECK(counts[1] == 4);
  CHECK(counts[2] == 7);
  // An empty mesh is its counts alone.
  TriangleMesh empty, decoded = tetrahedron();
  const std::string none = encoded(empty, 3);
  CHECK(none.size() == 24);
  std::size_t skipped = 0;
  REQUIRE(decode_mesh(none, decoded, skipped));
  CHECK((decoded.positions.empty() && decoded.normals.empty() && decoded.faces.empty()));  // what it held is gone
  CHECK(skipped == 3);
}

TEST_CASE("Mesh transfer: encode_mesh appends, keeping what the buffer held", "[scene][mesh_transfer]") {
  std::string bytes = "header";
  encode_mesh(tetrahedron(), 1, bytes);
  REQUIRE(bytes.size() == 6 + 264);
  CHECK(bytes.compare(0, 6, "header") == 0);
  TriangleMesh decoded;
  std::size_t skipped = 0;
  REQUIRE(decode_mesh(bytes.substr(6), decoded, skipped));
  CHECK(same_mesh(decoded, tetrahedron()));
}

TEST_CASE("Mesh transfer: an encoding cut short anywhere, or with a byte too many, is refused",
          "[scene][mesh_transfer]") {
  const std::string bytes = encoded(tetrahedron(), 0);
  TriangleMesh decoded;
  std::size_t skipped = 99;
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    INFO("the first " << cut << " bytes");
    CHECK_FALSE(decode_mesh(bytes.substr(0, cut), decoded, skipped));
  }
  CHECK_FALSE(decode_mesh(bytes + '\0', decoded, skipped));
  CHECK(skipped == 99);  // set only by a decoding that is accepted
}

TEST_CASE("Mesh transfer: a face naming a vertex past the last is refused, the last itself is not",
          "[scene][mesh_transfer]") {
  TriangleMesh mesh = tetrahedron();
  TriangleMesh decoded;
  std::size_t skipped = 0;
  mesh.faces[2] = {1, 3, 4};  // there are vertices 0 to 3
  CHECK_FALSE(decode_mesh(encoded(mesh, 0), decoded, skipped));
  mesh.faces[2] = {1, 3, std::numeric_limits<std::uint32_t>::max()};
  CHECK_FALSE(decode_mesh(encoded(mesh, 0), decoded, skipped));
  mesh.faces[2] = {3, 3, 3};
  CHECK(decode_mesh(encoded(mesh, 0), decoded, skipped));
}

TEST_CASE("Mesh transfer: counts that promise more than the bytes hold are refused without allocating for them",
          "[scene][mesh_transfer]") {
  const std::string bytes = encoded(tetrahedron(), 0);
  for (const std::uint64_t promised :
       {std::uint64_t(5), std::uint64_t(1) << 40, std::uint64_t(1) << 62, std::numeric_limits<std::uint64_t>::max()}) {
    for (int which = 0; which < 2; ++which) {  // the vertices' count, then the faces'
      INFO("count " << which << " set to " << promised);
      std::string changed = bytes;
      std::memcpy(&changed[std::size_t(which) * 8], &promised, sizeof promised);
      TriangleMesh decoded;
      std::size_t skipped = 0;
      bool accepted = true;
      REQUIRE_NOTHROW(accepted = decode_mesh(changed, decoded, skipped));
      CHECK_FALSE(accepted);
    }
  }
}
