// Our own BVH's structure: every shape in exactly one leaf, every box holding what lies below
// it, leaves no larger than the builder allows. (That it answers as the linear list does is
// accelerator_test.cpp's job, for every kind at once.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "accel/bvh.h"
#include "accel/bvh_build.h"
#include "accel/linear_list.h"
#include "shapes/box.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

using namespace raycast;

namespace {

// Faces added to mesh, which must outlive the shapes.
std::vector<std::unique_ptr<Shape>> random_triangles(TriangleMesh& mesh, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-10, 10), offset(-0.5, 0.5);
  std::vector<std::unique_ptr<Shape>> shapes;
  while (int(shapes.size()) < count) {
    const Vec3 a(coordinate(rng), coordinate(rng), coordinate(rng));
    const Vec3 b = a + Vec3(offset(rng), offset(rng), offset(rng));
    const Vec3 c = a + Vec3(offset(rng), offset(rng), offset(rng));
    const Vec3 n = (b - a).cross(c - a).normalized();
    if (Triangle::is_degenerate(a, b, c)) continue;
    shapes.push_back(std::make_unique<Triangle>(mesh, mesh.add_face(a, b, c, n, n, n)));
  }
  return shapes;
}

bool box_holds(const BinaryNode& outer, const Box3& inner) {
  for (int axis = 0; axis < 3; ++axis)
    if (!(outer.lo[axis] <= inner.min()[axis] && inner.max()[axis] <= outer.hi[axis])) return false;
  return true;
}

Box3 box_of(const BinaryNode& node) {
  return Box3(Vec3(node.lo[0], node.lo[1], node.lo[2]), Vec3(node.hi[0], node.hi[1], node.hi[2]));
}

}  // namespace

TEST_CASE("BVH: every shape lies in exactly one leaf, inside every box above it", "[accel][bvh]") {
  // 40,000 shapes: the top ranges' passes (bounds, bins, partition) are cut into pieces for the
  // cores to share.
  const int count = GENERATE(5000, 40000);
  INFO(count << " triangles");
  TriangleMesh mesh;
  const auto shapes = random_triangles(mesh, count, 3);
  const BvhBuild build = build_bvh(shapes, Bvh::kMaxLeaf);
  REQUIRE(build.order.size() == shapes.size());
  std::vector<int> seen(shapes.size(), 0);
  std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>> todo{{0, {}}};  // node, its ancestors
  std::size_t leaves = 0, slots = 0;
  while (!todo.empty()) {
    const auto [index, ancestors] = todo.back();
    todo.pop_back();
    const BinaryNode& node = build.nodes[index];
    for (std::uint32_t above : ancestors) REQUIRE(box_holds(build.nodes[above], box_of(node)));
    std::vector<std::uint32_t> path = ancestors;
    path.push_back(index);
    if (node.count == 0) {
      REQUIRE(node.first + 1 < build.nodes.size());
      todo.push_back({node.first, path});
      todo.push_back({node.first + 1, path});
      continue;
    }
    ++leaves;
    CHECK(node.count <= std::uint32_t(Bvh::kMaxLeaf));
    for (std::uint32_t slot = node.first; slot < node.first + node.count; ++slot) {
      ++slots;
      const std::uint32_t shape = build.order[slot];
      ++seen[shape];
      for (std::uint32_t above : path) REQUIRE(box_holds(build.nodes[above], shapes[shape]->bounds()));
    }
  }
  CHECK(slots == shapes.size());
  CHECK(std::count(seen.begin(), seen.end(), 1) == long(shapes.size()));
  CHECK(build.nodes.size() == 2 * leaves - 1);  // a binary tree: every interior node has two children
}

