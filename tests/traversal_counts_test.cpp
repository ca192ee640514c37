// The work counts of the structures we wrote, against cases counted by hand: the list tests every
// shape and no box; a tree tests no shape for a ray that misses everything, only the boxes of its
// root's children.
#include <catch2/catch.hpp>

#include "accel/accel_kinds.h"
#include "accel/bvh.h"
#include "accel/kdbvh.h"
#include "shapes/sphere.h"

using namespace raycast;

namespace {

std::vector<std::unique_ptr<Shape>> spheres_in_a_row(int count) {
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < count; ++i) shapes.push_back(std::make_unique<Sphere>(Vec3(3.0 * i, 0, 0), 1.0));
  return shapes;
}

TraversalCounts counts_of(const Accelerator& accelerator, const Ray& ray) {
  TraversalCounts counts;
  accelerator.closest_hit_counted(ray, Interval{}, counts);
  return counts;
}

const Ray kThroughTheFirst{Vec3(0, 0, 10), Vec3(0, 0, -1)};
const Ray kMissingEverything{Vec3(0, 50, 10), Vec3(0, 0, -1)};

}  // namespace

TEST_CASE("Counts: the linear list tests every shape once per ray and no box", "[accel][counts]") {
  for (int n : {1, 7, 100}) {
    const auto shapes = spheres_in_a_row(n);
    const auto linear = make_accelerator(AccelKind::kLinear, shapes);
    REQUIRE(linear->counts_tests());
    for (const Ray& ray : {kThroughTheFirst, kMissingEverything}) {
      const TraversalCounts counts = counts_of(*linear, ray);
      CHECK(counts.shape_tests == n);
      CHECK(counts.box_tests == 0);
    }
  }
}

TEST_CASE("Counts: a ray that misses everything tests the child boxes of Eigen's root and no shape",
          "[accel][counts]") {
  // BVMinimize starts inside the root (it never tests the root's own box) and tests each of its
  // child volumes; a ray that misses them all goes no further.
  const auto shapes = spheres_in_a_row(20);
  const KdBvh kdbvh(shapes);
  REQUIRE(kdbvh.counts_tests());
  KdBvh::Tree::VolumeIterator volumes_begin, volumes_end;
  KdBvh::Tree::ObjectIterator objects_begin, objects_end;
  kdbvh.tree().getChildren(kdbvh.tree().getRootIndex(), volumes_begin, volumes_end, objects_begin, objects_end);
  const long long root_children = volumes_end - volumes_begin;
  REQUIRE(root_children == 2);
  REQUIRE(objects_begin == objects_end);
  const TraversalCounts missed = counts_of(kdbvh, kMissingEverything);
  CHECK(missed.box_tests == root_children);
  CHECK(missed.shape_tests == 0);
  // A ray through one sphere opens boxes down to it and tests at least that sphere, and far
  // fewer than the list would.
  const TraversalCounts hit = counts_of(kdbvh, kThroughTheFirst);
  CHECK(hit.shape_tests >= 1);
  CHECK(hit.shape_tests < 20);
  CHECK(hit.box_tests > root_children);
}

TEST_CASE("Counts: a ray that misses every child box of the BVH's root tests those boxes and no shape",
          "[accel][counts]") {
  const auto shapes = spheres_in_a_row(20);
  const Bvh bvh(shapes);
  REQUIRE(bvh.counts_tests());
  int root_children = 0;
  for (std::uint32_t count : bvh.nodes()[0].count) root_children += count != WideNode::kEmpty;
  const TraversalCounts missed = counts_of(bvh, kMissingEverything);
  CHECK(missed.box_tests == root_children);
  CHECK(missed.shape_tests == 0);
  const TraversalCounts hit = counts_of(bvh, kThroughTheFirst);
  CHECK(hit.shape_tests >= 1);
  CHECK(hit.shape_tests <= Bvh::kMaxLeaf);
}

TEST_CASE("Counts: Embree cannot count, and says so", "[accel][counts]") {
  for (const AccelInfo& info : accel_table()) {
    const auto shapes = spheres_in_a_row(3);
    const auto accelerator = info.make(shapes);
    CHECK(accelerator->counts_tests() == (info.kind != AccelKind::kEmbree));
  }
}
