// The packed primitives on their own: ClosestSoFar's rule (nearest, ties to the earlier scene
// shape), slots in the order given, and closest_in_range over any range of slots and any packet
// of rays, against the shapes' own intersect as the reference.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "accel/packed_primitives.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

using namespace raycast;

namespace {

const Vec3 kStraightDown(0, 0, -1);

Vec3 inverse(const Vec3& d) { return Vec3(1 / d.x(), 1 / d.y(), 1 / d.z()); }

std::vector<std::uint32_t> identity_order(std::size_t count) {
  std::vector<std::uint32_t> order(count);
  std::iota(order.begin(), order.end(), 0u);
  return order;
}

// Thirteen shapes straddling the z axis, every kind, at depths that are not in scene order: a
// ray down the axis from z = 10 meets each of them; which is nearest depends on the slots tested.
struct Stack {
  TriangleMesh mesh;
  std::vector<std::unique_ptr<Shape>> shapes;
  Stack() {
    const double depth[13] = {-3, -1, -7, -2, -9, -4, -6, -8, -5, 0, -10, -11, -12};  // the top of each shape
    const Vec3 up = Vec3::UnitZ();
    for (int i = 0; i < 13; ++i) {
      const double z = depth[i];
      switch (i % 4) {
        case 0: shapes.push_back(std::make_unique<Sphere>(Vec3(0.1, 0, z - 0.3), 0.3)); break;
        case 1: shapes.push_back(std::make_unique<Box>(Vec3(-0.5, -0.5, z), Vec3(1, 1, -0.2))); break;
        case 2: shapes.push_back(std::make_unique<Cylinder>(Vec3(0, 0.1, z), Vec3(0, 0, -0.2), 0.5)); break;
        default:
          shapes.push_back(std::make_unique<Triangle>(
              mesh, mesh.add_face(Vec3(-1, -1, z), Vec3(2, -1, z), Vec3(-1, 2, z), up, up, up)));
      }
    }
  }
};

// The reference: the shapes in slots [first, first + count) tested one by one with their own
// intersect, nearest first and ties to the earlier scene index.
std::optional<SceneHit> reference(const std::vector<std::unique_ptr<Shape>>& shapes,
                                  const std::vector<std::uint32_t>& order, std::uint32_t first, std::uint32_t count,
                                  const Ray& ray) {
  std::optional<SceneHit> best;
  for (std::uint32_t slot = first; slot < first + count; ++slot) {
    const std::uint32_t index = order[slot];
    const std::optional<Hit> hit = shapes[index]->intersect(ray, Interval{});
    if (hit && (!best || hit->t < best->hit.t || (hit->t == best->hit.t && index < best->shape_index)))
      best = SceneHit{*hit, index};
  }
  return best;
}

}  // namespace

TEST_CASE("Packed primitives: ClosestSoFar takes a nearer t, or an equal t only from an earlier scene shape",
          "[accel][packed_primitives]") {
  ClosestSoFar best(Interval{1, 10});
  CHECK(best.t_min == 1);
  CHECK(best.t == 10);
  CHECK(best.search_limit() == 10);
  CHECK_FALSE(best.found);
  CHECK_FALSE(best.improved_by(10, 0));  // the interval's end is open
  CHECK(best.improved_by(5, 3));
  best.take(5, 3, 0);
  CHECK(best.found);
  CHECK(best.t == 5);
  CHECK(best.index == 3u);
  CHECK(best.search_limit() == std::nextafter(5.0, 100.0));  // one step past: a tie is still seen
  CHECK(best.improved_by(5, 2));
  CHECK_FALSE(best.improved_by(5, 3));
  CHECK_FALSE(best.improved_by(5, 4));
  CHECK(best.improved_by(4.999, 9));
  CHECK_FALSE(best.improved_by(5.001, 0));
}

TEST_CASE("Packed primitives: slots hold the shapes in the order given, each knowing its scene index",
          "[accel][packed_primitives]") {
  Stack stack;
  const std::vector<std::uint32_t> order = {12, 0, 7, 3, 3};  // a subset, one shape twice
  const PackedPrimitives packed(stack.shapes, order);
  REQUIRE(packed.size() == order.size());
  for (std::uint32_t slot = 0; slot < order.size(); ++slot) CHECK(packed.scene_index(slot) == order[slot]);
  const PackedPrimitives none(stack.shapes, {});
  CHECK(none.size() == 0);
}

