// The BVH's binary build on its own: the trees it makes for cases whose shape is known by hand
// (no shapes, one, shapes that cannot be told apart, two far clusters, a chain too deep to
// split to the end), boxes as tight as the shapes allow, and, with the linear list as oracle,
// leaves that never hide a ray's nearest hit. (Random triangles' structure: bvh_test.cpp.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "accel/bvh.h"
#include "accel/bvh_build.h"
#include "accel/linear_list.h"
#include "random_unit.h"
#include "shapes/box.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

using namespace raycast;

namespace {

// The shapes a node holds, by scene index, and the depth of its deepest leaf (the node's own: 0).
void shapes_below(const BvhBuild& build, std::uint32_t node, std::vector<std::uint32_t>& out, int depth, int& deepest) {
  const BinaryNode& n = build.nodes[node];
  if (n.count > 0) {
    deepest = std::max(deepest, depth);
    for (std::uint32_t slot = n.first; slot < n.first + n.count; ++slot) out.push_back(build.order[slot]);
    return;
  }
  shapes_below(build, n.first, out, depth + 1, deepest);
  shapes_below(build, n.first + 1, out, depth + 1, deepest);
}

std::vector<std::uint32_t> shapes_below(const BvhBuild& build, std::uint32_t node) {
  std::vector<std::uint32_t> out;
  int deepest = 0;
  shapes_below(build, node, out, 0, deepest);
  return out;
}

// At most this far outside the true bounds lo to hi on an axis, relative to the larger of their
// sizes: a float's rounding (the builder sorts the shapes' bounds rounded outwards to floats) and a
// hair.
double hair(double lo, double hi) { return (std::ldexp(1.0, -23) + 1e-8) * (1 + std::max(std::abs(lo), std::abs(hi))); }

// Whether the ray meets the node's box within (0, t_max]: a plain slab test of the reference's own.
bool ray_meets(const BinaryNode& node, const Ray& ray, double t_max) {
  double t0 = 0, t1 = t_max;
  for (int axis = 0; axis < 3; ++axis) {
    const double inverse = 1 / ray.direction[axis];
    double t_near = (node.lo[axis] - ray.origin[axis]) * inverse, t_far = (node.hi[axis] - ray.origin[axis]) * inverse;
    if (std::isnan(t_near) || std::isnan(t_far)) continue;  // a zero component with the origin on a face
    if (t_near > t_far) std::swap(t_near, t_far);
    t0 = std::max(t0, t_near);
    t1 = std::min(t1, t_far * (1 + 1e-12));
  }
  return t0 <= t1;
}

// The nearest hit over the shapes of every leaf whose boxes, all the way down, the ray meets:
// the build's tree used by the simplest traversal there is.
std::optional<SceneHit> through_the_tree(const BvhBuild& build, const std::vector<std::unique_ptr<Shape>>& shapes,
                                         const Ray& ray) {
  std::optional<SceneHit> best;
  std::function<void(std::uint32_t)> visit = [&](std::uint32_t index) {
    const BinaryNode& node = build.nodes[index];
    if (!ray_meets(node, ray, 1e30)) return;
    if (node.count == 0) {
      visit(node.first);
      visit(node.first + 1);
      return;
    }
    for (std::uint32_t slot = node.first; slot < node.first + node.count; ++slot) {
      const std::uint32_t shape = build.order[slot];
      const std::optional<Hit> hit = shapes[shape]->intersect(ray, Interval{});
      if (hit && (!best || hit->t < best->hit.t || (hit->t == best->hit.t && shape < best->shape_index)))
        best = SceneHit{*hit, shape};
    }
  };
  if (!build.nodes.empty()) visit(0);
  return best;
}

}  // namespace

TEST_CASE("BVH build: no shapes make no tree, one shape a single leaf whose box is its bounds and a hair",
          "[accel][bvh_build]") {
  const std::vector<std::unique_ptr<Shape>> none;
  const BvhBuild empty = build_bvh(none, Bvh::kMaxLeaf);
  CHECK(empty.nodes.empty());
  CHECK(empty.order.empty());

  std::vector<std::unique_ptr<Shape>> one;
  one.push_back(std::make_unique<Sphere>(Vec3(1, -2, 300), 1.0));  // bounds [0, 2] x [-3, -1] x [299, 301]
  const BvhBuild build = build_bvh(one, Bvh::kMaxLeaf);
  REQUIRE(build.nodes.size() == 1);
  CHECK(build.nodes[0].count == 1);
  CHECK(build.nodes[0].first == 0);
  CHECK(build.order == std::vector<std::uint32_t>{0});
  const double lo[3] = {0, -3, 299}, hi[3] = {2, -1, 301};
  for (int axis = 0; axis < 3; ++axis) {
    INFO("axis " << axis);
    CHECK(build.nodes[0].lo[axis] < lo[axis]);
    CHECK(build.nodes[0].lo[axis] > lo[axis] - hair(lo[axis], hi[axis]));
    CHECK(build.nodes[0].hi[axis] > hi[axis]);
    CHECK(build.nodes[0].hi[axis] < hi[axis] + hair(lo[axis], hi[axis]));
  }
}

