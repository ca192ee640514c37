// The packed loops rule spheres, boxes and cylinders out four at a time (sphere_kernel.h,
// box_kernel.h, cylinder_kernel.h) and settle only the rest with the shape's own code. A shape ruled out that its own
// intersect would have hit changes the answer, so rays that graze the shapes (passing their silhouettes within a few
// ulps, along their faces, from their faces' planes and from inside) are checked against the shapes' own intersect, one
// ray at a time and in packets, over any alignment of the blocks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <optional>
#include <random>
#include <vector>

#include "accel/packed_primitives.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

using namespace raycast;

namespace {

// Spheres, boxes and cylinders of every size, some far from the origin, a few triangles among
// them, in a shuffled order so that blocks hold one kind or several.
struct GrazedScene {
  TriangleMesh mesh;
  std::vector<std::unique_ptr<Shape>> shapes;
  std::vector<std::uint32_t> order;
  explicit GrazedScene(std::mt19937_64& random) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> size_exponent(-3.0, 1.0);
    for (int i = 0; i < 96; ++i) {
      const Vec3 offset = (i % 8 == 7 ? 1000.0 : 4.0) * Vec3(unit(random), unit(random), unit(random));
      const double size = std::pow(10.0, size_exponent(random));
      switch (i % 12) {
        case 9:  // along a coordinate axis, as the course's scenes have them: its box fits it
          shapes.push_back(std::make_unique<Cylinder>(
              offset, size * Vec3::Unit((i / 12) % 3) * (unit(random) < 0 ? -1 : 1), 0.5 * size));
          break;
        case 10:
          shapes.push_back(std::make_unique<Cylinder>(offset, size * Vec3(unit(random), unit(random), 1), size));
          break;
        case 11: {
          const Vec3 n = Vec3::UnitZ();
          shapes.push_back(std::make_unique<Triangle>(
              mesh, mesh.add_face(offset, offset + size * Vec3::UnitX(), offset + size * Vec3::UnitY(), n, n, n)));
          break;
        }
        default:
          if (i % 2 == 0) {
            shapes.push_back(std::make_unique<Sphere>(offset, size));
          } else {
            shapes.push_back(std::make_unique<Box>(offset, size * Vec3(unit(random), unit(random), unit(random))));
          }
      }
    }
    order.resize(shapes.size());
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), random);
  }
};

// A ray that passes the given sphere, box or cylinder at its silhouette, within a few ulps either
// way, or along or from one of a box's faces, or along a cylinder's axis, or from inside.
Ray grazing_ray(const Shape& shape, std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double nudges[] = {0, 0, 1e-16, -1e-16, 1e-15, -1e-15, 1e-12, -1e-12, 1e-9, -1e-9};
  const double nudge = nudges[std::uniform_int_distribution<int>(0, 9)(random)];
  const double back = std::uniform_real_distribution<double>(-1.0, 30.0)(random);  // below 0: starts beyond
  Vec3 d(unit(random), unit(random), unit(random));
  if (const auto* sphere = dynamic_cast<const Sphere*>(&shape)) {
    const Vec3 side = d.cross(Vec3(unit(random), unit(random), unit(random))).normalized();
    const Vec3 touch = sphere->center() + side * (sphere->radius() * (1 + nudge));
    return Ray{touch - back * d, d};
  }
  if (const auto* cylinder = dynamic_cast<const Cylinder*>(&shape)) {
    // Touching the side, or a disc's rim, at an axial position in or just beyond [0, |A|].
    const Vec3 w = cylinder->axis().normalized();
    Vec3 side = w.cross(Vec3(unit(random), unit(random), unit(random))).normalized();
    if (unit(random) < -0.5) {
      // Towards a rim's point farthest along an axis, where the cylinder touches its bounding box.
      Vec3 outward = Vec3::Zero();
      outward[std::uniform_int_distribution<int>(0, 2)(random)] = unit(random) < 0 ? -1 : 1;
      side = (outward - outward.dot(w) * w).normalized();
    }
    const double height = cylinder->axis().norm();
    const int where = std::uniform_int_distribution<int>(0, 3)(random);
    const double axial = where == 0 ? 0 : where == 1 ? height : height * (0.55 + 0.6 * unit(random));
    const Vec3 touch = cylinder->base() + axial * w + side * (cylinder->radius() * (1 + nudge));
    const int heading = std::uniform_int_distribution<int>(0, 4)(random);
    if (heading == 0) d = w;                          // along the axis: the side is not asked
    if (heading == 1) d = w + 1e-11 * side.cross(w);  // nearly so, about the parallel tolerance
    if (heading >= 2) d -= d.dot(side) * side;        // tangent to the side there
    return Ray{touch - back * d, d};
  }
  const auto* box = dynamic_cast<const Box*>(&shape);
  // A point on an edge (two coordinates on the box's planes) or on a face (one), nudged.
  Vec3 on = box->min() + (box->max() - box->min())
                             .cwiseProduct(Vec3(unit(random), unit(random), unit(random)) * 0.5 + Vec3::Constant(0.5));
  const int planes = std::uniform_int_distribution<int>(1, 3)(random);
  for (int k = 0; k < planes; ++k) {
    const int axis = std::uniform_int_distribution<int>(0, 2)(random);
    on[axis] = (unit(random) < 0 ? box->min() : box->max())[axis] * (1 + nudge);
  }
  if (unit(random) < -0.5) d[std::uniform_int_distribution<int>(0, 2)(random)] = 0;  // along a face's plane
  Vec3 origin = on - back * d;
  if (unit(random) < -0.8) {  // from a face's plane, moving along it: 0 times infinity
    const int axis = std::uniform_int_distribution<int>(0, 2)(random);
    origin[axis] = box->min()[axis];
    d[axis] = 0;
  }
  return Ray{origin, d};
}

