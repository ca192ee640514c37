// Every accelerator must give the linear list's answer: same shape, same t, for every ray.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "accel/accel_kinds.h"
#include "accel/ray_minimizer.h"
#include "core/sanitizers.h"
#include "random_unit.h"
#include "scene/scene_file.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"
#include "test_values.h"

using namespace raycast;

namespace {

// Each ray of the default scene costs the linear list 81,006 shape tests, so the rays are few
// but aimed: half of them at a random shape's box (mostly mesh triangles, where the trees are
// deep and hits are close together), half in random directions.
#ifdef RAYCAST_UNDER_SANITIZER
constexpr int kDefaultSceneRays = 600;  // the sanitizer build is ~20x slower
#else
constexpr int kDefaultSceneRays = 6000;
#endif

Vec3 random_point(std::mt19937& rng, const Box3& box) {
  std::uniform_real_distribution<double> unit(0, 1);
  return box.min() + Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(box.sizes());
}

std::string describe(const std::optional<SceneHit>& hit) {
  return hit ? "shape " + std::to_string(hit->shape_index) + " at t=" + std::to_string(hit->hit.t) : "miss";
}

// Compares every accelerator kind with the linear list on count rays from random points of
// region: random directions, or (aimed) towards a random point of a random shape's box. An exact
// kind must give the same shape and the same t bit for bit on every ray; Embree (float) t within
// 1e-4 relative, and the same shape (or one hit at that same t: a shared edge) on at least 99.9%
// of the rays that hit. Returns how many rays hit something, so a test can insist they were not all misses.
int require_agreement(const std::vector<std::unique_ptr<Shape>>& shapes, const Box3& region, int count, unsigned seed,
                      bool aimed = false) {
  const auto linear = make_accelerator(AccelKind::kLinear, shapes);
  std::vector<const AccelInfo*> kinds;
  std::vector<std::unique_ptr<Accelerator>> others;
  for (const AccelInfo& info : accel_table()) {
    if (info.kind == AccelKind::kLinear) continue;
    kinds.push_back(&info);
    others.push_back(info.make(shapes));
  }
  std::vector<int> other_shape(others.size(), 0);  // approximate kinds: rays that found another shape
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> any_shape(0, shapes.empty() ? 0 : shapes.size() - 1);
  int hits = 0;
  for (int i = 0; i < count; ++i) {
    const Vec3 origin = random_point(rng, region);
    Vec3 direction = random_unit(rng);
    if (aimed && i % 2 == 0) {
      const Vec3 target = random_point(rng, shapes[any_shape(rng)]->bounds());
      if ((target - origin).norm() > 1e-9) direction = (target - origin).normalized();
    }
    const Ray ray{origin, direction};
    const std::optional<SceneHit> expected = linear->closest_hit(ray, Interval{});
    hits += expected.has_value();
    for (std::size_t k = 0; k < others.size(); ++k) {
      const std::optional<SceneHit> actual = others[k]->closest_hit(ray, Interval{});
      INFO("ray " << i << " from " << ray.origin.transpose() << " along " << ray.direction.transpose());
      INFO("linear: " << describe(expected) << ", " << kinds[k]->name << ": " << describe(actual));
      const bool same_shape =
          expected.has_value() == actual.has_value() && (!expected || expected->shape_index == actual->shape_index);
      if (i % 4 == 0 && others[k]->counts_tests()) {
        // The counting path is another instantiation of the traversal: it must answer the same.
        TraversalCounts counts;
        const std::optional<SceneHit> counted = others[k]->closest_hit_counted(ray, Interval{}, counts);
        if (counted.has_value() != actual.has_value() ||
            (actual && (counted->shape_index != actual->shape_index || counted->hit.t != actual->hit.t)))
          FAIL("the counted query answers otherwise than the uncounted one");
        CHECK(counts.shape_tests + counts.box_tests > 0);
      }
      if (kinds[k]->exact) {
        if (!same_shape || (expected && expected->hit.t != actual->hit.t)) FAIL("the accelerators disagree");
      } else if (!same_shape) {
        // A neighbouring triangle at the same point (a ray through a shared edge) is a tie that
        // float rounding settles; anything else counts against the kind.
        const bool same_point = expected && actual && actual->hit.t == Approx(expected->hit.t).epsilon(1e-4);
        if (!same_point) ++other_shape[k];
      } else if (expected) {
        REQUIRE(actual->hit.t == Approx(expected->hit.t).epsilon(1e-4));
      }
    }
  }
  for (std::size_t k = 0; k < others.size(); ++k) {
    INFO(kinds[k]->name << ": another shape elsewhere on " << other_shape[k] << " of " << hits << " rays that hit");
    CHECK(other_shape[k] <= std::max(1, hits / 1000));
  }
  return hits;
}

// Every fourth shape a triangle, its face added to mesh, which must outlive the shapes.
std::vector<std::unique_ptr<Shape>> random_shapes(TriangleMesh& mesh, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-10, 10);
  std::uniform_real_distribution<double> size(0.05, 1.0);
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < count; ++i) {
    const Vec3 p(coordinate(rng), coordinate(rng), coordinate(rng));
    switch (i % 4) {
      case 0: shapes.push_back(std::make_unique<Sphere>(p, size(rng))); break;
      case 1: shapes.push_back(std::make_unique<Box>(p, size(rng) * random_unit(rng) * 2)); break;
      case 2: shapes.push_back(std::make_unique<Cylinder>(p, size(rng) * random_unit(rng) * 2, size(rng) * 0.5)); break;
      default: {
        const Vec3 b = p + random_unit(rng) * size(rng), c = p + random_unit(rng) * size(rng);
        const Vec3 n = (b - p).cross(c - p).normalized();
        shapes.push_back(std::make_unique<Triangle>(mesh, mesh.add_face(p, b, c, n, n, n)));
      }
    }
  }
  return shapes;
}

}  // namespace