TEST_CASE("Packed primitives: any range of slots, of any length from any slot, finds the nearest of its own shapes",
          "[accel][packed_primitives]") {
  Stack stack;
  const Ray ray{Vec3(0, 0, 10), kStraightDown};
  const Vec3 inverse_direction = inverse(ray.direction);
  for (const std::vector<std::uint32_t>& order :
       {identity_order(13), std::vector<std::uint32_t>{9, 4, 11, 0, 12, 2, 7, 1, 10, 3, 8, 5, 6}}) {
    const PackedPrimitives packed(stack.shapes, order);
    for (std::uint32_t first = 0; first < 13; ++first) {
      for (std::uint32_t count = 1; first + count <= 13; ++count) {
        INFO("slots " << first << " to " << first + count - 1);
        ClosestSoFar best(Interval{});
        packed.closest_in_range(&ray, &inverse_direction, 1, first, count, &best);
        const std::optional<SceneHit> expected = reference(stack.shapes, order, first, count, ray);
        REQUIRE(expected);  // every shape lies on the ray
        REQUIRE(best.found);
        CHECK(best.index == expected->shape_index);
        CHECK(best.t == expected->hit.t);
      }
    }
  }
}

TEST_CASE("Packed primitives: resolve gives the full hit of the best shape, its t bit for bit",
          "[accel][packed_primitives]") {
  Stack stack;
  const PackedPrimitives packed(stack.shapes, identity_order(13));
  const Ray ray{Vec3(0, 0, 10), kStraightDown};
  const Vec3 inverse_direction = inverse(ray.direction);
  ClosestSoFar best(Interval{});
  packed.closest_in_range(&ray, &inverse_direction, 1, 0, 13, &best);
  const std::optional<SceneHit> hit = packed.resolve(ray, best);
  REQUIRE(hit);
  CHECK(hit->shape_index == 9);  // the box whose top is z = 0, 10 below the origin
  CHECK(hit->hit.t == best.t);
  CHECK(hit->hit.t == Approx(10).epsilon(1e-12));
  CHECK(hit->hit.shape == stack.shapes[9].get());
  CHECK_FALSE(packed.resolve(ray, ClosestSoFar(Interval{})));  // nothing found: nothing to resolve
}

TEST_CASE("Packed primitives: a packet of rays gets each ray its own answer", "[accel][packed_primitives]") {
  // Unit spheres at x = 0, 3, 6, ..., 27; ray r comes down through x = 3r, and ray 9 through nothing.
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 10; ++i) shapes.push_back(std::make_unique<Sphere>(Vec3(3.0 * i, 0, -double(i)), 1.0));
  const PackedPrimitives packed(shapes, identity_order(shapes.size()));
  Ray rays[PackedPrimitives::kMaxPacket];
  Vec3 inverse_directions[PackedPrimitives::kMaxPacket];
  ClosestSoFar best[PackedPrimitives::kMaxPacket];
  for (int r = 0; r < PackedPrimitives::kMaxPacket; ++r) {
    rays[r] = Ray{Vec3(r == 7 ? 1.5 : 3.0 * r, 0, 10), kStraightDown};
    inverse_directions[r] = inverse(kStraightDown);
    best[r] = ClosestSoFar(Interval{});
  }
  packed.closest_in_range(rays, inverse_directions, PackedPrimitives::kMaxPacket, 0, std::uint32_t(shapes.size()),
                          best);
  for (int r = 0; r < PackedPrimitives::kMaxPacket; ++r) {
    INFO("ray " << r);
    if (r == 7) {
      CHECK_FALSE(best[r].found);  // between the first two spheres
      continue;
    }
    REQUIRE(best[r].found);
    CHECK(best[r].index == std::uint32_t(r));
    CHECK(best[r].t == Approx(10 + r - 1).epsilon(1e-12));  // the top of sphere r, at z = 1 - r
  }
}

TEST_CASE("Packed primitives: on a tie the earlier scene shape wins whatever its slot, and degenerate faces never hit",
          "[accel][packed_primitives]") {
  TriangleMesh mesh;
  const Vec3 up = Vec3::UnitZ();
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(std::make_unique<Triangle>(
      mesh, mesh.add_face(Vec3(-1, 0, -1), Vec3(0, 0, -1), Vec3(1, 0, -1), up, up, up)));  // a line across the ray
  for (int i = 0; i < 3; ++i) shapes.push_back(std::make_unique<Sphere>(Vec3(0, 0, -5), 1.0));
  shapes.push_back(
      std::make_unique<Triangle>(mesh, mesh.add_face(Vec3(-1, -1, -2), Vec3(2, -1, -2), Vec3(-1, 2, -2), up, up, up)));
  shapes.push_back(
      std::make_unique<Triangle>(mesh, mesh.add_face(Vec3(-1, -1, -2), Vec3(2, -1, -2), Vec3(-1, 2, -2), up, up, up)));
  const Ray ray{Vec3::Zero(), kStraightDown};
  const Vec3 inverse_direction = inverse(kStraightDown);
  // The spheres in reverse scene order in the slots: the tie still goes to scene shape 1.
  const PackedPrimitives spheres(shapes, {0, 3, 2, 1});
  ClosestSoFar best(Interval{});
  spheres.closest_in_range(&ray, &inverse_direction, 1, 0, 4, &best);
  REQUIRE(best.found);
  CHECK(best.index == 1u);
  CHECK(best.t == Approx(4).epsilon(1e-12));
  // The two equal triangles likewise, later slot first.
  const PackedPrimitives triangles(shapes, {5, 0, 4, 2});
  ClosestSoFar nearer(Interval{});
  triangles.closest_in_range(&ray, &inverse_direction, 1, 0, 4, &nearer);
  REQUIRE(nearer.found);
  CHECK(nearer.index == 4u);
  CHECK(nearer.t == Approx(2).epsilon(1e-12));
  // The degenerate triangle alone: nothing, though the ray passes through its line.
  ClosestSoFar alone(Interval{});
  triangles.closest_in_range(&ray, &inverse_direction, 1, 1, 1, &alone);
  CHECK_FALSE(alone.found);
}

