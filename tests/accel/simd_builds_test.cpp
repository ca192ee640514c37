// The packed loop and the BVH's traversals built for each SIMD level the CPU can run, called
// directly: the program picks one build only (the best this CPU has), so without this the others
// would go untested on any one machine. Each build must give every ray the plain x86-64 build's
// (the packed loop) or the linear list's (the traversals) answer, bit for bit.
#include <catch2/catch.hpp>

#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include "accel/bvh.h"
#include "accel/linear_list.h"
#include "accel/packed_primitives.h"
#include "accel/packed_primitives_loop.h"
#include "shapes/box.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

using namespace raycast;

namespace {

struct PacketQuery {
  const Ray* rays;
  const Vec3* inverse_directions;
  int count;
  std::uint32_t shapes;
  ClosestSoFar* best;
};

void closest_plain(const PackedPrimitives& packed, const PacketQuery& q) {
  packed.closest_in_range_inline(q.rays, q.inverse_directions, q.count, 0, q.shapes, q.best);
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void closest_avx2(const PackedPrimitives& packed, const PacketQuery& q) {
  packed.closest_in_range_inline(q.rays, q.inverse_directions, q.count, 0, q.shapes, q.best);
}
__attribute__((target("arch=x86-64-v4"))) void closest_avx512(const PackedPrimitives& packed, const PacketQuery& q) {
  packed.closest_in_range_inline(q.rays, q.inverse_directions, q.count, 0, q.shapes, q.best);
}
#endif

struct SimdBuild {
  const char* name;
  bool runs_here;
  void (*closest)(const PackedPrimitives&, const PacketQuery&);
};

// count shapes about the cube -1..1: every every-th a sphere, the next a box, triangles between.
std::vector<std::unique_ptr<Shape>> mixed_shapes(std::mt19937_64& random, TriangleMesh& mesh, int count, int every) {
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const auto point = [&] { return Vec3(coordinate(random), coordinate(random), coordinate(random)); };
  std::vector<std::unique_ptr<Shape>> shapes;
  for (int i = 0; i < count; ++i) {
    const Vec3 a = point();
    if (i % every == 0) {
      shapes.push_back(std::make_unique<Sphere>(a, 0.1));
    } else if (i % every == 1) {
      shapes.push_back(std::make_unique<Box>(a, 0.2 * point()));
    } else {
      const Vec3 n = Vec3::UnitZ();
      shapes.push_back(
          std::make_unique<Triangle>(mesh, mesh.add_face(a, a + 0.3 * point(), a + 0.3 * point(), n, n, n)));
    }
  }
  return shapes;
}

std::vector<SimdBuild> builds_this_cpu_runs() {
  std::vector<SimdBuild> builds;
#if defined(__x86_64__)
  __builtin_cpu_init();
  builds.push_back({"avx2", bool(__builtin_cpu_supports("avx2")), closest_avx2});
  builds.push_back({"x86-64-v4",
                    __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                        __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq"),
                    closest_avx512});
#endif
  return builds;
}

}  // namespace

TEST_CASE("SIMD builds: every build of the packed loop this CPU runs gives the plain build's answers bit for bit",
          "[accel][simd]") {
  std::mt19937_64 random(77);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const auto point = [&] { return Vec3(coordinate(random), coordinate(random), coordinate(random)); };
  TriangleMesh mesh;
  const std::vector<std::unique_ptr<Shape>> shapes = mixed_shapes(random, mesh, 400, 40);
  std::vector<std::uint32_t> order(shapes.size());
  std::iota(order.begin(), order.end(), 0u);
  const PackedPrimitives packed(shapes, order);

  int compared = 0;
  for (const SimdBuild& build : builds_this_cpu_runs()) {
    if (!build.runs_here) continue;
    for (int packet = 0; packet < 100; ++packet) {
      const Vec3 eye = 4.0 * point();
      Ray rays[PackedPrimitives::kMaxPacket];
      Vec3 inverse[PackedPrimitives::kMaxPacket];
      ClosestSoFar plain[PackedPrimitives::kMaxPacket], simd[PackedPrimitives::kMaxPacket];
      for (int r = 0; r < PackedPrimitives::kMaxPacket; ++r) {
        const Vec3 origin = packet % 2 == 0 ? eye : Vec3(4.0 * point());
        rays[r] = Ray{origin, (0.5 * point() - origin).normalized()};
        inverse[r] = Vec3(1 / rays[r].direction.x(), 1 / rays[r].direction.y(), 1 / rays[r].direction.z());
        plain[r] = simd[r] = ClosestSoFar(Interval{});
      }
      const std::uint32_t count = std::uint32_t(shapes.size());
      closest_plain(packed, {rays, inverse, PackedPrimitives::kMaxPacket, count, plain});
      build.closest(packed, {rays, inverse, PackedPrimitives::kMaxPacket, count, simd});
      for (int r = 0; r < PackedPrimitives::kMaxPacket; ++r) {
        INFO(build.name << " packet " << packet << " ray " << r);
        REQUIRE(simd[r].found == plain[r].found);
        CHECK(simd[r].index == plain[r].index);
        CHECK(simd[r].t == plain[r].t);
        compared += plain[r].found;
      }
    }
  }
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx2")) CHECK(compared > 200);  // most rays hit: hits were compared
#endif
}

TEST_CASE("SIMD builds: every build of the BVH's traversals this CPU runs gives the linear list's answers",
          "[accel][simd]") {
  std::mt19937_64 random(78);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const auto point = [&] { return Vec3(coordinate(random), coordinate(random), coordinate(random)); };
  TriangleMesh mesh;
  const std::vector<std::unique_ptr<Shape>> shapes = mixed_shapes(random, mesh, 600, 30);
  const LinearList linear(shapes);
  const Bvh bvh(shapes);
  // Packets from one eye (a frame's primary rays) and from scattered origins.
  std::vector<Ray> rays;
  for (int packet = 0; packet < 120; ++packet) {
    const Vec3 eye = 4.0 * point();
    for (int r = 0; r < PackedPrimitives::kMaxPacket; ++r) {
      const Vec3 origin = packet % 2 == 0 ? eye : Vec3(4.0 * point());
      rays.push_back(Ray{origin, (0.6 * point() - origin).normalized()});
    }
  }
  std::vector<ClosestShape> expected(rays.size());
  int hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    expected[i] = linear.closest_shape(rays[i], Interval{});
    hits += expected[i].found;
  }
  REQUIRE(hits > 300);  // most rays hit: the answers compared are hits

  int builds = 0;
  for (const Bvh::Build build : {Bvh::Build::kPlain, Bvh::Build::kAvx2, Bvh::Build::kAvx512}) {
    if (!Bvh::build_runs_here(build)) continue;
    ++builds;
    std::vector<ClosestShape> one_by_one(rays.size()), in_packets(rays.size());
    bvh.closest_shapes_built_for(build, rays.data(), rays.size(), one_by_one.data(), in_packets.data());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      INFO("build " << int(build) << " ray " << i);
      REQUIRE(one_by_one[i].found == expected[i].found);
      REQUIRE(in_packets[i].found == expected[i].found);
      CHECK(one_by_one[i].shape_index == expected[i].shape_index);
      CHECK(in_packets[i].shape_index == expected[i].shape_index);
      CHECK(one_by_one[i].t == expected[i].t);
      CHECK(in_packets[i].t == expected[i].t);
    }
  }
  CHECK(builds >= 1);
}
