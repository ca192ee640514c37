// The camera against directions worked out by hand from the course's formula.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include <cmath>

#include "scene/camera.h"

using namespace raycast;

namespace {

void require_direction(const Vec3& actual, const Vec3& expected_unnormalised) {
  const Vec3 expected = expected_unnormalised.normalized();
  INFO("actual " << actual.transpose() << ", expected " << expected.transpose());
  REQUIRE((actual - expected).norm() < 1e-12);
}

}  // namespace

TEST_CASE("Camera: the identity orientation looks down -z through pixel centres", "[camera]") {
  Camera camera;
  camera.eye = Vec3(1, 2, 3);
  camera.ry = 0.5;
  // 3 x 3 pixels: rx = ry * 3/3 = 0.5. Pixel (1, 1): dx = 2 * 1.5 / 3 - 1 = 0, dy = 0.
  const Ray centre = camera.primary_ray(1, 1, 3, 3);
  REQUIRE(centre.origin == Vec3(1, 2, 3));
  require_direction(centre.direction, Vec3(0, 0, -1));
  // Pixel (0, 0) is bottom left: dx = dy = 2 * 0.5 / 3 - 1 = -2/3, so d = (-1/3, -1/3, -1).
  require_direction(camera.primary_ray(0, 0, 3, 3).direction, Vec3(-1.0 / 3, -1.0 / 3, -1));
  // Pixel (2, 2) is top right: dx = dy = 2 * 2.5 / 3 - 1 = 2/3.
  require_direction(camera.primary_ray(2, 2, 3, 3).direction, Vec3(1.0 / 3, 1.0 / 3, -1));
}

TEST_CASE("Camera: rx follows the aspect ratio", "[camera]") {
  Camera camera;
  camera.ry = 0.25;
  // 4 x 2 pixels: rx = 0.25 * 4 / 2 = 0.5. Pixel (3, 0): dx = 2 * 3.5 / 4 - 1 = 0.75,
  // dy = 2 * 0.5 / 2 - 1 = -0.5, so d = (0.75 * 0.5, -0.5 * 0.25, -1).
  require_direction(camera.primary_ray(3, 0, 4, 2).direction, Vec3(0.375, -0.125, -1));
}

TEST_CASE("Camera: a quarter turn about x looks along +y with z up", "[camera]") {
  Camera camera;
  camera.ry = 0.5;
  const double h = std::sqrt(0.5);
  camera.orientation = Quat(h, h, 0, 0);  // 90 degrees about x: y -> z, z -> -y
  // Z = -(q * z) = +y, Y = 0.5 * (q * y) = 0.5 z, X = 0.5 x.
  require_direction(camera.primary_ray(1, 1, 3, 3).direction, Vec3(0, 1, 0));
  // Bottom-left corner: -1/3 x - 1/3 z + y.
  require_direction(camera.primary_ray(0, 0, 3, 3).direction, Vec3(-1.0 / 3, 1, -1.0 / 3));
}

TEST_CASE("Camera: a non-unit quaternion is used as written, not normalised", "[camera]") {
  Camera camera;
  camera.ry = 0.5;
  // The course's q = (0.7071, 0.7071, 0, 0) has norm 0.99999; the camera must apply Eigen's
  // own quaternion-vector product to it as it stands, like the course's code did.
  const Quat q(0.7071, 0.7071, 0, 0);
  camera.orientation = q;
  const Vec3 expected =
      -(q * Vec3::UnitZ()) + (-2.0 / 3) * 0.5 * (q * Vec3::UnitX()) + (-2.0 / 3) * 0.5 * (q * Vec3::UnitY());
  require_direction(camera.primary_ray(0, 0, 3, 3).direction, expected);
}

TEST_CASE("Camera: a row's rays made together are each pixel's own ray, bit for bit", "[camera]") {
  std::mt19937_64 random(31);
  std::uniform_real_distribution<double> any(-3.0, 3.0);
  std::uniform_int_distribution<int> size(1, 999);
  int compared = 0;
  for (int view = 0; view < 300; ++view) {
    Camera camera;
    camera.eye = Vec3(any(random), any(random), any(random));
    camera.orientation = Quat(any(random), any(random), any(random), any(random));  // not unit, as written
    camera.ry = std::abs(any(random)) + 0.01;
    const int width = size(random), height = size(random);
    const ImageRays rays = camera.image_rays(width, height);
    const int step = 1 + view % 4;
    const int y = std::uniform_int_distribution<int>(0, height - 1)(random);
    const int x0 = std::uniform_int_distribution<int>(0, width - 1)(random);
    const int count = std::min(ImageRays::kRowRays, 1 + (width - 1 - x0) / step);
    Ray row[ImageRays::kRowRays];
    rays.row_rays(x0, y, step, count, row);
    for (int k = 0; k < count; ++k) {
      const Ray one = rays.ray(x0 + k * step, y);
      INFO("view " << view << " pixel " << x0 + k * step << "," << y);
      REQUIRE((row[k].origin.array() == one.origin.array()).all());
      REQUIRE((row[k].direction.array() == one.direction.array()).all());
      ++compared;
    }
  }
  CHECK(compared > 1000);
}
