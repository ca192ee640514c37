#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "scene/mesh_loader.h"
#include "shape_test_support.h"
#include "shapes/triangle.h"
#include "test_values.h"

namespace {

using raycast::Box3;
using raycast::LoadedMesh;
using raycast::Ray;
using raycast::require_near;
using raycast::Vec3;

Box3 bounds_of(const LoadedMesh& mesh) {
  Box3 box;  // empty
  for (const auto& triangle : mesh.triangles) box.extend(triangle->bounds());
  return box;
}

// The hit of the ray with the mesh nearest its origin.
std::optional<raycast::Hit> closest_hit(const LoadedMesh& mesh, const Ray& ray) {
  std::optional<raycast::Hit> best;
  raycast::Interval interval;
  for (const auto& triangle : mesh.triangles) {
    if (auto hit = triangle->intersect(ray, interval)) {
      interval.max = hit->t;
      best = hit;
    }
  }
  return best;
}

}  // namespace

TEST_CASE("Mesh loader: an OBJ tetrahedron keeps its four faces and vertices", "[scene][mesh]") {
  const LoadedMesh mesh = raycast::load_mesh(raycast::kTestData + "/tetrahedron.obj", Eigen::Affine3d::Identity());
  REQUIRE(mesh.triangles.size() == 4);
  REQUIRE(mesh.degenerate_skipped == 0);
  const Box3 box = bounds_of(mesh);
  require_near(box.min(), Vec3(0, 0, 0));
  require_near(box.max(), Vec3(1, 1, 1));
}

TEST_CASE("Mesh loader: the triangles of a mesh share one TriangleMesh and its vertices", "[scene][mesh]") {
  // The OBJ reader gives every face corner its own vertex (12); the generated smooth normals
  // are one per position, so the four corners of the tetrahedron are stored once each.
  const LoadedMesh mesh = raycast::load_mesh(raycast::kTestData + "/tetrahedron.obj", Eigen::Affine3d::Identity());
  REQUIRE(mesh.mesh);
  CHECK(mesh.mesh->positions.size() == 4);
  CHECK(mesh.mesh->normals.size() == 4);
  REQUIRE(mesh.mesh->faces.size() == 4);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto* triangle = dynamic_cast<const raycast::Triangle*>(mesh.triangles[i].get());
    REQUIRE(triangle != nullptr);
    CHECK(&triangle->mesh() == mesh.mesh.get());
    CHECK(triangle->face() == i);
  }
  // Faces 1 3 2 and 1 2 4 of the file share their first corner, the origin: one stored vertex.
  CHECK(mesh.mesh->faces[0][0] == mesh.mesh->faces[1][0]);
  CHECK(mesh.mesh->positions[mesh.mesh->faces[0][0]] == Vec3(0, 0, 0));
  // A reference and a face number, not copies: at most a vtable pointer, a pointer, an index
  // and a flag (three words), where the copies of vertices, normals and edges took 208 bytes.
  STATIC_REQUIRE(sizeof(raycast::Triangle) <= 3 * sizeof(void*));
}

TEST_CASE("Mesh loader: a PLY cube's eight vertices are stored once for its twelve triangles", "[scene][mesh]") {
  const LoadedMesh mesh = raycast::load_mesh(raycast::kTestData + "/cube.ply", Eigen::Affine3d::Identity());
  REQUIRE(mesh.triangles.size() == 12);
  CHECK(mesh.mesh->positions.size() == 8);
}

TEST_CASE("Mesh loader: world_from_file moves every vertex", "[scene][mesh]") {
  // Translate(1,2,3) Scale(2) Rotate(z 90): z 90 maps (x,y,z) to (-y,x,z), so the vertices
  // (0,0,0) (1,0,0) (0,1,0) (0,0,1) become (0,0,0) (0,1,0) (-1,0,0) (0,0,1), then
  // (0,0,0) (0,2,0) (-2,0,0) (0,0,2) scaled, then (1,2,3) (1,4,3) (-1,2,3) (1,2,5).
  Eigen::Affine3d world_from_file = Eigen::Affine3d::Identity();
  world_from_file.translate(Vec3(1, 2, 3));
  world_from_file.scale(2.0);
  world_from_file.rotate(Eigen::AngleAxisd(EIGEN_PI / 2, Vec3::UnitZ()).toRotationMatrix());
  const LoadedMesh mesh = raycast::load_mesh(raycast::kTestData + "/tetrahedron.obj", world_from_file);
  REQUIRE(mesh.triangles.size() == 4);
  const Box3 box = bounds_of(mesh);
  require_near(box.min(), Vec3(-1, 2, 3));
  require_near(box.max(), Vec3(1, 4, 5));
}

