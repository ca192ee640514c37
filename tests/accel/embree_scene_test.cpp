// Embree as its users integrate it: a box becomes the 12 triangles of its faces, and every Embree
// hit names the scene's own shape, whatever primitive Embree found.
#include <catch2/catch.hpp>

#ifdef RAYCAST_HAVE_EMBREE

#include <random>

#include "accel/embree_scene.h"
#include "random_unit.h"
#include "shape_test_support.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"

using namespace raycast;

namespace {

struct EmbreeAnswer {
  bool hit = false;
  std::uint32_t shape = 0;
  double t = 0;
  Vec3 normal = Vec3::Zero();
};

EmbreeAnswer trace_one(const EmbreeScene& scene, const Ray& ray) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  const float direction[3] = {float(ray.direction.x()), float(ray.direction.y()), float(ray.direction.z())};
  RTCRayHit rayhit = embree_ray(float(ray.origin.x()), float(ray.origin.y()), float(ray.origin.z()), direction, 0,
                                std::numeric_limits<float>::infinity());
  rtcIntersect1(scene.scene(), &context, &rayhit);
  EmbreeAnswer answer;
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return answer;
  answer.hit = true;
  answer.shape = scene.scene_index(rayhit.hit.geomID, rayhit.hit.primID);
  answer.t = rayhit.ray.tfar;
  answer.normal = Vec3(rayhit.hit.Ng_x, rayhit.hit.Ng_y, rayhit.hit.Ng_z).normalized();
  return answer;
}

}  // namespace

TEST_CASE("Embree scene: a box as 12 triangles is hit where and as Box::intersect says", "[accel][embree]") {
  // A negative diagonal: the box spans the same space as from its other corner.
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(std::make_unique<Box>(Vec3(1.5, 2, 3), Vec3(-2.5, -3, -4.5)));
  const Box& box = static_cast<const Box&>(*shapes[0]);
  const EmbreeScene scene(shapes);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.05, 0.95);  // inside, away from the edges
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 inside = box.min() + Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(box.max() - box.min());
    const Vec3 origin = inside + 20 * random_unit(rng);
    const Ray ray{origin, (inside - origin).normalized()};
    const std::optional<Hit> expected = box.intersect(ray, Interval{0, std::numeric_limits<double>::infinity()});
    REQUIRE(expected);
    const EmbreeAnswer answer = trace_one(scene, ray);
    INFO("ray " << i);
    REQUIRE(answer.hit);
    CHECK(answer.shape == 0);
    CHECK(answer.t == Approx(expected->t).epsilon(1e-5));
    CHECK(std::abs(answer.normal.dot(expected->normal)) > 0.999);  // the face's plane (Embree's Ng is unoriented)
    ++hits;
  }
  CHECK(hits == 500);
  // Aimed well beside the box: both miss.
  for (int i = 0; i < 200; ++i) {
    const Vec3 beside = Vec3(0.25, -1, 0.75) + 10 * random_unit(rng);
    const Vec3 origin = beside + 20 * random_unit(rng);
    const Ray ray{origin, (beside - origin).normalized()};
    const bool expected = bool(box.intersect(ray, Interval{0, std::numeric_limits<double>::infinity()}));
    CHECK(trace_one(scene, ray).hit == expected);
  }
}

TEST_CASE("Embree scene: each hit names its scene index, whichever geometry holds the shape", "[accel][embree]") {
  const Vec3 up(0, 0, 1);
  const TriangleMesh mesh = one_face_mesh(Vec3(9, -1, 0), Vec3(11, -1, 0), Vec3(10, 1, 0), up, up, up);
  std::vector<std::unique_ptr<Shape>> shapes;
  shapes.push_back(std::make_unique<Sphere>(Vec3(0, 0, 0), 1.0));
  shapes.push_back(std::make_unique<Box>(Vec3(4, -1, -1), Vec3(2, 2, 2)));
  shapes.push_back(std::make_unique<Triangle>(mesh, 0));
  shapes.push_back(std::make_unique<Cylinder>(Vec3(15, 0, -1), Vec3(0, 0, 2), 1.0));
  shapes.push_back(std::make_unique<Box>(Vec3(19, -1, -1), Vec3(2, 2, 2)));
  const EmbreeScene scene(shapes);
  const double centre_x[] = {0, 5, 10, 15, 20};
  for (std::uint32_t i = 0; i < 5; ++i) {
    INFO("shape " << i);
    const Ray ray{Vec3(centre_x[i], -0.2, 10), Vec3(0, 0, -1)};
    const EmbreeAnswer answer = trace_one(scene, ray);
    REQUIRE(answer.hit);
    CHECK(answer.shape == i);
    const std::optional<Hit> expected = shapes[i]->intersect(ray, Interval{0, 100});
    REQUIRE(expected);
    CHECK(answer.t == Approx(expected->t).epsilon(1e-5));
  }
  CHECK_FALSE(trace_one(scene, Ray{Vec3(2.5, 0, 10), Vec3(0, 0, -1)}).hit);  // between the sphere and the box
}

#endif