// The reference: every shape's own intersect over the interval, nearest first, ties to the
// earlier scene shape.
std::optional<SceneHit> own_closest(const std::vector<std::unique_ptr<Shape>>& shapes,
                                    const std::vector<std::uint32_t>& order, std::uint32_t first, const Ray& ray,
                                    const Interval& interval) {
  std::optional<SceneHit> best;
  for (std::uint32_t slot = first; slot < order.size(); ++slot) {
    const std::optional<Hit> hit = shapes[order[slot]]->intersect(ray, interval);
    if (hit && (!best || hit->t < best->hit.t || (hit->t == best->hit.t && order[slot] < best->shape_index)))
      best = SceneHit{*hit, order[slot]};
  }
  return best;
}

Vec3 inverse_of(const Vec3& d) { return Vec3(1 / d.x(), 1 / d.y(), 1 / d.z()); }

double ulps_from(double t, int ulps) {
  for (; ulps > 0; --ulps) t = std::nextafter(t, 1e300);
  for (; ulps < 0; ++ulps) t = std::nextafter(t, -1e300);
  return t;
}

// The whole ray, or an interval that starts or ends within a few ulps of where the ray meets
// the target (first or second), so that hits at the interval's ends are asked about too.
Interval interval_near(const Shape& target, const Ray& ray, std::mt19937_64& random) {
  const int choice = std::uniform_int_distribution<int>(0, 4)(random);
  const int ulps = std::uniform_int_distribution<int>(-3, 3)(random);
  const std::optional<Hit> first = target.intersect(ray, Interval{});
  if (choice == 0 || !first) return Interval{};
  if (choice == 1) return Interval{kRayEpsilon, ulps_from(first->t, ulps)};
  if (choice == 2) return Interval{ulps_from(first->t, ulps), 1e300};
  const std::optional<Hit> second = target.intersect(ray, Interval{first->t, 1e300});
  if (!second) return Interval{};
  if (choice == 3) return Interval{kRayEpsilon, ulps_from(second->t, ulps)};
  return Interval{ulps_from(second->t, ulps), 1e300};
}

}  // namespace

TEST_CASE(
    "Packed primitives: spheres, boxes and cylinders ruled out four at a time are only those their own intersect "
    "misses",
    "[accel][packed_primitives]") {
  std::mt19937_64 random(20261225);
  const GrazedScene scene(random);
  const PackedPrimitives packed(scene.shapes, scene.order);
  std::vector<std::uint32_t> grazed;  // the spheres and boxes
  for (std::uint32_t i = 0; i < scene.shapes.size(); ++i)
    if (!dynamic_cast<const Triangle*>(scene.shapes[i].get())) grazed.push_back(i);
  int target_hit = 0, target_missed = 0, mismatches = 0;
  for (int packet = 0; packet < 1500; ++packet) {
    Ray rays[PackedPrimitives::kMaxPacket];
    Vec3 inverse_directions[PackedPrimitives::kMaxPacket];
    ClosestSoFar best[PackedPrimitives::kMaxPacket];
    Interval intervals[PackedPrimitives::kMaxPacket];
    for (int r = 0; r < PackedPrimitives::kMaxPacket; ++r) {
      const Shape& target = *scene.shapes[grazed[random() % grazed.size()]];
      rays[r] = grazing_ray(target, random);
      inverse_directions[r] = inverse_of(rays[r].direction);
      intervals[r] = interval_near(target, rays[r], random);
      best[r] = ClosestSoFar(intervals[r]);
      (target.intersect(rays[r], intervals[r]) ? target_hit : target_missed) += 1;
    }
    // From slot `first` on, so that the blocks of four start at every alignment.
    const std::uint32_t first = std::uint32_t(packet % 4);
    const int count = packet % 2 == 0 ? PackedPrimitives::kMaxPacket : 1;
    packed.closest_in_range(rays, inverse_directions, count, first, std::uint32_t(scene.order.size() - first), best);
    for (int r = 0; r < count; ++r) {
      INFO("packet " << packet << ", ray " << r);
      const std::optional<SceneHit> expected = own_closest(scene.shapes, scene.order, first, rays[r], intervals[r]);
      const bool same = best[r].found == expected.has_value() &&
                        (!expected || (best[r].index == expected->shape_index && best[r].t == expected->hit.t));
      mismatches += !same;
      if (!same) {
        CHECK(best[r].found == expected.has_value());
        if (expected) CHECK(best[r].index == expected->shape_index);
      }
    }
  }
  CHECK(mismatches == 0);
  // The rays lie at the shapes' edges: plenty of them hit their shape, and plenty miss it.
  CHECK(target_hit > 2000);
  CHECK(target_missed > 2000);
}
