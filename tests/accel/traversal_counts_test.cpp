// The work counts of the structures we wrote, against cases counted by hand: the list tests every
// shape and no box; a tree tests its root's box first, so a ray that misses the scene makes
// exactly one box test, and one that enters the root but misses its children tests those too.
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

TEST_CASE("Counts: a ray that misses the root box of either tree makes exactly one box test and no shape test",
          "[accel][counts]") {
  const auto shapes = spheres_in_a_row(20);
  for (AccelKind kind : {AccelKind::kKdBvh, AccelKind::kBvh}) {
    INFO(accel_name(kind));
    const auto tree = make_accelerator(kind, shapes);
    const TraversalCounts missed = counts_of(*tree, kMissingEverything);
    CHECK(missed.box_tests == 1);
    CHECK(missed.shape_tests == 0);
    // Pointing away from a scene it starts beside: the root's box lies behind the ray.
    const TraversalCounts away = counts_of(*tree, Ray{Vec3(-5, 0, 0), Vec3(-1, 0, 0)});
    CHECK(away.box_tests == 1);
    CHECK(away.shape_tests == 0);
  }
}

TEST_CASE("Counts: a ray inside Eigen's root box that misses both its children tests three boxes, no shape",
          "[accel][counts]") {
  // Four spheres at the corners of a 10 x 10 square. KdBVH splits the root at the median of x
  // (its first axis): the two spheres at x = 0 in one child box ([-1, 1] in x), the two at x = 10
  // in the other. A ray down the square's middle enters the root box and neither child.
  std::vector<std::unique_ptr<Shape>> shapes;
  for (const Vec3& centre : {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(0, 10, 0), Vec3(10, 10, 0)})
    shapes.push_back(std::make_unique<Sphere>(centre, 1.0));
  const KdBvh kdbvh(shapes);
  KdBvh::Tree::VolumeIterator volumes_begin, volumes_end;
  KdBvh::Tree::ObjectIterator objects_begin, objects_end;
  kdbvh.tree().getChildren(kdbvh.tree().getRootIndex(), volumes_begin, volumes_end, objects_begin, objects_end);
  REQUIRE(volumes_end - volumes_begin == 2);
  REQUIRE(objects_begin == objects_end);
  const TraversalCounts middle = counts_of(kdbvh, Ray{Vec3(5, 5, 10), Vec3(0, 0, -1)});
  CHECK(middle.box_tests == 1 + 2);
  CHECK(middle.shape_tests == 0);
  // Through the sphere at the origin: the root, both children, then that child's two spheres.
  const TraversalCounts hit = counts_of(kdbvh, Ray{Vec3(0, 0, 10), Vec3(0, 0, -1)});
  CHECK(hit.box_tests == 1 + 2);
  CHECK(hit.shape_tests == 2);
}

TEST_CASE("Counts: a ray through one sphere of a row opens the BVH down to one leaf", "[accel][counts]") {
  const auto shapes = spheres_in_a_row(20);
  const Bvh bvh(shapes);
  REQUIRE(bvh.counts_tests());
  int root_children = 0;
  for (std::uint32_t count : bvh.nodes()[0].count) root_children += count != WideNode::kEmpty;
  const TraversalCounts hit = counts_of(bvh, kThroughTheFirst);
  CHECK(hit.box_tests >= 1 + root_children);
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