TEST_CASE("BVH: shapes at one point cannot be split by the SAH and still end in small leaves", "[accel][bvh]") {
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 100; ++i) shapes.push_back(std::make_unique<Sphere>(Vec3(1, 2, 3), 0.5));
  const BvhBuild build = build_bvh(shapes, Bvh::kMaxLeaf);
  std::size_t slots = 0;
  for (const BinaryNode& node : build.nodes) {
    if (node.count == 0) continue;
    CHECK(node.count <= std::uint32_t(Bvh::kMaxLeaf));
    slots += node.count;
  }
  CHECK(slots == shapes.size());
  // And the tree still finds the first of the identical spheres, as the linear list would.
  const Bvh bvh(shapes);
  const std::optional<SceneHit> hit = bvh.closest_hit(Ray{Vec3(1, 2, 10), Vec3(0, 0, -1)}, Interval{});
  REQUIRE(hit);
  CHECK(hit->shape_index == 0);
  CHECK(hit->hit.t == Approx(6.5));
}

TEST_CASE("BVH: a ray that misses the root box finds nothing, and an empty scene has no tree", "[accel][bvh]") {
  TriangleMesh mesh;
  const auto shapes = random_triangles(mesh, 100, 5);
  const Bvh bvh(shapes);
  CHECK_FALSE(bvh.closest_hit(Ray{Vec3(50, 50, 50), Vec3(1, 0, 0)}, Interval{}));
  const std::vector<std::unique_ptr<Shape>> none;
  const Bvh empty(none);
  CHECK(empty.nodes().empty());
  CHECK_FALSE(empty.closest_hit(Ray{Vec3::Zero(), Vec3::UnitX()}, Interval{}));
}

TEST_CASE("BVH: a node's empty lanes are never entered, whichever way the ray points", "[accel][bvh]") {
  // Two spheres make one node with all but two of its lanes empty. Every octant of directions,
  // the axis directions included, must find what the linear reasoning says: the nearest sphere.
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(std::make_unique<Sphere>(Vec3(0, 0, 0), 1.0));
  shapes.push_back(std::make_unique<Sphere>(Vec3(5, 5, 5), 1.0));
  const Bvh bvh(shapes);
  REQUIRE(bvh.nodes().size() == 1);
  for (int octant = 0; octant < 8; ++octant) {
    const Vec3 direction((octant & 1) ? 1 : -1, (octant & 2) ? 1 : -1, (octant & 4) ? 1 : -1);
    const Vec3 unit = direction.normalized();
    const Ray toward_first{-3 * unit, unit};  // from outside, straight through the first sphere
    const std::optional<SceneHit> hit = bvh.closest_hit(toward_first, Interval{});
    REQUIRE(hit);
    CHECK(hit->shape_index == 0);
    CHECK(hit->hit.t == Approx(2.0));
    const Ray away{Vec3(-20, -20, -20) * (octant == 7 ? 1 : -1), -unit};  // misses both
    CHECK_FALSE(bvh.closest_hit(away, Interval{}));
  }
  for (int axis = 0; axis < 3; ++axis) {
    const Ray along_axis{Vec3::Zero() - 3 * Vec3::Unit(axis), Vec3::Unit(axis)};
    const std::optional<SceneHit> hit = bvh.closest_hit(along_axis, Interval{});
    REQUIRE(hit);
    CHECK(hit->shape_index == 0);
  }
}

