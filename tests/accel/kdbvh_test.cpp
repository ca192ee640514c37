// The KdBVH against its oracle, the linear list: the same shape and the same t bit for bit on
// rays with finite intervals, from inside shapes, and with one shape or two; and a tree that
// holds every shape once. (Random rays with the whole interval: accelerator_test.cpp.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include "accel/kdbvh.h"
#include "accel/linear_list.h"
#include "random_unit.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

using namespace raycast;

namespace {

// Spheres, boxes, cylinders and triangles scattered over [-10, 10]^3; faces go into mesh.
std::vector<std::unique_ptr<Shape>> scattered_shapes(TriangleMesh& mesh, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-10, 10), size(0.2, 1.5);
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < count; ++i) {
    const Vec3 p(coordinate(rng), coordinate(rng), coordinate(rng));
    switch (i % 4) {
      case 0: shapes.push_back(std::make_unique<Sphere>(p, size(rng))); break;
      case 1: shapes.push_back(std::make_unique<Box>(p, size(rng) * random_unit(rng) * 2)); break;
      case 2: shapes.push_back(std::make_unique<Cylinder>(p, size(rng) * random_unit(rng), 0.3 * size(rng))); break;
      default: {
        const Vec3 b = p + size(rng) * random_unit(rng), c = p + size(rng) * random_unit(rng);
        const Vec3 n = (b - p).cross(c - p).normalized();
        shapes.push_back(std::make_unique<Triangle>(mesh, mesh.add_face(p, b, c, n, n, n)));
      }
    }
  }
  return shapes;
}

// The same answer as the list: nothing for both, or the same shape at the same t, bit for bit.
void require_same(const std::optional<SceneHit>& expected, const std::optional<SceneHit>& actual) {
  INFO("list: " << (expected ? std::to_string(expected->shape_index) + " at " + std::to_string(expected->hit.t)
                             : std::string("miss"))
                << ", kdbvh: "
                << (actual ? std::to_string(actual->shape_index) + " at " + std::to_string(actual->hit.t)
                           : std::string("miss")));
  REQUIRE(expected.has_value() == actual.has_value());
  if (!expected) return;
  REQUIRE(expected->shape_index == actual->shape_index);
  REQUIRE(expected->hit.t == actual->hit.t);
  REQUIRE(expected->hit.shape == actual->hit.shape);
}

}  // namespace

TEST_CASE("KdBVH: with finite intervals it answers as the linear list, ray for ray", "[accel][kdbvh]") {
  TriangleMesh mesh;
  const auto shapes = scattered_shapes(mesh, 400, 21);
  const LinearList list(shapes);
  const KdBvh tree(shapes);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(-12, 12), t(0, 25);
  int hits = 0;
  for (int i = 0; i < 1500; ++i) {
    const Ray ray{Vec3(coordinate(rng), coordinate(rng), coordinate(rng)), random_unit(rng)};
    double min = t(rng), max = t(rng);
    if (min > max) std::swap(min, max);
    const Interval interval{min, max};
    INFO("ray " << i << ", interval (" << min << ", " << max << ")");
    const std::optional<SceneHit> expected = list.closest_hit(ray, interval);
    hits += expected.has_value();
    require_same(expected, tree.closest_hit(ray, interval));
    TraversalCounts counts;
    require_same(expected, tree.closest_hit_counted(ray, interval, counts));
  }
  CHECK(hits > 150);  // enough rays hit for the comparison to mean something
}

TEST_CASE("KdBVH: rays that start inside shapes find the same far sides as the linear list", "[accel][kdbvh]") {
  TriangleMesh mesh;
  const auto shapes = scattered_shapes(mesh, 200, 8);
  const LinearList list(shapes);
  const KdBvh tree(shapes);
  std::mt19937 rng(13);
  int hits = 0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (exactly<Triangle>(shapes[i].get())) continue;
    const Ray ray{shapes[i]->bounds().center(), random_unit(rng)};  // inside every solid of these
    INFO("from the centre of shape " << i);
    const std::optional<SceneHit> expected = list.closest_hit(ray, Interval{});
    hits += expected.has_value();
    require_same(expected, tree.closest_hit(ray, Interval{}));
  }
  CHECK(hits > 140);  // of 150 solids: all but the thinnest, whose far side lies within kRayEpsilon
}

TEST_CASE("KdBVH: one shape makes no boxes, yet is found and missed as the list finds and misses it",
          "[accel][kdbvh]") {
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(std::make_unique<Sphere>(Vec3(3, 0, 0), 1.0));
  const LinearList list(shapes);
  const KdBvh tree(shapes);
  CHECK(tree.box_levels() == 0);
  CHECK(tree.boxes_at_level(0).empty());
  CHECK(tree.leaf_boxes().empty());
  const Ray hit{Vec3::Zero(), Vec3::UnitX()}, miss{Vec3::Zero(), Vec3::UnitY()};
  require_same(list.closest_hit(hit, Interval{}), tree.closest_hit(hit, Interval{}));
  REQUIRE(tree.closest_hit(hit, Interval{}));
  CHECK(tree.closest_hit(hit, Interval{})->hit.t == Approx(2.0));
  require_same(list.closest_hit(miss, Interval{}), tree.closest_hit(miss, Interval{}));
}

TEST_CASE("KdBVH: the tree holds every shape once, with its scene index", "[accel][kdbvh]") {
  TriangleMesh mesh;
  const auto shapes = scattered_shapes(mesh, 257, 3);  // not a power of two
  const KdBvh kdbvh(shapes);
  const KdBvh::Tree& tree = kdbvh.tree();
  std::vector<int> seen(shapes.size(), 0);
  std::vector<KdBvh::Tree::Index> todo{tree.getRootIndex()};
  while (!todo.empty()) {
    const KdBvh::Tree::Index volume = todo.back();
    todo.pop_back();
    // Eigen leaves the ranges a node lacks as they were: empty ones to start from.
    KdBvh::Tree::VolumeIterator volumes = nullptr, volumes_end = nullptr;
    KdBvh::Tree::ObjectIterator objects = nullptr, objects_end = nullptr;
    tree.getChildren(volume, volumes, volumes_end, objects, objects_end);
    todo.insert(todo.end(), volumes, volumes_end);
    for (; objects != objects_end; ++objects) {
      REQUIRE(objects->index < shapes.size());
      CHECK(objects->shape == shapes[objects->index].get());
      ++seen[objects->index];
    }
  }
  CHECK(std::count(seen.begin(), seen.end(), 1) == long(shapes.size()));
}

TEST_CASE("KdBVH: boxes out of the levels' range are none, and the root box holds every shape", "[accel][kdbvh]") {
  TriangleMesh mesh;
  const auto shapes = scattered_shapes(mesh, 64, 4);
  const KdBvh tree(shapes);
  REQUIRE(tree.box_levels() >= 2);
  CHECK(tree.boxes_at_level(-1).empty());
  CHECK(tree.boxes_at_level(tree.box_levels()).empty());
  const std::vector<Box3> root = tree.boxes_at_level(0);
  REQUIRE(root.size() == 1);
  for (const auto& shape : shapes) CHECK(root[0].contains(shape->bounds()));
  CHECK_FALSE(tree.leaf_boxes().empty());
}
