// Bounds and re-intersection for every shape type, from seeded random surface samples.
// The oracle is each shape's analytic description (its implicit surface), never its code:
// every surface point must lie in bounds(), and a ray aimed at a surface point from outside
// must hit the surface no farther away than that point.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "random_unit.h"
#include "shapes/box.h"
#include "shapes/cylinder.h"
#include "shapes/sphere.h"
#include "shapes/triangle.h"
#include "test_values.h"

namespace raycast {
namespace {

constexpr int kSamples = 2000;

// A shape together with its analytic surface: a sampler and a distance-like test.
struct SurfaceCase {
  std::string name;
  std::unique_ptr<TriangleMesh> mesh;  // what a triangle's shape refers to; empty for the others
  std::unique_ptr<Shape> shape;
  std::function<Vec3(std::mt19937&)> sample;            // a point of the surface, world space
  std::function<double(const Vec3&)> surface_distance;  // 0 on the surface, world units
  bool solid;                                           // closed surface with outward normals
};

double uniform(std::mt19937& rng, double lo = 0, double hi = 1) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

SurfaceCase sphere_case(const Vec3& center, double radius) {
  SurfaceCase c;
  c.name = "sphere";
  c.shape = std::make_unique<Sphere>(center, radius);
  c.sample = [=](std::mt19937& rng) -> Vec3 { return center + radius * random_unit(rng); };
  c.surface_distance = [=](const Vec3& p) { return std::abs((p - center).norm() - radius); };
  c.solid = true;
  return c;
}

SurfaceCase box_case(const Vec3& corner, const Vec3& diagonal) {
  // The box's faces, from the two corners independently of the class.
  const Vec3 lo = corner.cwiseMin(corner + diagonal);
  const Vec3 hi = corner.cwiseMax(corner + diagonal);
  SurfaceCase c;
  c.name = "box";
  c.shape = std::make_unique<Box>(corner, diagonal);
  c.sample = [=](std::mt19937& rng) {
    Vec3 p;
    for (int i = 0; i < 3; ++i) p[i] = uniform(rng, lo[i], hi[i]);
    const int face_axis = std::uniform_int_distribution<int>(0, 2)(rng);
    p[face_axis] = uniform(rng) < 0.5 ? lo[face_axis] : hi[face_axis];
    return p;
  };
  c.surface_distance = [=](const Vec3& p) {
    const double outside = (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
    double to_face = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      to_face = std::min({to_face, std::abs(p[i] - lo[i]), std::abs(p[i] - hi[i])});
    }
    return std::max(outside, to_face);
  };
  c.solid = true;
  return c;
}

SurfaceCase cylinder_case(const Vec3& base, const Vec3& axis, double radius) {
  // An orthonormal frame (u, v, w) with w along the axis: side points are base + s axis +
  // r (cos u + sin v), disc points the same at s = 0 or 1 with r sqrt(U) (uniform in area).
  const double height = axis.norm();
  const Vec3 w = axis / height;
  const Vec3 helper = std::abs(w.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 u = w.cross(helper).normalized();
  const Vec3 v = w.cross(u);
  SurfaceCase c;
  c.name = "cylinder";
  c.shape = std::make_unique<Cylinder>(base, axis, radius);
  c.sample = [=](std::mt19937& rng) -> Vec3 {
    const double angle = uniform(rng, 0, 2 * kPi);
    const Vec3 radial = std::cos(angle) * u + std::sin(angle) * v;
    switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
      case 0: return base + uniform(rng) * axis + radius * radial;              // side
      case 1: return base + radius * std::sqrt(uniform(rng)) * radial;          // base disc
      default: return base + axis + radius * std::sqrt(uniform(rng)) * radial;  // top disc
    }
  };
  c.surface_distance = [=](const Vec3& p) {
    const double s = (p - base).dot(w);
    const double rho = ((p - base) - s * w).norm();
    const double outside = std::max({-s, s - height, rho - radius, 0.0});
    const double to_boundary = std::min({std::abs(rho - radius), std::abs(s), std::abs(s - height)});
    return std::max(outside, to_boundary);
  };
  c.solid = true;
  return c;
}

SurfaceCase triangle_case(const Vec3& a, const Vec3& b, const Vec3& c_vertex) {
  const Vec3 n = (b - a).cross(c_vertex - a).normalized();
  SurfaceCase c;
  c.name = "triangle";
  c.mesh = std::make_unique<TriangleMesh>();
  c.shape = std::make_unique<Triangle>(*c.mesh, c.mesh->add_face(a, b, c_vertex, n, n, n));
  c.sample = [=](std::mt19937& rng) {
    double s = uniform(rng), t = uniform(rng);
    if (s + t > 1) s = 1 - s, t = 1 - t;  // fold the square's far half onto the triangle
    return Vec3(a + s * (b - a) + t * (c_vertex - a));
  };
  c.surface_distance = [=](const Vec3& p) {
    // Barycentrics of p's projection (Ericson's dot-product form), then how far outside.
    const Vec3 e1 = b - a, e2 = c_vertex - a, d = p - a;
    const double d00 = e1.dot(e1), d01 = e1.dot(e2), d11 = e2.dot(e2);
    const double d20 = d.dot(e1), d21 = d.dot(e2);
    const double denominator = d00 * d11 - d01 * d01;
    const double s = (d11 * d20 - d01 * d21) / denominator;
    const double t = (d00 * d21 - d01 * d20) / denominator;
    const double outside = std::max({-s, -t, s + t - 1, 0.0}) * std::sqrt(std::max(d00, d11));
    return std::max(std::abs(d.dot(n)), outside);
  };
  c.solid = false;
  return c;
}

std::vector<SurfaceCase> all_cases() {
  std::vector<SurfaceCase> cases;
  cases.push_back(sphere_case(Vec3(0, 0, 0), 1));
  cases.push_back(sphere_case(Vec3(1, -2, 3), 0.5));
  cases.push_back(sphere_case(Vec3(-10, 20, 5), 7.3));
  cases.push_back(sphere_case(Vec3(1000, 0, 0), 1e-3));
  cases.push_back(box_case(Vec3(0, 0, 0), Vec3(1, 1, 1)));
  cases.push_back(box_case(Vec3(1, 2, 3), Vec3(-2, -4, -6)));        // all negative
  cases.push_back(box_case(Vec3(-5, 0, 2), Vec3(3, -0.5, 7)));       // mixed signs
  cases.push_back(box_case(Vec3(10, 10, 10), Vec3(0.01, 5, -0.2)));  // a thin slab
  cases.push_back(cylinder_case(Vec3(0, 0, 0), Vec3(0, 0, 2), 1));
  cases.push_back(cylinder_case(Vec3(0, 0, 0), Vec3(0, -3, 0), 2));         // negative axis
  cases.push_back(cylinder_case(Vec3(1, 1, 1), Vec3(2, 2, 0), 0.5));        // tilted in a plane
  cases.push_back(cylinder_case(Vec3(0, 0, 0), Vec3(1, 2, 2), 1));          // tilted in 3D
  cases.push_back(cylinder_case(Vec3(3, -1, 2), Vec3(-1, -0.5, -2), 0.3));  // tilted, negative
  cases.push_back(cylinder_case(Vec3(-2, 1, 0), Vec3(0.001, 0, 5), 0.7));   // nearly aligned
  cases.push_back(cylinder_case(Vec3(0, 0, 0), Vec3(4, 0.2, 0.1), 0.05));   // long and thin
  cases.push_back(triangle_case(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)));
  cases.push_back(triangle_case(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)));
  cases.push_back(triangle_case(Vec3(1, -2, 3), Vec3(-4, 5, 0), Vec3(2, 1, -6)));
  cases.push_back(triangle_case(Vec3(0, 0, 0), Vec3(5, 0.01, 0), Vec3(10, 0, 0.02)));  // sliver
  return cases;
}