TEST_CASE("Slab test: a ray starting exactly on a box face with zero direction components", "[accel][slab]") {
  const Eigen::AlignedBox3f box(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1));
  // The origin lies on the face x = 0 and the direction has no x or y component: the x slab
  // gives (0 - 0) * inf = NaN, which must not drop the box. The ray is inside from t = 0.
  const Ray on_face{Vec3(0, 0.5, -2), Vec3(0, 0, 1)};
  const std::optional<double> entry = ray_box_entry(on_face, on_face.direction.cwiseInverse(), box, 100);
  REQUIRE(entry.has_value());
  REQUIRE(*entry == Approx(2.0));  // enters through the face z = 0 at distance 2

  const Ray on_edge{Vec3(1, 1, 0.5), Vec3(0, 0, -1)};  // on the edge x = y = 1, inside in z
  const std::optional<double> inside = ray_box_entry(on_edge, on_edge.direction.cwiseInverse(), box, 100);
  REQUIRE(inside.has_value());
  REQUIRE(*inside == 0.0);  // the origin is in the box: the lower bound is 0

  const Ray beside{Vec3(1.5, 0.5, -2), Vec3(0, 0, 1)};  // parallel to the box, outside in x
  REQUIRE_FALSE(ray_box_entry(beside, beside.direction.cwiseInverse(), box, 100).has_value());

  const Ray away{Vec3(0.5, 0.5, -2), Vec3(0, 0, -1)};  // pointing away from the box
  REQUIRE_FALSE(ray_box_entry(away, away.direction.cwiseInverse(), box, 100).has_value());

  const Ray too_far{Vec3(0.5, 0.5, -2), Vec3(0, 0, 1)};  // the box starts beyond t_max = 1
  REQUIRE_FALSE(ray_box_entry(too_far, too_far.direction.cwiseInverse(), box, 1.0).has_value());
}

TEST_CASE("Accelerators: an empty scene has no hits", "[accel]") {
  const std::vector<std::unique_ptr<Shape>> none;
  for (const AccelInfo& info : accel_table()) {
    const auto accel = info.make(none);
    REQUIRE_FALSE(accel->closest_hit(Ray{Vec3::Zero(), Vec3::UnitX()}, Interval{}).has_value());
  }
}

