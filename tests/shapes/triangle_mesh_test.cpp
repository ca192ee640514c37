// TriangleMesh: the vertices a mesh's faces share and the faces as indices into them, and
// add_face, which appends a face over three vertices of its own.
#include <catch2/catch.hpp>

#include "shape_test_support.h"
#include "shapes/triangle.h"
#include "shapes/triangle_mesh.h"

using namespace raycast;

TEST_CASE("Triangle mesh: add_face appends three vertices and a face over them, and returns the face's index",
          "[shapes][triangle_mesh]") {
  TriangleMesh mesh;
  const Vec3 n = Vec3::UnitZ();
  CHECK(mesh.add_face(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), n, n, n) == 0u);
  CHECK(mesh.add_face(Vec3(5, 0, 0), Vec3(6, 0, 0), Vec3(5, 1, 0), -n, n, Vec3::UnitX()) == 1u);
  REQUIRE(mesh.positions.size() == 6);
  REQUIRE(mesh.normals.size() == 6);
  REQUIRE(mesh.faces.size() == 2);
  CHECK(mesh.faces[0] == TriangleMesh::Face{0, 1, 2});
  CHECK(mesh.faces[1] == TriangleMesh::Face{3, 4, 5});
  check_vec(mesh.positions[3], Vec3(5, 0, 0));
  check_vec(mesh.positions[5], Vec3(5, 1, 0));
  check_vec(mesh.normals[3], -n);
  check_vec(mesh.normals[5], Vec3::UnitX());
}

TEST_CASE("Triangle mesh: the normals are stored as given, zero included, one per position",
          "[shapes][triangle_mesh]") {
  // A zero normal means the file's was unusable; the mesh keeps it for the triangle to replace.
  TriangleMesh mesh;
  mesh.add_face(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 2), Vec3::Zero(), Vec3(0.6, 0, 0.8));
  REQUIRE(mesh.normals.size() == mesh.positions.size());
  check_vec(mesh.normals[0], Vec3(0, 0, 2));
  check_vec(mesh.normals[1], Vec3::Zero());
  check_vec(mesh.normals[2], Vec3(0.6, 0, 0.8));
}

TEST_CASE("Triangle mesh: faces over shared vertices, then add_face continues after them", "[shapes][triangle_mesh]") {
  // The unit square in z = 0 as two faces that share the diagonal from (0, 0) to (1, 1).
  TriangleMesh mesh;
  mesh.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  mesh.normals.assign(4, Vec3::UnitZ());
  mesh.faces = {{0, 1, 2}, {0, 2, 3}};
  const Triangle lower(mesh, 0), upper(mesh, 1);
  check_vec(lower.vertex_a(), Vec3(0, 0, 0));
  check_vec(lower.edge_ab(), Vec3(1, 0, 0));
  check_vec(lower.edge_ac(), Vec3(1, 1, 0));
  check_vec(upper.edge_ab(), Vec3(1, 1, 0));
  check_vec(upper.edge_ac(), Vec3(0, 1, 0));
  // (0.75, 0.25) lies in the lower face only, (0.25, 0.75) in the upper only.
  const Ray down_lower{Vec3(0.75, 0.25, 1), -Vec3::UnitZ()}, down_upper{Vec3(0.25, 0.75, 1), -Vec3::UnitZ()};
  CHECK(lower.intersect(down_lower, Interval{}));
  CHECK_FALSE(upper.intersect(down_lower, Interval{}));
  CHECK(upper.intersect(down_upper, Interval{}));
  CHECK_FALSE(lower.intersect(down_upper, Interval{}));

  CHECK(mesh.add_face(Vec3(2, 0, 0), Vec3(3, 0, 0), Vec3(2, 1, 0), Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()) == 2u);
  CHECK(mesh.faces[2] == TriangleMesh::Face{4, 5, 6});
  CHECK(mesh.faces[1] == TriangleMesh::Face{0, 2, 3});  // the shared faces are left as they were
  CHECK(mesh.positions.size() == 7);
}

TEST_CASE("Triangle mesh: a triangle made before later faces were added still reads its own face",
          "[shapes][triangle_mesh]") {
  // A Triangle holds its mesh and face index, not pointers into the vectors, so the vectors may
  // grow (and move) while the scene is read.
  TriangleMesh mesh;
  const Vec3 n = Vec3::UnitZ();
  mesh.add_face(Vec3(0, 0, -2), Vec3(2, 0, -2), Vec3(0, 2, -2), n, n, n);
  const Triangle first(mesh, 0);
  for (int i = 1; i <= 1000; ++i) mesh.add_face(Vec3(i, 0, 0), Vec3(i + 1, 0, 0), Vec3(i, 1, 0), n, n, n);
  check_vec(first.vertex_a(), Vec3(0, 0, -2));
  check_vec(first.edge_ac(), Vec3(0, 2, 0));
  const std::optional<Hit> hit = first.intersect({Vec3(0.5, 0.5, 0), -Vec3::UnitZ()}, Interval{});
  REQUIRE(hit);
  CHECK(hit->t == exactly(2));
}