TEST_CASE("Packed primitives: a shape of a kind the packing does not know is refused", "[accel][packed_primitives]") {
  class Plane final : public Shape {
   public:
    std::optional<Hit> intersect(const Ray&, const Interval&) const override { return std::nullopt; }
    Box3 bounds() const override { return Box3(Vec3::Zero(), Vec3::Zero()); }
  };
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(std::make_unique<Sphere>(Vec3::Zero(), 1.0));
  shapes.push_back(std::make_unique<Plane>());
  CHECK_THROWS_AS(PackedPrimitives(shapes, {0, 1}), std::logic_error);
  CHECK_NOTHROW(PackedPrimitives(shapes, {0}));  // only the slots given are packed
}

TEST_CASE("Packed primitives: packets of rays from one eye, and from several, give each ray its own t bit for bit",
          "[accel][packed_primitives]") {
  // 300 random triangles near the origin, and packets of random rays: a packet from one eye
  // computes the eye's terms once per block, a packet from several eyes does not. Both must give
  // every ray exactly what the triangles' own intersect gives it alone.
  std::mt19937_64 random(20261224);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const auto point = [&] { return Vec3(coordinate(random), coordinate(random), coordinate(random)); };
  TriangleMesh mesh;
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 300; ++i) {
    const Vec3 a = point();
    const Vec3 n = Vec3::UnitZ();
    shapes.push_back(std::make_unique<Triangle>(mesh, mesh.add_face(a, a + 0.3 * point(), a + 0.3 * point(), n, n, n)));
  }
  const PackedPrimitives packed(shapes, identity_order(shapes.size()));
  int hits = 0;
  for (int packet = 0; packet < 200; ++packet) {
    const bool one_eye = packet % 2 == 0;
    const Vec3 eye = 4.0 * point();
    Ray rays[PackedPrimitives::kMaxPacket];
    Vec3 inverse_directions[PackedPrimitives::kMaxPacket];
    ClosestSoFar best[PackedPrimitives::kMaxPacket];
    const int count = 1 + packet % PackedPrimitives::kMaxPacket;
    for (int r = 0; r < count; ++r) {
      const Vec3 origin = one_eye ? eye : Vec3(4.0 * point());
      rays[r] = Ray{origin, (0.5 * point() - origin).normalized()};
      inverse_directions[r] = inverse(rays[r].direction);
      best[r] = ClosestSoFar(Interval{});
    }
    packed.closest_in_range(rays, inverse_directions, count, 0, std::uint32_t(shapes.size()), best);
    for (int r = 0; r < count; ++r) {
      INFO("packet " << packet << " ray " << r);
      const std::optional<SceneHit> expected =
          reference(shapes, identity_order(shapes.size()), 0, std::uint32_t(shapes.size()), rays[r]);
      REQUIRE(best[r].found == bool(expected));
      if (!expected) continue;
      ++hits;
      CHECK(best[r].index == expected->shape_index);
      CHECK(best[r].t == expected->hit.t);
    }
  }
  CHECK(hits > 300);  // most rays aim into the cloud: the comparison is not one of misses
}