TEST_CASE("Accelerators: on an exact tie of t the shape that comes first in the scene wins", "[accel][ties]") {
  // Eight copies of the same sphere, then the same triangle twice: every hit is an exact tie.
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < 8; ++i) shapes.push_back(std::make_unique<Sphere>(Vec3(0, 0, -5), 1.0));
  const Vec3 n = Vec3::UnitZ();
  TriangleMesh mesh;
  for (int i = 0; i < 2; ++i) {
    const std::uint32_t face = mesh.add_face(Vec3(3, -1, -4), Vec3(5, -1, -4), Vec3(4, 1, -4), n, n, n);
    shapes.push_back(std::make_unique<Triangle>(mesh, face));
  }
  for (const AccelInfo& info : accel_table()) {
    if (!info.exact) continue;  // Embree knows nothing of scene order
    INFO(info.name);
    const auto accel = info.make(shapes);
    const std::optional<SceneHit> sphere = accel->closest_hit(Ray{Vec3::Zero(), -Vec3::UnitZ()}, Interval{});
    REQUIRE(sphere.has_value());
    CHECK(sphere->shape_index == 0);
    CHECK(sphere->hit.t == Approx(4.0));  // |(0,0,-5)| - 1
    const std::optional<SceneHit> triangle = accel->closest_hit(Ray{Vec3(4, 0, 0), -Vec3::UnitZ()}, Interval{});
    REQUIRE(triangle.has_value());
    CHECK(triangle->shape_index == 8);
    CHECK(triangle->hit.t == Approx(4.0));
  }
}

TEST_CASE("Accelerators: every kind agrees with linear on random rays among random shapes", "[accel][oracle]") {
  TriangleMesh mesh;
  const auto shapes = random_shapes(mesh, 2000, 7);
  const Box3 region(Vec3::Constant(-12), Vec3::Constant(12));
  const int rays = kSanitizerBuild ? 5000 : 20000;
  const int hits = require_agreement(shapes, region, rays, 11);
  REQUIRE(hits > rays / 10);  // enough rays hit something for the comparison to mean anything
}

TEST_CASE("Accelerators: every kind agrees with linear on random and mesh-aimed rays in the default scene",
          "[accel][oracle][scene]") {
  std::vector<std::string> warnings;
  const Scene scene = load_scene(RAYCAST_SOURCE_DIR "/scenes/testscene.scn", warnings);
  REQUIRE(scene.triangle_count > 10000);
  Box3 region;
  for (const auto& shape : scene.shapes) region.extend(shape->bounds());
  const int hits = require_agreement(scene.shapes, region, kDefaultSceneRays, 2024, /*aimed=*/true);
  REQUIRE(hits > kDefaultSceneRays / 2);
}

TEST_CASE("Accelerators: every kind finds the linear list's shape on the pixels of the default scene's view",
          "[accel][oracle][scene]") {
  std::vector<std::string> warnings;
  const Scene scene = load_scene(RAYCAST_SOURCE_DIR "/scenes/testscene.scn", warnings);
#ifdef RAYCAST_UNDER_SANITIZER
  const int width = 40, height = 30;
#else
  const int width = 100, height = 75;
#endif
  // The linear list's answers once, traced in packets as the renderer does.
  const auto linear = make_accelerator(AccelKind::kLinear, scene.shapes);
  std::vector<Ray> rays;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) rays.push_back(scene.camera.primary_ray(x, y, width, height));
  std::vector<std::optional<SceneHit>> answers(rays.size());
  linear->closest_hits(rays.data(), rays.size(), Interval{}, answers.data());
  for (const AccelInfo& info : accel_table()) {
    if (info.kind == AccelKind::kLinear) continue;
    INFO(info.name);
    const auto other = info.make(scene.shapes);
    int hit_pixels = 0, other_shape = 0;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const Ray& ray = rays[std::size_t(y) * width + x];
        const std::optional<SceneHit>& expected = answers[std::size_t(y) * width + x];
        const std::optional<SceneHit> actual = other->closest_hit(ray, Interval{});
        hit_pixels += expected.has_value();
        const bool same =
            expected.has_value() == actual.has_value() && (!expected || expected->shape_index == actual->shape_index);
        if (info.exact) {
          INFO("pixel " << x << ", " << y);
          REQUIRE(same);
          if (expected) REQUIRE(expected->hit.t == actual->hit.t);
        } else if (!same) {
          ++other_shape;
        } else if (expected) {
          REQUIRE(actual->hit.t == Approx(expected->hit.t).epsilon(1e-4));
        }
      }
    }
    REQUIRE(hit_pixels > width * height / 2);
    INFO("another shape on " << other_shape << " of " << hit_pixels << " hit pixels");
    CHECK(other_shape * 1000 <= hit_pixels);  // 99.9% the same shape
  }
}