// The size of a case, for tolerances that scale with it.
double scale_of(const Box3& box) {
  return 1 + std::max(box.min().lpNorm<Eigen::Infinity>(), box.max().lpNorm<Eigen::Infinity>());
}

// Inside, up to the rounding of the point itself: a sample computed as e.g. base + s axis
// + r radial may land a few ulps past an exact bound. A real bounds bug is off by O(size).
bool inside(const Box3& box, const Vec3& p, double tolerance) {
  for (int i = 0; i < 3; ++i) {
    if (!(p[i] >= box.min()[i] - tolerance && p[i] <= box.max()[i] + tolerance)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("Shape bounds: every surface sample lies inside bounds() and bounding_box()", "[shapes][bounds]") {
  std::mt19937 rng(20240611);
  for (const SurfaceCase& c : all_cases()) {
    const Box3 bounds = c.shape->bounds();
    const Eigen::AlignedBox3f float_box = bounding_box(c.shape.get());
    const double tolerance = 1e-13 * scale_of(bounds);
    INFO(c.name << " bounds " << bounds.min().transpose() << " .. " << bounds.max().transpose());
    // The float box must contain the double box outright: that is what rounding outward means.
    for (int i = 0; i < 3; ++i) {
      CHECK(double(float_box.min()[i]) <= bounds.min()[i]);
      CHECK(double(float_box.max()[i]) >= bounds.max()[i]);
    }
    const Box3 float_as_double(float_box.min().cast<double>(), float_box.max().cast<double>());
    int outside_bounds = 0, outside_float_box = 0;
    for (int i = 0; i < kSamples; ++i) {
      const Vec3 p = c.sample(rng);
      REQUIRE(c.surface_distance(p) <= 1e-9 * scale_of(bounds));  // the sampler itself is right
      if (!inside(bounds, p, tolerance)) ++outside_bounds;
      if (!inside(float_as_double, p, tolerance)) ++outside_float_box;
    }
    CHECK(outside_bounds == 0);
    CHECK(outside_float_box == 0);
  }
}

TEST_CASE("Shape bounds: rays aimed at surface points from outside hit the surface", "[shapes][bounds]") {
  std::mt19937 rng(977);
  for (const SurfaceCase& c : all_cases()) {
    const Box3 bounds = c.shape->bounds();
    const double size = bounds.diagonal().norm();
    const double tolerance = 1e-9 * scale_of(bounds);
    INFO(c.name << " bounds " << bounds.min().transpose() << " .. " << bounds.max().transpose());
    int misses = 0, too_far = 0, off_surface = 0, out_of_bounds = 0, bad_normals = 0, exits = 0;
    for (int i = 0; i < kSamples; ++i) {
      // Beyond the bounds' circumscribed sphere, so certainly outside the shape.
      const Vec3 target = c.sample(rng);
      const Vec3 origin = bounds.center() + (size * uniform(rng, 0.6, 3) + 1) * random_unit(rng);
      const Ray ray{origin, (target - origin).normalized()};
      const auto hit = c.shape->intersect(ray, Interval{});
      if (!hit) {
        ++misses;
        continue;
      }
      if (hit->t > (target - origin).norm() + tolerance) ++too_far;
      if (c.surface_distance(hit->point) > tolerance) ++off_surface;
      if (!inside(bounds, hit->point, tolerance)) ++out_of_bounds;
      const bool unit = std::abs(hit->normal.norm() - 1) < 1e-12;
      // From outside, a solid is entered: the outward normal faces against the ray.
      const bool entering = !c.solid || hit->normal.dot(ray.direction) <= 1e-9;
      if (!unit || !entering || hit->shape != c.shape.get()) ++bad_normals;
      // Continuing from the entry point, a convex solid can only be left: the next hit, if it
      // is farther than the epsilon, is on the surface with the normal along the ray.
      if (c.solid) {
        const auto exit = c.shape->intersect({hit->point, ray.direction}, Interval{});
        if (exit) {
          ++exits;
          const bool leaving = exit->normal.dot(ray.direction) >= -1e-9;
          if (c.surface_distance(exit->point) > tolerance || !leaving) ++bad_normals;
        }
      }
    }
    CHECK(misses == 0);
    CHECK(too_far == 0);
    CHECK(off_surface == 0);
    CHECK(out_of_bounds == 0);
    CHECK(bad_normals == 0);
    if (c.solid) CHECK(exits > kSamples / 2);  // most rays go through; grazing ones may not
  }
}

}  // namespace raycast
