// SceneJob driven directly: a build hands over a structure that answers as the linear list does,
// a reload reads the file with the loader it is given and builds over the new scene, and what
// goes wrong on its thread (a broken file, any other exception) comes back as the job's error.
// A gated loader holds a reload open while the test looks at it, so nothing depends on timing.
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "scene/scene_file.h"
#include "session_support.h"
#include "temp_dir.h"
#include "test_scenes.h"
#include "test_values.h"
#include "viewer/scene_job.h"

using namespace raycast;
using namespace raycast::session_support;
namespace fs = std::filesystem;

namespace {

// Rays through a 9 x 7 grid of kSmallScene's view: what a structure must answer as the linear list does.
void check_answers_like_linear_list(const Scene& scene, const Accelerator& structure) {
  const auto linear = make_accelerator(AccelKind::kLinear, scene.shapes);
  int hits = 0;
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 9; ++x) {
      const Ray ray = scene.camera.primary_ray(x, y, 9, 7);
      const std::optional<SceneHit> expected = linear->closest_hit(ray, Interval{});
      const std::optional<SceneHit> answer = structure.closest_hit(ray, Interval{});
      INFO("ray " << x << ", " << y);
      REQUIRE(answer.has_value() == expected.has_value());
      if (!expected) continue;
      ++hits;
      CHECK(answer->shape_index == expected->shape_index);
      CHECK(answer->hit.t == expected->hit.t);
    }
  CHECK(hits > 0);
}

}  // namespace

TEST_CASE("Scene job: a new job is idle, runs nothing and has nothing to hand over", "[viewer][scene_job]") {
  SceneJob job;
  CHECK(job.idle());
  CHECK_FALSE(job.running());
  CHECK_FALSE(job.reloading());
  CHECK_FALSE(job.building());
  CHECK(job.wait_for(0));
  CHECK_FALSE(job.take_finished());
}

TEST_CASE("Scene job: a build hands over the kind asked for, answering as the linear list, exactly once",
          "[viewer][scene_job]") {
  const Scene scene = load_text("scene_job_build", kSmallScene);
  SceneJob job;
  job.start_build(scene.shapes, AccelKind::kBvh);
  REQUIRE(job.wait_for(kJobDeadlineSeconds));
  CHECK_FALSE(job.idle());  // ended, but its result waits to be taken
  std::optional<PreparedScene> prepared = job.take_finished();
  REQUIRE(prepared);
  CHECK_FALSE(prepared->reload);
  CHECK_FALSE(prepared->scene);  // a build brings no scene of its own
  CHECK(prepared->error.empty());
  CHECK(prepared->kind == AccelKind::kBvh);
  CHECK(prepared->seconds >= 0);
  REQUIRE(prepared->built.structure);
  CHECK(prepared->built.structure->box_levels() > 0);  // a tree, not the list
  check_answers_like_linear_list(scene, *prepared->built.structure);
  CHECK(job.idle());
  CHECK_FALSE(job.take_finished());  // once

  job.start_build(scene.shapes, AccelKind::kKdBvh);  // the next job, once idle
  REQUIRE(job.wait_for(kJobDeadlineSeconds));
  prepared = job.take_finished();
  REQUIRE(prepared);
  CHECK(prepared->kind == AccelKind::kKdBvh);
}

TEST_CASE("Scene job: while a reload runs it says so and what it builds, and hands nothing over yet",
          "[viewer][scene_job]") {
  const RemovedAtEnd folder{fresh_temp_dir("raycast_scene_job", "reload")};
  const fs::path path = folder.path / "small.scn";
  std::ofstream(path) << kSmallScene << "sphere 0 0 0 0\n";  // a degenerate sphere: one warning
  ReadGate gate;
  SceneJob job;
  const OpenedAtEnd opened{gate};  // after the job: a failing check does not leave its destructor waiting
  job.start_reload(path.string(), AccelKind::kKdBvh, gate.loader());
  CHECK(job.running());
  CHECK(job.reloading());
  CHECK(job.building() == AccelKind::kKdBvh);
  CHECK_FALSE(job.idle());
  CHECK_FALSE(job.wait_for(0));  // held at the gate
  CHECK_FALSE(job.take_finished());

  gate.allow_one();
  REQUIRE(job.wait_for(kJobDeadlineSeconds));
  CHECK_FALSE(job.reloading());
  CHECK_FALSE(job.building());
  std::optional<PreparedScene> prepared = job.take_finished();
  REQUIRE(prepared);
  CHECK(gate.reads() == 1);
  CHECK(prepared->reload);
  CHECK(prepared->error.empty());
  CHECK(prepared->kind == AccelKind::kKdBvh);
  REQUIRE(prepared->scene);
  CHECK(prepared->scene->path == path.string());
  CHECK(prepared->scene->shapes.size() == 3);  // the degenerate sphere skipped
  REQUIRE(prepared->warnings.size() == 1);
  CHECK_THAT(prepared->warnings[0], Catch::Contains("degenerate"));
  REQUIRE(prepared->built.structure);
  check_answers_like_linear_list(*prepared->scene, *prepared->built.structure);
}