namespace {

// A packet's answers against the same rays' one at a time. The exact structures must give the
// very same hit, bit for bit; Embree, whose 8-wide kernels may settle a float-rounded edge
// otherwise than its one-ray kernel, must agree on the shape of 99.9% of the rays that hit, and
// give the same settled t where it agrees.
struct PacketAgreement {
  int other_shape = 0;

  void compare(const AccelInfo& info, const std::optional<SceneHit>& single, const std::optional<SceneHit>& packet) {
    const bool same_shape =
        single.has_value() == packet.has_value() && (!single || single->shape_index == packet->shape_index);
    if (!info.exact && !same_shape) {
      ++other_shape;
      return;
    }
    REQUIRE(same_shape);
    if (!single) return;
    REQUIRE(single->hit.t == packet->hit.t);
    REQUIRE((single->hit.normal.array() == packet->hit.normal.array()).all());
  }
  void check(const AccelInfo& info, int hits) const {
    INFO(info.name << ": another shape on " << other_shape << " of " << hits << " rays that hit");
    CHECK(other_shape * 1000 <= std::max(1000, hits));
  }
};

}  // namespace

TEST_CASE("Accelerators: rays traced as a packet get exactly the answers they get one at a time", "[accel][packet]") {
  TriangleMesh mesh;
  const auto shapes = random_shapes(mesh, 500, 17);
  const Box3 region(Vec3::Constant(-12), Vec3::Constant(12));
  std::mt19937 rng(99);
  std::vector<Ray> rays;
  for (int i = 0; i < 203; ++i)
    rays.push_back(Ray{random_point(rng, region), random_unit(rng)});  // not a multiple of 8
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const auto accel = info.make(shapes);
    std::vector<std::optional<SceneHit>> packet(rays.size());
    accel->closest_hits(rays.data(), rays.size(), Interval{}, packet.data());
    int hits = 0;
    PacketAgreement agreement;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const std::optional<SceneHit> single = accel->closest_hit(rays[i], Interval{});
      hits += single.has_value();
      agreement.compare(info, single, packet[i]);
    }
    REQUIRE(hits > 20);
    agreement.check(info, hits);
  }
}

TEST_CASE("Accelerators: a frame's rays from one eye, traced in packets, get their one-ray answers bit for bit",
          "[accel][packet]") {
  // Coherent rays, as the renderer sends them: eight neighbours of a row from one eye, which the
  // BVH traces as one packet through the tree. Some packets straddle silhouettes, so rays leave
  // the packet at different boxes.
  TriangleMesh mesh;
  const auto shapes = random_shapes(mesh, 3000, 5);
  for (const AccelInfo& info : accel_table()) {
    INFO(info.name);
    const auto accel = info.make(shapes);
    for (const Vec3& eye : {Vec3(0, 0, 30), Vec3(25, -7, 3), Vec3(0.5, 0.25, 0)}) {
      INFO("eye " << eye.transpose());
      std::vector<Ray> rays;
      const int width = 61, height = 13;  // a row of 61: the last packet of each row is short
      for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
          const Vec3 target(-12 + 24.0 * x / (width - 1), -12 + 24.0 * y / (height - 1), 0.3 * (x % 5));
          rays.push_back(Ray{eye, (target - eye).normalized()});
        }
      }
      std::vector<std::optional<SceneHit>> packet(rays.size());
      std::vector<ClosestShape> shapes_found(rays.size());
      accel->closest_hits(rays.data(), rays.size(), Interval{}, packet.data());
      accel->closest_shapes(rays.data(), rays.size(), Interval{}, shapes_found.data());
      int hits = 0;
      PacketAgreement agreement;
      for (std::size_t i = 0; i < rays.size(); ++i) {
        INFO("ray " << i);
        const std::optional<SceneHit> single = accel->closest_hit(rays[i], Interval{});
        hits += single.has_value();
        agreement.compare(info, single, packet[i]);
        REQUIRE(single.has_value() == shapes_found[i].found);
        if (!single) continue;
        REQUIRE(single->shape_index == shapes_found[i].shape_index);
        REQUIRE(single->hit.t == shapes_found[i].t);
      }
      agreement.check(info, hits);
      CHECK(hits > 100);
      CHECK(hits < int(rays.size()));  // some rays miss: packets split
    }
  }
}
