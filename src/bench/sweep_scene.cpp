#include "bench/sweep_scene.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "shapes/sphere.h"
#include "shapes/triangle.h"

namespace raycast {
namespace {

// The camera sees [-rx, rx] x [-ry, ry] at distance 1 (rx = 4/3 ry at 4:3), so at the region's
// near face (distance 5) it sees x in [-3.3, 3.3], y in [-2.5, 2.5]: the region fills most of
// the image, and every ray that enters it has shapes at several depths to sort out.
constexpr double kCameraRy = 0.5;
const Box3 kRegion(Vec3(-3.0, -2.25, -9.0), Vec3(3.0, 2.25, -5.0));  // 6 x 4.5 x 4 = 108 units^3

// At n = 1 a sphere of radius 1 fills 4.2 / 108 = 3.9 % of the region; n^(-1/3) keeps that.
constexpr double kSphereRadiusAtOne = 1.0;
// Triangle vertices lie within +-spread/2 of their centre on each axis. A random triangle has
// a mean area of a few percent of spread^2, so at 4 it covers about as much of the image as
// the spheres do.
constexpr double kTriangleSpreadAtOne = 4.0;

// Uniform in [0, 1) from the top 53 bits: std::mt19937_64's output is fixed by the standard,
// while std::uniform_real_distribution's is not, so this keeps scenes equal across libraries.
double uniform01(std::mt19937_64& random) { return double(random() >> 11) * 0x1.0p-53; }

Vec3 uniform_in(const Box3& box, std::mt19937_64& random) {
  Vec3 p;
  for (int axis = 0; axis < 3; ++axis)
    p[axis] = box.min()[axis] + uniform01(random) * (box.max()[axis] - box.min()[axis]);
  return p;
}

Vec3 uniform_offset(double spread, std::mt19937_64& random) {
  return Vec3(uniform01(random) - 0.5, uniform01(random) - 0.5, uniform01(random) - 0.5) * spread;
}

// A face added to mesh, and the shape that refers to it.
std::unique_ptr<Shape> random_triangle(const Vec3& centre, double spread, std::mt19937_64& random, TriangleMesh& mesh) {
  for (;;) {  // a degenerate draw is vanishingly rare; draw again rather than skip a shape
    const Vec3 a = centre + uniform_offset(spread, random);
    const Vec3 b = centre + uniform_offset(spread, random);
    const Vec3 c = centre + uniform_offset(spread, random);
    if (Triangle::is_degenerate(a, b, c)) continue;
    const Vec3 normal = (b - a).cross(c - a).normalized();
    return std::make_unique<Triangle>(mesh, mesh.add_face(a, b, c, normal, normal, normal));
  }
}

}  // namespace

std::string sweep_kind_name(SweepKind kind) { return kind == SweepKind::kSpheres ? "spheres" : "triangles"; }

std::optional<SweepKind> parse_sweep_kind(const std::string& name) {
  if (name == "spheres") return SweepKind::kSpheres;
  if (name == "triangles") return SweepKind::kTriangles;
  return std::nullopt;
}

SweepScene make_sweep_scene(SweepKind kind, std::size_t n, std::uint64_t seed) {
  SweepScene scene;
  scene.kind = kind;
  scene.camera.ry = kCameraRy;
  scene.region = kRegion;
  const double shrink = std::cbrt(1.0 / double(std::max<std::size_t>(n, 1)));
  scene.size = (kind == SweepKind::kSpheres ? kSphereRadiusAtOne : kTriangleSpreadAtOne) * shrink;

  // seed_seq keeps 32 bits of each value, so 64-bit ones go in as two halves.
  const std::uint64_t count = n;
  std::seed_seq seeds{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(count), std::uint32_t(count >> 32),
                      std::uint32_t(kind)};
  std::mt19937_64 random(seeds);
  scene.shapes.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 centre = uniform_in(kRegion, random);
    if (kind == SweepKind::kSpheres)
      scene.shapes.push_back(std::make_unique<Sphere>(centre, scene.size));
    else
      scene.shapes.push_back(random_triangle(centre, scene.size, random, *scene.triangles));
  }
  return scene;
}

std::vector<std::size_t> sweep_counts(std::size_t max_n, int points_per_decade) {
  std::vector<std::size_t> counts;
  const double decades = std::log10(double(std::max<std::size_t>(max_n, 1)));
  const int steps = int(std::ceil(decades * points_per_decade - 1e-9));
  for (int i = 0; i <= steps; ++i) {
    const double exact = std::pow(10.0, double(i) / points_per_decade);
    const std::size_t n = std::min(max_n, std::size_t(std::llround(exact)));
    if (counts.empty() || n > counts.back()) counts.push_back(n);
  }
  if (counts.back() != max_n) counts.push_back(max_n);
  return counts;
}

}  // namespace raycast