TEST_CASE("Scene job: a reload of a broken file hands over its FILE:LINE error and no scene", "[viewer][scene_job]") {
  const RemovedAtEnd folder{fresh_temp_dir("raycast_scene_job", "broken")};
  const fs::path path = folder.path / "broken.scn";
  std::ofstream(path) << "camera 0 0 10 0.5\nsphere 1 2\n";
  SceneJob job;
  job.start_reload(path.string(), AccelKind::kBvh, load_scene);
  REQUIRE(job.wait_for(kJobDeadlineSeconds));
  const std::optional<PreparedScene> prepared = job.take_finished();
  REQUIRE(prepared);
  CHECK(prepared->reload);
  CHECK(prepared->kind == AccelKind::kBvh);
  CHECK_THAT(prepared->error, Catch::StartsWith(path.string() + ":2: sphere"));
  CHECK_FALSE(prepared->scene);
  CHECK_FALSE(prepared->built.structure);
}

TEST_CASE("Scene job: a reload of a file with several errors hands over the first, the count and every line",
          "[viewer][scene_job]") {
  const RemovedAtEnd folder{fresh_temp_dir("raycast_scene_job", "errors")};
  const fs::path path = folder.path / "errors.scn";
  std::ofstream(path) << "camera 0 0 10 0.5\nsphere 1 2 3\nspehre 0 0 0 1\n";
  SceneJob job;
  job.start_reload(path.string(), AccelKind::kBvh, load_scene);
  REQUIRE(job.wait_for(kJobDeadlineSeconds));
  const std::optional<PreparedScene> prepared = job.take_finished();
  REQUIRE(prepared);
  const std::string first =
      path.string() + ":2: sphere: expected 4 numbers (centre x y z, radius), found 3: radius missing";
  const std::string second = path.string() + ":3: unknown command 'spehre' (did you mean sphere?)";
  CHECK(prepared->error == first);
  CHECK(prepared->error_count == 2);
  CHECK(prepared->error_lines == "raycast: " + first + "\nraycast: " + second + "\n");
  CHECK_FALSE(prepared->scene);
}

TEST_CASE("Scene job: any other exception on its thread becomes the job's error, not a crash", "[viewer][scene_job]") {
  SceneJob job;
  job.start_reload("anything.scn", AccelKind::kKdBvh, [](const std::string&, std::vector<std::string>&) -> Scene {
    throw std::runtime_error("the disk went away");
  });
  REQUIRE(job.wait_for(kJobDeadlineSeconds));
  const std::optional<PreparedScene> prepared = job.take_finished();
  REQUIRE(prepared);
  CHECK(prepared->error == "the disk went away");
  CHECK(prepared->reload);
  CHECK(prepared->kind == AccelKind::kKdBvh);
  CHECK_FALSE(prepared->scene);
  CHECK(job.idle());
}

TEST_CASE("Scene job: its destructor waits for the running job to end", "[viewer][scene_job]") {
  std::atomic<bool> loaded{false};
  {
    SceneJob job;
    job.start_reload("small.scn", AccelKind::kLinear, [&loaded](const std::string& file, std::vector<std::string>&) {
      Scene scene = load_text("scene_job_destructor", kSmallScene);
      scene.path = file;
      loaded = true;
      return scene;
    });
  }
  CHECK(loaded);
}
