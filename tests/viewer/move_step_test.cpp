// The first step of w a s d e c from the scene's size: a hundredth of its bounding box's
// diagonal, worked out by hand for boxes and spheres; and a reload of a scene of another size
// starting again from its own step.
#include <catch2/catch.hpp>

#include <fstream>

#include "session_support.h"
#include "test_scenes.h"
#include "viewer/move_step.h"
#include "viewer/viewer.h"

using namespace raycast;
using namespace raycast::session_support;

TEST_CASE("Move step: a hundredth of the diagonal of the box around every shape", "[viewer][camera]") {
  // A 3 x 4 x 12 box: its diagonal is 13.
  CHECK(scene_move_step(load_text("step_box", "camera 0 0 50 0.5\nbox 0 0 0 3 4 12\n")) == Approx(0.13));
  // Two unit spheres 98 apart along x: the box runs from -1 to 99 in x and -1 to 1 in y and z.
  CHECK(scene_move_step(load_text("step_spheres", "camera 0 0 50 0.5\nsphere 0 0 0 1\nsphere 98 0 0 1\n")) ==
        Approx(0.01 * std::sqrt(100.0 * 100 + 2 * 2 + 2 * 2)));
  // A city and a molecule: each gets a step its own size.
  CHECK(scene_move_step(load_text("step_city", "camera 0 0 50 0.5\nbox 0 0 0 3000 4000 12000\n")) == Approx(130));
  CHECK(scene_move_step(load_text("step_molecule", "camera 0 0 50 0.5\nbox 0 0 0 3e-6 4e-6 12e-6\n")) ==
        Approx(1.3e-7));
}

TEST_CASE("Move step: a scene without extent gets the fallback step", "[viewer][camera]") {
  CHECK(scene_move_step(load_text("step_empty", "camera 0 0 5 0.5\n")) == kFallbackMoveStep);
}

TEST_CASE("Move step: the window starts from the scene's step, and a reload of another size resets it",
          "[viewer][camera][session]") {
  RemovedAtEnd folder{fresh_temp_dir("raycast_move_step", "reload")};
  const fs::path scene = folder.path / "scene.scn";
  std::ofstream(scene) << "screen 16 12\ncamera 0 0 30 0.5\nbox 0 0 0 3 4 12\n";
  Viewer v(load_file(scene), small_settings(folder.path / "out"));
  Clock::time_point now{};
  CHECK(v.state().move_step == Approx(0.13));
  v.key('+');  // the user's own step: kept by a reload of the same size
  tick_until_idle(v, now);
  CHECK(v.state().move_step == Approx(0.26));
  std::ofstream(scene) << "screen 16 12\ncamera 0 0 30 0.5\nbrdf 1 0 0 0 0 0 1\nbox 0 0 0 3 4 12\n";
  v.key('r');
  tick_until_idle(v, now);
  CHECK(v.state().move_step == Approx(0.26));
  std::ofstream(scene) << "screen 16 12\ncamera 0 0 30 0.5\nbox 0 0 0 30 40 120\n";  // ten times the size
  v.key('r');
  tick_until_idle(v, now);
  CHECK(v.state().move_step == Approx(1.3));
}
