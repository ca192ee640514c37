// inspect.json through the output folder: it appears with the set's commit and not before, and
// holds the walk of the pixel counted from the top left, against hits worked out by hand.
#include <catch2/catch.hpp>

#include <cmath>

#include <nlohmann/json.hpp>

#include "app/inspect_file.h"
#include "folder_names.h"
#include "run_raycast.h"
#include "temp_dir.h"
#include "test_scenes.h"

using namespace raycast;

namespace {

// The ray through the centre of pixel (x, y), y from the top, of kSmallScene's 64x48 camera at
// z = 10 looking down -z with half-height 0.5: unnormalised, the image plane at distance 1.
Vec3 small_scene_direction(int x, int y) {
  const double dx = 2 * (x + 0.5) / 64 - 1, dy = 2 * (48 - 1 - y + 0.5) / 48 - 1;
  return Vec3(dx * 0.5 * 64 / 48, dy * 0.5, -1);
}

}  // namespace

TEST_CASE("Inspect file: inspect.json joins the set at its commit, with the walk of the pixel from the top left",
          "[app][inspect]") {
  const Scene scene = load_text("inspect_file", kSmallScene);
  const auto bvh = make_accelerator(AccelKind::kBvh, scene.shapes);
  const std::filesystem::path dir = fresh_temp_dir("raycast_inspect_file", "set");
  // Row 35 from the top looks down onto the front face (z = -1, 11 from the eye) of the box at
  // y -3 to -2; row 35 from the bottom would look up, over everything.
  const Vec3 down = small_scene_direction(32, 35);
  REQUIRE(std::abs(11 * down.y()) > 2);
  REQUIRE(std::abs(11 * down.y()) < 3);
  {
    OutputFolder folder(dir.string());
    const PixelInspection inspection =
        add_inspect_file(folder, scene, scene.camera, ImageSize{64, 48}, *bvh, AccelKind::kBvh, PixelChoice{32, 35});
    REQUIRE(inspection.hit);
    CHECK(inspection.hit->shape_index == 2);
    CHECK(visible_names_in(dir).empty());  // a temporary name until the commit
    folder.commit();
  }
  CHECK(visible_names_in(dir) == std::set<std::string>{"inspect.json"});
  const std::string text = read_text(dir / "inspect.json");
  CHECK(text.back() == '\n');
  const nlohmann::json json = nlohmann::json::parse(text);
  CHECK(json.at("pixel") == nlohmann::json::array({32, 35}));
  CHECK(json.at("accel") == "bvh");
  CHECK(json.at("ray").at("origin") == nlohmann::json::array({0.0, 0.0, 10.0}));
  const Vec3 unit = down.normalized();
  for (int c = 0; c < 3; ++c) CHECK(json.at("ray").at("direction")[c].get<double>() == Approx(unit[c]).margin(1e-12));
  const nlohmann::json& hit = json.at("hit");
  CHECK(hit.at("shape") == 2);
  CHECK(hit.at("t").get<double>() == Approx(11 * down.norm()).epsilon(1e-12));
  CHECK(hit.at("normal") == nlohmann::json::array({0.0, 0.0, 1.0}));
  std::filesystem::remove_all(dir);
}

TEST_CASE("Inspect file: a pixel whose ray hits nothing has a null hit, and a tree's walk still has its root",
          "[app][inspect]") {
  const Scene scene = load_text("inspect_file_miss", kSmallScene);
  const auto kdbvh = make_accelerator(AccelKind::kKdBvh, scene.shapes);
  const std::filesystem::path dir = fresh_temp_dir("raycast_inspect_file", "miss");
  {
    // Row 12 from the top: the mirror of row 35, looking up past the spheres (|y| > 1 at z = 0).
    REQUIRE(10 * small_scene_direction(32, 12).y() > 1);
    OutputFolder folder(dir.string());
    const PixelInspection inspection = add_inspect_file(folder, scene, scene.camera, ImageSize{64, 48}, *kdbvh,
                                                        AccelKind::kKdBvh, PixelChoice{32, 12});
    CHECK_FALSE(inspection.hit);
    folder.commit();
  }
  const nlohmann::json json = nlohmann::json::parse(read_text(dir / "inspect.json"));
  CHECK(json.at("accel") == "kdbvh");
  CHECK(json.at("hit").is_null());
  REQUIRE_FALSE(json.at("steps").empty());
  CHECK(json.at("steps")[0].at("kind") == "box");
  CHECK(json.at("steps")[0].at("level") == 0);
  std::filesystem::remove_all(dir);
}