TEST_CASE("Mesh loader: an ASCII PLY cube of six quads becomes twelve triangles", "[scene][mesh]") {
  const Eigen::Affine3d down(Eigen::Translation3d(0, 0, -5));
  const LoadedMesh mesh = raycast::load_mesh(raycast::kTestData + "/cube.ply", down);
  REQUIRE(mesh.triangles.size() == 12);
  const Box3 box = bounds_of(mesh);
  require_near(box.min(), Vec3(0, 0, -5));
  require_near(box.max(), Vec3(1, 1, -4));
  // A ray down the middle of the cube enters its top face z = 1 - 5 = -4 at t = 10 - (-4) = 14.
  const auto hit = closest_hit(mesh, Ray{Vec3(0.5, 0.5, 10), Vec3(0, 0, -1)});
  REQUIRE(hit);
  REQUIRE(hit->t == Approx(14));
}

TEST_CASE("Mesh loader: a DirectX frame hierarchy applies each node's transform inside world_from_file",
          "[scene][mesh]") {
  // frames.x: the triangle (0,0,0) (1,0,0) (0,1,0) scaled by 2 in the inner frame, moved by
  // (10,0,0) in the outer one: (10,0,0) (12,0,0) (10,2,0).
  const LoadedMesh plain = raycast::load_mesh(raycast::kTestData + "/frames.x", Eigen::Affine3d::Identity());
  REQUIRE(plain.triangles.size() == 1);
  require_near(bounds_of(plain).min(), Vec3(10, 0, 0));
  require_near(bounds_of(plain).max(), Vec3(12, 2, 0));
  // world_from_file acts after the nodes: scaling by 3 gives (30,0,0) .. (36,6,0); applying it
  // before the outer translation would give (10,0,0) .. (16,6,0) instead.
  const LoadedMesh scaled = raycast::load_mesh(raycast::kTestData + "/frames.x", Eigen::Affine3d(Eigen::Scaling(3.0)));
  require_near(bounds_of(scaled).min(), Vec3(30, 0, 0));
  require_near(bounds_of(scaled).max(), Vec3(36, 6, 0));
}

TEST_CASE("Mesh loader: a file without normals gets smooth unit normals", "[scene][mesh]") {
  const LoadedMesh mesh = raycast::load_mesh(raycast::kTestData + "/tetrahedron.obj", Eigen::Affine3d::Identity());
  // Near the origin the bottom face's normal is the origin's vertex normal: the mean of the
  // three faces meeting there, -X, -Y and -Z, i.e. -(1,1,1)/sqrt(3). A flat normal would be -Z.
  const auto corner = closest_hit(mesh, Ray{Vec3(1e-3, 1e-3, -1), Vec3(0, 0, 1)});
  REQUIRE(corner);
  REQUIRE(corner->normal.norm() == Approx(1).epsilon(1e-12));
  require_near(corner->normal, -Vec3(1, 1, 1).normalized(), 1e-2);
  // Each unit point's normal is the mean of its three faces' normals: for (1,0,0) these are
  // -Z, -Y and (1,1,1)/sqrt(3), summing to (a, b, b) with a = 1/sqrt(3), b = 1/sqrt(3) - 1.
  // The ray down through (0.3, 0.3) meets the slanted face x + y + z = 1 at z = 0.4, where the
  // weights of (1,0,0), (0,1,0), (0,0,1) are 0.3, 0.3, 0.4, and blends their unit normals.
  const double a = 1 / std::sqrt(3.0);
  const double b = a - 1;
  const Vec3 n1 = Vec3(a, b, b).normalized();
  const Vec3 n2 = Vec3(b, a, b).normalized();
  const Vec3 n3 = Vec3(b, b, a).normalized();
  const auto middle = closest_hit(mesh, Ray{Vec3(0.3, 0.3, 5), Vec3(0, 0, -1)});
  REQUIRE(middle);
  REQUIRE(middle->t == Approx(4.6));
  REQUIRE(middle->normal.norm() == Approx(1).epsilon(1e-12));
  require_near(middle->normal, (0.3 * n1 + 0.3 * n2 + 0.4 * n3).normalized(), 1e-6);
}