TEST_CASE("Packed primitives: resolve's hit record is the shape's own intersect, bit for bit, for every kind",
          "[accel][packed_primitives]") {
  // Triangles of two meshes, some vertex normals unusable (zero), with spheres and boxes among
  // them, packed in a shuffled order: each ray's record from resolve against the winning shape's
  // own intersect over the same interval.
  std::mt19937_64 random(424242);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const auto point = [&] { return Vec3(coordinate(random), coordinate(random), coordinate(random)); };
  TriangleMesh meshes[2];
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 240; ++i) {
    const Vec3 a = point();
    if (i % 30 == 0) {
      shapes.push_back(std::make_unique<Sphere>(a, 0.15));
    } else if (i % 30 == 1) {
      shapes.push_back(std::make_unique<Box>(a, 0.2 * point()));
    } else {
      const auto normal = [&](int corner) { return (i + corner) % 7 == 0 ? Vec3::Zero() : Vec3(point().normalized()); };
      TriangleMesh& mesh = meshes[i % 2];
      shapes.push_back(std::make_unique<Triangle>(
          mesh, mesh.add_face(a, a + 0.4 * point(), a + 0.4 * point(), normal(0), normal(1), normal(2))));
    }
  }
  std::vector<std::uint32_t> order = identity_order(shapes.size());
  std::shuffle(order.begin(), order.end(), random);
  const PackedPrimitives packed(shapes, order);
  int triangle_hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 origin = 3.0 * point();
    const Ray ray{origin, (0.6 * point() - origin).normalized()};
    const Vec3 inverse_direction = inverse(ray.direction);
    ClosestSoFar best(Interval{});
    packed.closest_in_range(&ray, &inverse_direction, 1, 0, std::uint32_t(shapes.size()), &best);
    const std::optional<SceneHit> hit = packed.resolve(ray, best);
    REQUIRE(hit.has_value() == best.found);
    if (!hit) continue;
    INFO("ray " << i << ", shape " << hit->shape_index);
    const Shape& shape = *shapes[best.index];
    const std::optional<Hit> own = shape.intersect(ray, Interval{best.t_min, std::nextafter(best.t, 1e300)});
    REQUIRE(own);
    triangle_hits += dynamic_cast<const Triangle*>(&shape) != nullptr;
    CHECK(hit->shape_index == best.index);
    CHECK(hit->hit.shape == &shape);
    CHECK(hit->hit.t == own->t);
    CHECK((hit->hit.point.array() == own->point.array()).all());
    CHECK((hit->hit.normal.array() == own->normal.array()).all());
  }
  CHECK(triangle_hits > 500);
}

TEST_CASE("Packed primitives: a packing large enough to be shared among cores resolves every slot to its own shape",
          "[accel][packed_primitives]") {
  // 40,000 slots, packed in pieces side by side where the machine has the cores. Each half of the
  // slots holds spheres, boxes and cylinders, and triangles of two meshes that the second half
  // names in the other order, so that its pieces number both differently from the whole.
  std::mt19937_64 random(5150);
  std::uniform_real_distribution<double> coordinate(-100.0, 100.0), size(0.1, 0.5);
  const auto point = [&] { return Vec3(coordinate(random), coordinate(random), coordinate(random)); };
  TriangleMesh meshes[2];
  std::vector<std::unique_ptr<Shape>> shapes;
  std::vector<Vec3> aim;  // a point inside each shape
  constexpr int kHalf = 20000;
  for (int i = 0; i < 2 * kHalf; ++i) {
    const Vec3 at = point();
    const double r = size(random);
    aim.push_back(at);
    switch (i % 5) {
      case 0: shapes.push_back(std::make_unique<Sphere>(at, r)); break;
      case 1: shapes.push_back(std::make_unique<Box>(at - Vec3(r, r, r), Vec3(2 * r, 2 * r, 2 * r))); break;
      case 2: shapes.push_back(std::make_unique<Cylinder>(at - Vec3(0, 0, r), Vec3(0, 0, 2 * r), r)); break;
      default: {
        const bool first_mesh = (i % 5 == 3) == (i < kHalf);
        TriangleMesh& mesh = meshes[first_mesh ? 0 : 1];
        const Vec3 a = at - Vec3(r, r, 0), b = at + Vec3(2 * r, -r, 0), c = at + Vec3(-r, 2 * r, 0);
        const Vec3 n = (Vec3(0, 0, 2) + point() / 100).normalized();  // each face its own, read from its mesh
        shapes.push_back(std::make_unique<Triangle>(mesh, mesh.add_face(a, b, c, n, n, n)));
      }
    }
  }
  const std::vector<std::uint32_t> order = identity_order(shapes.size());
  const PackedPrimitives packed(shapes, order);
  int wrong = 0;
  for (std::uint32_t slot = 0; slot < order.size(); ++slot) {
    const Vec3 origin = aim[slot] + Vec3(0.01, 0.02, 5);
    const Ray ray{origin, (aim[slot] - origin).normalized()};
    const Vec3 inverse_direction = inverse(ray.direction);
    ClosestSoFar best(Interval{});
    packed.closest_in_range(&ray, &inverse_direction, 1, slot, 1, &best);
    const std::optional<SceneHit> hit = packed.resolve(ray, best);
    const std::optional<Hit> own = shapes[slot]->intersect(ray, Interval{});
    REQUIRE(own);
    const bool same = hit && hit->shape_index == slot && hit->hit.shape == shapes[slot].get() && hit->hit.t == own->t &&
                      (hit->hit.normal.array() == own->normal.array()).all();
    wrong += !same;
  }
  CHECK(wrong == 0);
}