TEST_CASE("BVH build: shapes that cannot be told apart stay in one leaf when max_leaf allows it",
          "[accel][bvh_build]") {
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 10; ++i) shapes.push_back(std::make_unique<Sphere>(Vec3(4, 5, 6), 2.0));
  const BvhBuild build = build_bvh(shapes, 16);
  REQUIRE(build.nodes.size() == 1);
  CHECK(build.nodes[0].count == 10);
  std::vector<std::uint32_t> order = build.order;
  std::sort(order.begin(), order.end());
  CHECK(order == std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
}

TEST_CASE("BVH build: with max_leaf 1, shapes that can be told apart each get a leaf of their own",
          "[accel][bvh_build]") {
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 37; ++i) shapes.push_back(std::make_unique<Sphere>(Vec3(3.0 * i, (i * 7) % 5, 0), 1.0));
  const BvhBuild build = build_bvh(shapes, 1);
  CHECK(build.nodes.size() == 2 * 37 - 1);
  for (const BinaryNode& node : build.nodes) CHECK(node.count <= 1);
}

TEST_CASE("BVH build: four triangles side by side share a leaf, being one block, and four spheres do not",
          "[accel][bvh_build]") {
  // Unit squares' halves at x = 0, 1.5, 3, 4.5 in the plane z = 0: the root's box is 5.5 x 1 (area
  // 11), two children's 2.5 x 1 (area 5 each). Split, a ray pays a box test (0.5) and one block
  // per child it enters, 0.5 + (5 + 5) / 11 = 1.41; as one leaf it pays one block, 1. Spheres of
  // radius 0.5 there are settled one by one: 0.5 + (2 * 12 + 2 * 12) / 24 = 2.5 split, 4 as a leaf.
  TriangleMesh mesh;
  std::vector<std::unique_ptr<Shape>> triangles, spheres;
  for (int i = 0; i < 4; ++i) {
    const Vec3 a(1.5 * i, 0, 0), up = Vec3::UnitZ();
    triangles.push_back(std::make_unique<Triangle>(
        mesh, mesh.add_face(a, a + Vec3::UnitX(), a + Vec3::UnitX() + Vec3::UnitY(), up, up, up)));
    spheres.push_back(std::make_unique<Sphere>(a + Vec3(0.5, 0.5, 0), 0.5));
  }
  const BvhBuild one_block = build_bvh(triangles, Bvh::kMaxLeaf);
  REQUIRE(one_block.nodes.size() == 1);
  CHECK(one_block.nodes[0].count == 4);
  const BvhBuild one_by_one = build_bvh(spheres, Bvh::kMaxLeaf);
  CHECK(one_by_one.nodes.size() > 1);
}

TEST_CASE("BVH build: two clusters far apart are split between them at the root", "[accel][bvh_build]") {
  std::vector<std::unique_ptr<Shape>> shapes;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> near(-1, 1);
  for (int i = 0; i < 40; ++i) {  // even indices at x = -100, odd ones at x = +100
    const double x = i % 2 == 0 ? -100 : 100;
    shapes.push_back(std::make_unique<Sphere>(Vec3(x + near(rng), near(rng), near(rng)), 0.2));
  }
  const BvhBuild build = build_bvh(shapes, Bvh::kMaxLeaf);
  REQUIRE(build.nodes[0].count == 0);
  for (std::uint32_t child : {build.nodes[0].first, build.nodes[0].first + 1}) {
    const std::vector<std::uint32_t> below = shapes_below(build, child);
    REQUIRE(below.size() == 20);
    const auto parity = below.front() % 2;
    for (std::uint32_t shape : below) CHECK(shape % 2 == parity);
    // The child's box spans its cluster alone: about 2.4 wide, nowhere near the other's.
    CHECK(build.nodes[child].hi[0] - build.nodes[child].lo[0] < 3);
  }
}

TEST_CASE("BVH build: every node's box is the union of its shapes' bounds, grown by no more than a hair",
          "[accel][bvh_build]") {
  std::vector<std::unique_ptr<Shape>> shapes;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> coordinate(-50, 50), size(0.1, 3);
  for (int i = 0; i < 500; ++i) {
    const Vec3 corner(coordinate(rng), coordinate(rng), coordinate(rng));
    if (i % 2)
      shapes.push_back(std::make_unique<Sphere>(corner, size(rng)));
    else
      shapes.push_back(std::make_unique<Box>(corner, Vec3(size(rng), -size(rng), size(rng))));
  }
  const BvhBuild build = build_bvh(shapes, Bvh::kMaxLeaf);
  for (std::uint32_t node = 0; node < build.nodes.size(); ++node) {
    Box3 tight;
    for (std::uint32_t shape : shapes_below(build, node)) tight.extend(shapes[shape]->bounds());
    for (int axis = 0; axis < 3; ++axis) {
      INFO("node " << node << ", axis " << axis);
      const double lo = tight.min()[axis], hi = tight.max()[axis];
      REQUIRE(build.nodes[node].lo[axis] <= lo);
      REQUIRE(build.nodes[node].lo[axis] >= lo - hair(lo, hi));
      REQUIRE(build.nodes[node].hi[axis] >= hi);
      REQUIRE(build.nodes[node].hi[axis] <= hi + hair(lo, hi));
    }
  }
}

