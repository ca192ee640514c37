// The tree's boxes as the window draws them: which boxes each level holds (against trees whose
// shape is known), their edges, and the projection that puts them on the image's pixels.
#include <catch2/catch.hpp>

#include <random>

#include "accel/bvh.h"
#include "accel/kdbvh.h"
#include "accel/linear_list.h"
#include "shapes/sphere.h"
#include "viewer/box_lines.h"

using namespace raycast;

namespace {

std::vector<std::unique_ptr<Shape>> corner_spheres() {
  std::vector<std::unique_ptr<Shape>> shapes;
  for (const Vec3& centre : {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(0, 10, 0), Vec3(10, 10, 0)})
    shapes.push_back(std::make_unique<Sphere>(centre, 1.0));
  return shapes;
}

bool contains(const Box3& outer, const Box3& inner, double slack = 1e-5) {
  return (outer.min().array() <= inner.min().array() + slack).all() &&
         (outer.max().array() >= inner.max().array() - slack).all();
}

}  // namespace

TEST_CASE("Boxes: KdBVH's four corner spheres make a root box and two leaf boxes of two spheres each",
          "[viewer][boxes]") {
  // The root splits at the median of x: the spheres at x = 0 in one child, those at x = 10 in the
  // other; each child holds its two spheres directly, so the children are the leaves.
  const auto shapes = corner_spheres();
  const KdBvh kdbvh(shapes);
  REQUIRE(kdbvh.box_levels() == 2);
  const std::vector<Box3> root = kdbvh.boxes_at_level(0);
  REQUIRE(root.size() == 1);
  CHECK(contains(root[0], Box3(Vec3(-1, -1, -1), Vec3(11, 11, 1))));
  CHECK(contains(Box3(Vec3(-1.001, -1.001, -1.001), Vec3(11.001, 11.001, 1.001)), root[0]));
  const std::vector<Box3> children = kdbvh.boxes_at_level(1);
  REQUIRE(children.size() == 2);
  CHECK(kdbvh.leaf_boxes().size() == 2);
  for (const Box3& child : children) CHECK(child.sizes().x() == Approx(2).epsilon(1e-5));
  CHECK(kdbvh.boxes_at_level(2).empty());
  CHECK(kdbvh.boxes_at_level(-1).empty());
}

TEST_CASE("Boxes: every shape lies in a leaf box of either tree, and each level lies in the one above",
          "[viewer][boxes]") {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> coordinate(-20, 20), radius(0.2, 1.5);
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 300; ++i)
    shapes.push_back(
        std::make_unique<Sphere>(Vec3(coordinate(random), coordinate(random), coordinate(random)), radius(random)));
  const KdBvh kdbvh(shapes);
  const Bvh bvh(shapes);
  for (const Accelerator* tree : {static_cast<const Accelerator*>(&kdbvh), static_cast<const Accelerator*>(&bvh)}) {
    const int levels = tree->box_levels();
    REQUIRE(levels >= 3);
    const std::vector<Box3> root = tree->boxes_at_level(0);
    REQUIRE(root.size() == 1);
    for (int level = 1; level < levels; ++level) {
      const std::vector<Box3> boxes = tree->boxes_at_level(level);
      REQUIRE_FALSE(boxes.empty());
      for (const Box3& box : boxes) REQUIRE(contains(root[0], box));
    }
    const std::vector<Box3> leaves = tree->leaf_boxes();
    for (const auto& shape : shapes) {
      bool inside = false;
      for (const Box3& leaf : leaves) inside = inside || contains(leaf, shape->bounds());
      REQUIRE(inside);
    }
  }
  const LinearList linear(shapes);
  CHECK(linear.box_levels() == 0);
  CHECK(shown_boxes(linear, 3).boxes.empty());
  CHECK_THAT(boxes_line("linear", shown_boxes(linear, 3)), Catch::Contains("not a tree"));
}

TEST_CASE("Boxes: the level is clamped, and past the deepest come the leaves", "[viewer][boxes]") {
  const auto shapes = corner_spheres();
  const KdBvh kdbvh(shapes);
  CHECK(shown_boxes(kdbvh, -4).level == 0);
  const ShownBoxes leaves = shown_boxes(kdbvh, 99);
  CHECK(leaves.leaves);
  CHECK(leaves.level == 2);
  CHECK(leaves.boxes.size() == 2);
  CHECK(boxes_line("kdbvh", leaves) == "boxes: kdbvh the leaves (level 2) of 0..2, 2 boxes  [v , .]");
  CHECK(boxes_line("kdbvh", shown_boxes(kdbvh, 0)) == "boxes: kdbvh level 0 of 0..2, 1 box  [v , .]");
}

TEST_CASE("Boxes: a box is its twelve edges, and the projection takes a point to its ray's pixel",
          "[viewer][boxes][camera]") {
  const LineSet lines = box_lines({Box3(Vec3(0, 0, 0), Vec3(1, 2, 3))});
  REQUIRE(lines.world_xyz.size() == 12 * 2 * 3);
  double length = 0;  // 4 edges along each axis: 4 * (1 + 2 + 3)
  for (std::size_t i = 0; i < lines.world_xyz.size(); i += 6)
    length += (Vec3(lines.world_xyz[i], lines.world_xyz[i + 1], lines.world_xyz[i + 2]) -
               Vec3(lines.world_xyz[i + 3], lines.world_xyz[i + 4], lines.world_xyz[i + 5]))
                  .norm();
  CHECK(length == Approx(24));

  // A point on the primary ray of pixel (13, 7) of a 40 x 30 image lands on that pixel's centre
  // in normalised device coordinates, whatever the (non-unit) orientation.
  Camera camera;
  camera.eye = Vec3(1, -2, 3);
  camera.ry = 0.3;
  camera.orientation = Quat(0.8, 0.3, -0.2, 0.45);
  const Ray ray = camera.primary_ray(13, 7, 40, 30);
  const Eigen::Vector4d clip = camera.clip_from_world(40, 30, 1e-3, 1e9) * ray.at(7.5).homogeneous();
  const double x_ndc = clip.x() / clip.w(), y_ndc = clip.y() / clip.w();
  CHECK((x_ndc + 1) / 2 * 40 == Approx(13.5).epsilon(1e-9));
  CHECK((y_ndc + 1) / 2 * 30 == Approx(7.5).epsilon(1e-9));
  CHECK(std::abs(clip.z() / clip.w()) < 1);  // inside the depth range
  // Behind the eye: w < 0, so GL clips it.
  CHECK((camera.clip_from_world(40, 30, 1e-3, 1e9) * (camera.eye - ray.direction).homogeneous()).w() < 0);
}
