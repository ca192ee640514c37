// The --fly orbit: a circle about the scene's centre at the camera's own distance and height,
// always looking at the centre with z up.
#include <catch2/catch.hpp>

#include "render/orbit.h"
#include "shapes/sphere.h"

using namespace raycast;

TEST_CASE("Orbit: every frame keeps the distance and height and looks at the scene's centre", "[render][orbit]") {
  Scene scene;
  scene.shapes.push_back(std::make_unique<Sphere>(Vec3(1, 2, 3), 1.0));  // centre (1, 2, 3)
  scene.camera.eye = Vec3(4, 6, 5);                                      // 5 away horizontally (3-4-5), 2 above
  scene.camera.ry = 0.3;
  const Vec3 centre(1, 2, 3);
  REQUIRE((scene_centre(scene) - centre).norm() == Approx(0).margin(1e-12));
  for (int frame = 0; frame < 8; ++frame) {
    INFO("frame " << frame);
    const Camera camera = orbit_camera(scene.camera, scene_centre(scene), frame, 8);
    const Vec3 offset = camera.eye - centre;
    CHECK(std::hypot(offset.x(), offset.y()) == Approx(5.0));
    CHECK(offset.z() == Approx(2.0));
    // The middle pixel of a 3 x 3 image looks straight at the centre.
    const Ray middle = camera.primary_ray(1, 1, 3, 3);
    CHECK((middle.direction - (centre - camera.eye).normalized()).norm() == Approx(0).margin(1e-12));
    // z stays up: the camera's right axis is horizontal, its up axis leans upwards.
    CHECK((camera.orientation * Vec3::UnitX()).z() == Approx(0).margin(1e-12));
    CHECK((camera.orientation * Vec3::UnitY()).z() > 0);
    CHECK(camera.ry == 0.3);
  }
  // Frame 0 is where the scene's camera stands; a quarter of the way round is 90 degrees on.
  CHECK((orbit_camera(scene.camera, scene_centre(scene), 0, 8).eye - scene.camera.eye).norm() ==
        Approx(0).margin(1e-12));
  const Vec3 quarter = orbit_camera(scene.camera, scene_centre(scene), 2, 8).eye - centre;
  CHECK(quarter.x() == Approx(-4.0));
  CHECK(quarter.y() == Approx(3.0));
}