TEST_CASE("BVH build: the leaves a ray's boxes lead to hold its nearest hit, as the linear list finds it",
          "[accel][bvh_build]") {
  TriangleMesh mesh;
  std::vector<std::unique_ptr<Shape>> shapes;
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> coordinate(-10, 10), size(0.1, 1);
  for (int i = 0; i < 600; ++i) {
    const Vec3 p(coordinate(rng), coordinate(rng), coordinate(rng));
    if (i % 3 == 0) {
      shapes.push_back(std::make_unique<Sphere>(p, size(rng)));
    } else {
      const Vec3 b = p + size(rng) * random_unit(rng), c = p + size(rng) * random_unit(rng);
      const Vec3 n = (b - p).cross(c - p).normalized();
      shapes.push_back(std::make_unique<Triangle>(mesh, mesh.add_face(p, b, c, n, n, n)));
    }
  }
  const BvhBuild build = build_bvh(shapes, Bvh::kMaxLeaf);
  const LinearList list(shapes);
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 origin(coordinate(rng), coordinate(rng), coordinate(rng));
    // Half the rays aimed at a shape's box, half anywhere; some along an axis, with zero components.
    Vec3 direction = random_unit(rng);
    if (i % 2 == 0) direction = (shapes[std::size_t(i) % shapes.size()]->bounds().center() - origin).normalized();
    if (i % 10 == 0) direction = Vec3::Unit(i / 10 % 3);
    const Ray ray{origin, direction};
    INFO("ray " << i);
    const std::optional<SceneHit> expected = list.closest_hit(ray, Interval{});
    const std::optional<SceneHit> actual = through_the_tree(build, shapes, ray);
    hits += expected.has_value();
    REQUIRE(expected.has_value() == actual.has_value());
    if (!expected) continue;
    CHECK(actual->shape_index == expected->shape_index);
    CHECK(actual->hit.t == expected->hit.t);
  }
  CHECK(hits > 150);
}

TEST_CASE("BVH build: a chain too deep to split to the end stops at the depth limit, losing no shape",
          "[accel][bvh_build]") {
  // Thin boxes at 2^e along x, and as many along y, each a quarter of its distance on either side,
  // e falling by 4.5 from one to the next: the bins can only peel the largest off at each level,
  // so the 2 x 56 of them (as far apart as floats, which the builder sorts by, can tell) would
  // need a tree deeper than its traversal's stack.
  std::vector<std::unique_ptr<Shape>> shapes;
  constexpr int kChain = 56, kCount = 2 * kChain;
  const auto distance = [](int k) { return std::ldexp(1.0, 120 - (9 * (k % kChain)) / 2); };
  for (int k = 0; k < kCount; ++k) {
    const double d = distance(k);
    if (k < kChain)
      shapes.push_back(std::make_unique<Box>(Vec3(0.75 * d, -0.5, -0.5), Vec3(0.5 * d, 1, 1)));
    else
      shapes.push_back(std::make_unique<Box>(Vec3(-0.5, 0.75 * d, -0.5), Vec3(1, 0.5 * d, 1)));
  }
  const BvhBuild build = build_bvh(shapes, Bvh::kMaxLeaf);
  std::vector<std::uint32_t> below;
  int deepest = 0;
  shapes_below(build, 0, below, 0, deepest);
  CHECK(deepest == 60);  // the limit, reached: the case is the one meant
  std::sort(below.begin(), below.end());
  REQUIRE(below.size() == std::size_t(kCount));
  for (int k = 0; k < kCount; ++k) CHECK(below[std::size_t(k)] == std::uint32_t(k));

  // The BVH over that tree still finds box k, entered at its top, on the ray down through its middle
  // (where no other box lies: the two chains' boxes meet only off the axes).
  const Bvh bvh(shapes);
  for (int k = 0; k < kCount; ++k) {
    INFO("box " << k);
    const double d = distance(k);
    const Ray ray{k < kChain ? Vec3(d, 0, 1) : Vec3(0, d, 1), -Vec3::UnitZ()};
    const std::optional<SceneHit> hit = bvh.closest_hit(ray, Interval{});
    REQUIRE(hit);
    CHECK(hit->shape_index == std::size_t(k));
    CHECK(hit->hit.t == 0.5);
  }
}