TEST_CASE(
    "BVH: packets from an eye on the boxes' faces, along the axes and grazing them, get the linear list's answers",
    "[accel][bvh][packet]") {
  // Unit boxes two apart on a grid, so that every face lies on a whole coordinate, and eyes on
  // many of those planes. The directions' components are +-1, +-1/4, and either +0 and -0, which
  // make a slab test's infinities and NaNs (the ray by ray walk), or +-1/1000, which graze the
  // faces (the frustum's walk); sorted by their signs, so that most packets of eight run one way
  // on every axis and some do not.
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = -4; i <= 4; i += 2)
    for (int j = -4; j <= 4; j += 2)
      for (int k = -4; k <= 4; k += 2) shapes.push_back(std::make_unique<Box>(Vec3(i, j, k), Vec3(1, 1, 1)));
  const Bvh bvh(shapes);
  const LinearList linear(shapes);
  std::vector<Vec3> directions;
  for (const double small : {0.0, 1e-3}) {
    const double parts[] = {-1.0, -0.25, -small, small, 0.25, 1.0};
    for (const double x : parts)
      for (const double y : parts)
        for (const double z : parts)
          if (x != 0 || y != 0 || z != 0) directions.push_back(Vec3(x, y, z).normalized());
  }
  const auto signs = [](const Vec3& d) {
    return int(std::signbit(d.x())) | int(std::signbit(d.y())) << 1 | int(std::signbit(d.z())) << 2;
  };
  std::stable_sort(directions.begin(), directions.end(),
                   [&](const Vec3& a, const Vec3& b) { return signs(a) < signs(b); });
  int hits = 0;
  std::size_t differ = 0;
  for (const Vec3& eye : {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(0.5, 0, 1), Vec3(-5, 2, 0.5), Vec3(7, -6, 3)}) {
    std::vector<Ray> rays;
    for (const Vec3& d : directions) rays.push_back(Ray{eye, d});
    std::vector<ClosestShape> in_packets(rays.size());
    bvh.closest_shapes(rays.data(), rays.size(), Interval{}, in_packets.data());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const ClosestShape expected = linear.closest_shape(rays[i], Interval{});
      const ClosestShape one = bvh.closest_shape(rays[i], Interval{});
      hits += expected.found;
      for (const ClosestShape& got : {in_packets[i], one})
        differ += got.found != expected.found ||
                  (expected.found && (got.shape_index != expected.shape_index || got.t != expected.t));
    }
  }
  CHECK(hits > 300);
  CHECK(differ == 0);
}

TEST_CASE("BVH: rays whose box distances leave float's range are tested in double and still hit", "[accel][bvh]") {
  // The nodes' boxes are tested in float against a float copy of the ray, except where a
  // distance that matters could leave float's range. Each case hits a face that the float test
  // alone would miss (both checked against the linear list, which hits them).
  TriangleMesh mesh;
  const Vec3 n(-1, 0, 0);
  std::vector<std::unique_ptr<Shape>> far_face, farther_face;
  // In the plane x = 1e30, y 0 to 1e-3: a ray from 1.5e-9 below its box's y that rises 2e-39 a
  // unit (1 / d beyond float's largest) crosses y = 0 at x = 7.5e29 and meets the face.
  far_face.push_back(std::make_unique<Triangle>(
      mesh, mesh.add_face(Vec3(1e30, 0, -1), Vec3(1e30, 1e-3, -1), Vec3(1e30, 0, 1), n, n, n)));
  // In the plane x = 1e38: a ray from x = -3e38 meets it at t = 4e38, past float's largest.
  farther_face.push_back(std::make_unique<Triangle>(
      mesh, mesh.add_face(Vec3(1e38, -10, -10), Vec3(1e38, 10, -10), Vec3(1e38, 0, 10), n, n, n)));
  // Each way with a zero component (a packet of it walks ray by ray) and without (a packet of it
  // walks as its frustum).
  const struct {
    const std::vector<std::unique_ptr<Shape>>& shapes;
    Ray ray;
    double t;
  } cases[] = {{far_face, {Vec3(0, -1.5e-9, 0), Vec3(1, 2e-39, 0)}, 1e30},
               {far_face, {Vec3(0, -1.5e-9, 0), Vec3(1, 2e-39, 1e-40)}, 1e30},
               {farther_face, {Vec3(-3e38, 0, 0), Vec3(1, 0, 0)}, 4e38},
               {farther_face, {Vec3(-3e38, 0, 0), Vec3(1, 1e-38, -1e-38)}, 4e38}};
  for (const auto& c : cases) {
    INFO("ray from " << c.ray.origin.transpose() << " along " << c.ray.direction.transpose());
    const std::optional<SceneHit> truth = LinearList(c.shapes).closest_hit(c.ray, Interval{});
    REQUIRE(truth.has_value());
    CHECK(truth->hit.t == Approx(c.t));
    const Bvh bvh(c.shapes);
    const std::optional<SceneHit> found = bvh.closest_hit(c.ray, Interval{});
    REQUIRE(found.has_value());
    CHECK(found->hit.t == truth->hit.t);
    ClosestShape shapes_found[1];
    bvh.closest_shapes(&c.ray, 1, Interval{}, shapes_found);  // the packet traversal, one ray
    CHECK(shapes_found[0].found);
  }
}