TEST_CASE("Mesh loader: file normals follow the inverse transpose of a non-uniform scale", "[scene][mesh]") {
  // slanted_normals.obj: the face (0,0,0) (1,-1,0) (0,0,1) with normals (1,1,0)/sqrt(2).
  // Scaling x by 2 gives (0,0,0) (2,-1,0) (0,0,1), whose face normal is
  // (2,-1,0) x (0,0,1) = (-1,-2,0), so +-(1,2,0)/sqrt(5); the inverse transpose
  // diag(1/2,1,1) takes (1,1,0) to (1/2,1,0), the same direction.
  const Eigen::Affine3d stretch(Eigen::Scaling(2.0, 1.0, 1.0));
  const LoadedMesh mesh = raycast::load_mesh(raycast::kTestData + "/slanted_normals.obj", stretch);
  REQUIRE(mesh.triangles.size() == 1);
  const Vec3 expected = Vec3(1, 2, 0).normalized();
  const Vec3 centroid = Vec3(2, -1, 1) / 3;
  const auto hit = closest_hit(mesh, Ray{centroid + 3 * expected, -expected});
  REQUIRE(hit);
  REQUIRE(hit->t == Approx(3));
  require_near(hit->normal, expected, 1e-7);
}

TEST_CASE("Mesh loader: zero-area faces are skipped and counted, lines are not faces", "[scene][mesh]") {
  const LoadedMesh mesh = raycast::load_mesh(raycast::kTestData + "/degenerate_face.obj", Eigen::Affine3d::Identity());
  REQUIRE(mesh.triangles.size() == 1);
  REQUIRE(mesh.degenerate_skipped == 1);
  require_near(bounds_of(mesh).max(), Vec3(1, 1, 0));
}

TEST_CASE("Mesh loader: a transform that flattens the mesh makes every face degenerate", "[scene][mesh]") {
  const Eigen::Affine3d flatten(Eigen::Scaling(1.0, 1.0, 0.0));
  // Projected onto z = 0 the bottom and slanted faces keep their area; the two side faces,
  // x = 0 and y = 0, collapse onto lines.
  const LoadedMesh mesh = raycast::load_mesh(raycast::kTestData + "/tetrahedron.obj", flatten);
  REQUIRE(mesh.triangles.size() == 2);
  REQUIRE(mesh.degenerate_skipped == 2);
}

TEST_CASE("Mesh loader: missing, unreadable and non-mesh files are MeshErrors", "[scene][mesh]") {
  const Eigen::Affine3d identity = Eigen::Affine3d::Identity();
  REQUIRE_THROWS_WITH(raycast::load_mesh(raycast::kTestData + "/no_such_mesh.obj", identity),
                      Catch::Contains("no_such_mesh.obj") && Catch::Contains("no such file"));
  REQUIRE_THROWS_WITH(raycast::load_mesh(raycast::kTestData, identity), Catch::Contains("not a regular file"));
  REQUIRE_THROWS_AS(raycast::load_mesh(raycast::kTestData + "/not_a_mesh.obj", identity), raycast::MeshError);
  REQUIRE_THROWS_WITH(raycast::load_mesh(raycast::kTestData + "/lines_only.obj", identity),
                      Catch::Contains("lines_only.obj") && Catch::Contains("no triangles"));
  REQUIRE_THROWS_AS(raycast::load_mesh(raycast::kTestData + "/tetra_scene.scn", identity), raycast::MeshError);
  REQUIRE_THROWS_AS(raycast::load_mesh("/dev/null", identity), raycast::MeshError);
}
