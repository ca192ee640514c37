// Scene::source_of (its table made by index_sources) against the plainest answer there is: every
// source checked in turn.
#include <catch2/catch.hpp>

#include <random>

#include "scene/scene.h"

using namespace raycast;

namespace {

const ShapeSource* source_by_scan(const Scene& scene, std::size_t shape_index) {
  for (const ShapeSource& source : scene.sources)
    if (shape_index - source.first_shape < source.shape_count) return &source;
  return nullptr;
}

}  // namespace

TEST_CASE("Scene sources: the command of every shape is the one a scan of the commands finds", "[scene][sources]") {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> gap(0, 2), count(0, 6), sources(0, 40);
  for (int scene_number = 0; scene_number < 300; ++scene_number) {
    // Sources in shape order, some empty (a mesh with no faces), some with shapes between them
    // that no command made (a scene built partly in code).
    Scene scene;
    std::size_t next = std::size_t(gap(rng));
    const int made = sources(rng);
    for (int i = 0; i < made; ++i) {
      const std::size_t shapes = std::size_t(count(rng) == 0 ? 0 : count(rng) == 1 ? 1 : count(rng));
      scene.sources.push_back(ShapeSource{std::size_t(i + 1), next, shapes, "mesh"});
      next += shapes + std::size_t(gap(rng));
    }
    scene.index_sources();
    std::size_t differ = 0;
    for (std::size_t shape = 0; shape < next + 3; ++shape)
      differ += scene.source_of(shape) != source_by_scan(scene, shape);
    INFO("scene " << scene_number << " of " << scene.sources.size() << " sources");
    REQUIRE(differ == 0);
  }
}
