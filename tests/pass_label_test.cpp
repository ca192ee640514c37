// A frame knows what made it: `p` pressed during a pass writes that pass's frame under the
// accelerator, build time, render time and camera of that pass, whatever `b`, `r` or a camera
// move did before it ended; where the pass is cut short, the session says that it writes the
// next full frame, and writes that one under its own labels.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "scene/camera_line.h"
#include "session_support.h"
#include "viewer/viewer_session.h"

using namespace raycast;
using namespace raycast::session_support;
namespace fs = std::filesystem;

namespace {

// render.json in folder against the pass that made the images, and its accelerator's own build.
void check_labelled_by(const fs::path& folder, const PassResult& pass, const BuiltAccelerator& built) {
  const nlohmann::json record = nlohmann::json::parse(file_text(folder / "render.json"));
  INFO(folder);
  CHECK(record.at("accel") == accel_name(pass.label.accel));
  CHECK(record.at("build_ms") == built.build_ms);
  CHECK(pass.label.build_ms == built.build_ms);
  CHECK(record.at("render_ms") == pass.stats.render_ms);
  CHECK(record.at("camera") == camera_line(pass.camera));
  CHECK(record.at("width") == pass.width);
}

// Waits for the running pass and takes it in, as the window's timer would, before anything else.
PassResult finish_pass(ViewerSession& v) {
  while (v.job.running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const std::optional<PassResult> pass = v.job.take_finished();
  REQUIRE(pass);
  pass_finished(v, *pass);
  return *pass;
}

// A session on the grid of spheres with the linear list: a full pass lasts long enough (about
// 4e7 sphere tests) to be running still when the next key comes.
struct SlowSession {
  explicit SlowSession(const std::string& name)
      : folder{fresh_temp_dir("raycast_pass_label", name)}, v(load(), settings()) {}
  Scene load() {
    std::ofstream(folder.path / "many.scn") << many_spheres_scene();
    return load_file(folder.path / "many.scn");
  }
  ViewerSettings settings() const {
    ViewerSettings settings = small_settings(folder.path / "out");
    settings.width = 64;
    settings.height = 256;
    settings.accel = AccelKind::kLinear;
    return settings;
  }
  RemovedAtEnd folder;
  ViewerSession v;
};

}  // namespace

TEST_CASE("Pass labels: p then b writes the frame p was pressed for under its own accelerator, every pair",
          "[viewer][session][labels]") {
  for (const AccelInfo& first : accel_table())
    for (const AccelInfo& second : accel_table()) {
      if (first.kind == second.kind) continue;
      INFO(accel_name(first.kind) << " then b to " << accel_name(second.kind));
      SmallSession session("p_then_b");
      ViewerSession& v = session.v;
      v.state.accel = first.kind;
      v.state.mode = ImageMode::kCost;  // the cost pass of the reproduction
      request_render(v, 1);
      run_until_idle(v);  // first built, its first frame shown

      start_pass(v);
      write_images_when_ready(v);  // p: the pass has not been taken in, so it waits
      REQUIRE(v.write_pending);
      v.state.accel = second.kind;  // b: second is not built yet, so its build starts
      request_render(v, 1);
      start_render(v);
      REQUIRE(v.accelerators.count(second.kind) == 0);
      const PassResult pass = finish_pass(v);  // the first's pass ends before second's build
      REQUIRE_FALSE(v.write_pending);
      REQUIRE(pass.label.accel == first.kind);
      check_labelled_by(session.folder.path / "out" / "0001", pass, v.accelerators.at(first.kind));
      CHECK_FALSE(shown_render_stats(v));  // not the first's time beside the second's name

      run_until_idle(v);  // second's build, then its own frame
      REQUIRE(v.last_full->label.accel == second.kind);
      CHECK(shown_render_stats(v));
    }
}

TEST_CASE("Pass labels: p then b to a built accelerator writes the next frame, says so, labels it right",
          "[viewer][session][labels]") {
  SlowSession session("p_then_built_b");
  ViewerSession& v = session.v;
  v.state.accel = AccelKind::kBvh;
  request_render(v, 1);
  run_until_idle(v);  // the BVH built and its frame shown
  v.state.accel = AccelKind::kLinear;
  start_pass(v);  // the linear list: slow
  write_images_when_ready(v);
  REQUIRE(v.write_pending);
  v.state.accel = AccelKind::kBvh;
  request_render(v, 1);
  const std::string said = printed_by(session.folder.path, [&] { start_render(v); });
  CHECK_THAT(said, Catch::Contains("p: the frame p was pressed for did not end (a new render replaced it); "
                                   "writing the next full frame instead"));
  CHECK(v.message == "p: writing the next full frame");
  const PassResult pass = finish_pass(v);
  REQUIRE(pass.label.accel == AccelKind::kBvh);
  REQUIRE_FALSE(v.write_pending);
  check_labelled_by(session.folder.path / "out" / "0001", pass, v.accelerators.at(AccelKind::kBvh));
}

TEST_CASE("Pass labels: a camera move after p writes the next frame with its own camera", "[viewer][session][labels]") {
  SlowSession session("p_then_move");
  ViewerSession& v = session.v;
  start_pass(v);
  write_images_when_ready(v);
  REQUIRE(v.write_pending);
  v.state.camera.eye += Vec3(0, 0, 1);
  camera_moved(v);
  const std::string said = printed_by(session.folder.path, [&] { start_render(v); });
  CHECK_THAT(said, Catch::Contains("writing the next full frame instead"));
  run_until_idle(v);  // the preview: the slow list moves in coarse frames
  CHECK(v.write_pending);
  REQUIRE(v.refine_pending);
  run_until_rested(v);
  REQUIRE_FALSE(v.write_pending);
  REQUIRE(v.last_full);
  CHECK(v.last_full->camera.eye.z() == Approx(41));
  check_labelled_by(session.folder.path / "out" / "0001", *v.last_full, v.accelerators.at(AccelKind::kLinear));
}

TEST_CASE("Pass labels: a reload after p writes the new scene's frame and says so", "[viewer][session][labels]") {
  SlowSession session("p_then_reload");
  ViewerSession& v = session.v;
  start_pass(v);
  write_images_when_ready(v);
  REQUIRE(v.write_pending);
  std::ofstream(session.folder.path / "many.scn") << many_spheres_scene() << "sphere 0 0 5 0.5\n";  // one more
  reload(v);
  while (v.scene_job.running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  std::optional<PreparedScene> prepared = v.scene_job.take_finished();
  REQUIRE(prepared);
  REQUIRE(v.job.running());  // the pass p waits for is still running when the new scene comes in
  const std::string said = printed_by(session.folder.path, [&] { scene_job_finished(v, std::move(*prepared)); });
  CHECK_THAT(said, Catch::Contains("p: the frame p was pressed for did not end (the scene was reloaded)"));
  run_until_idle(v);
  REQUIRE_FALSE(v.write_pending);
  const nlohmann::json record = nlohmann::json::parse(file_text(session.folder.path / "out" / "0001" / "render.json"));
  CHECK(record.at("shapes") == kManySpheres + 1);
  check_labelled_by(session.folder.path / "out" / "0001", *v.last_full, v.accelerators.at(AccelKind::kLinear));
}
