// A frame knows what made it: `p` pressed during a pass writes that pass's frame under the
// accelerator, build time, render time and camera of that pass, whatever `b`, `r` or a camera
// move did before it ended; where the pass is cut short, the viewer says that it writes the
// next full frame, and writes that one under its own labels.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "scene/camera_line.h"
#include "session_support.h"
#include "viewer/viewer.h"

using namespace raycast;
using namespace raycast::session_support;
namespace fs = std::filesystem;

namespace {

// render.json in folder against the pass that made the images, and its accelerator's own build.
void check_labelled_by(const fs::path& folder, const PassResult& pass, const BuiltAccelerator* built) {
  REQUIRE(built);
  const nlohmann::json record = nlohmann::json::parse(file_text(folder / "render.json"));
  INFO(folder);
  CHECK(record.at("accel") == accel_name(pass.label.accel));
  CHECK(record.at("build_ms") == built->build_ms);
  CHECK(pass.label.build_ms == built->build_ms);
  CHECK(record.at("render_ms") == pass.stats.render_ms);
  CHECK(record.at("camera") == camera_line(pass.camera));
  CHECK(record.at("width") == pass.width);
}

// Ticks until the viewer's first pass of the linear list is running (it is built at once).
void start_slow_pass(Viewer& v, Clock::time_point& now) {
  tick_until(v, now, [&] { return v.schedule().stage() == Stage::kRendering; });
  REQUIRE(v.state().accel == AccelKind::kLinear);
  REQUIRE(v.built(AccelKind::kLinear));
}

// Waits, without a tick, until the running pass has ended (the status no longer shows it).
void wait_for_pass_end(const Viewer& v) {
  const auto deadline = std::chrono::steady_clock::now() + kJobDeadline;
  while (v.status().find("rendering") != std::string::npos && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE(v.status().find("rendering") == std::string::npos);
}

}  // namespace

TEST_CASE("Pass labels: p then b writes the frame p was pressed for under its own accelerator, every pair",
          "[viewer][session][labels]") {
  for (const AccelInfo& first : accel_table())
    for (const AccelInfo& second : accel_table()) {
      if (first.kind == second.kind) continue;
      INFO(accel_name(first.kind) << " then b to " << accel_name(second.kind));
      SmallViewer session("p_then_b", [&](ViewerSettings& settings) { settings.accel = first.kind; });
      Viewer& v = session.v;
      Clock::time_point& now = session.now;
      v.key('4');               // the cost pass of the reproduction
      tick_until_idle(v, now);  // first built, its first frame shown

      // A resize asks for a full pass of the same view, whatever the last frame took; p comes
      // while it runs, then b until second, which none has built yet.
      CHECK_FALSE(v.resize(65, 48));
      now += kResizeSettle;
      v.tick(now);
      REQUIRE(v.schedule().stage() == Stage::kRendering);
      v.key('p');
      REQUIRE(v.schedule().write() == WriteRequest::kWaiting);
      while (v.state().accel != second.kind) v.key('b');
      // The first's pass ends while second is being built, and waits for a tick to take it in
      // (a build taken in first would start second's pass, which replaces it: see below).
      wait_for_pass_end(v);
      tick_until(v, now, [&] { return v.last_full_pass()->width == 65; });
      const PassResult pass = *v.last_full_pass();
      REQUIRE(pass.label.accel == first.kind);
      CHECK(v.schedule().write() == WriteRequest::kNone);
      CHECK_THAT(v.view().overlay,
                 Catch::VectorContains(std::string("render: rendering\xe2\x80\xa6")));  // not the first's time

      tick_until_idle(v, now);  // the write, second's build, then its own frame
      check_labelled_by(session.folder.path / "out" / "0001", pass, v.built(first.kind));
      REQUIRE(v.last_full_pass()->label.accel == second.kind);
      CHECK_FALSE(fs::exists(session.folder.path / "out" / "0002"));
    }
}

TEST_CASE("Pass labels: p then b to a built accelerator writes the next frame, says so, labels it right",
          "[viewer][session][labels]") {
  SlowViewer session("p_then_built_b", AccelKind::kKdBvh);
  Viewer& v = session.v;
  Clock::time_point& now = session.now;
  tick_until_idle(v, now);  // the KdBVH built and its frame shown
  for (v.key('b'); v.state().accel != AccelKind::kLinear; v.key('b')) tick_until_idle(v, now);  // to the list
  start_slow_pass(v, now);
  v.key('p');
  REQUIRE(v.schedule().write() == WriteRequest::kWaiting);
  const std::string said = printed_by(session.folder.path, [&] { v.key('b'); });  // the KdBVH again, built
  REQUIRE(v.state().accel == AccelKind::kKdBvh);
  CHECK_THAT(said, Catch::Contains("p: the frame p was pressed for did not end (a new render replaced it); "
                                   "writing the next full frame instead"));
  CHECK(v.message() == "p: writing the next full frame");
  tick_until_idle(v, now);
  REQUIRE(v.last_full_pass()->label.accel == AccelKind::kKdBvh);
  CHECK(v.schedule().write() == WriteRequest::kNone);
  check_labelled_by(session.folder.path / "out" / "0001", *v.last_full_pass(), v.built(AccelKind::kKdBvh));
  CHECK_FALSE(fs::exists(session.folder.path / "out" / "0002"));
}

TEST_CASE("Pass labels: a camera move after p writes the next frame with its own camera", "[viewer][session][labels]") {
  SlowViewer session("p_then_move");
  Viewer& v = session.v;
  Clock::time_point& now = session.now;
  start_slow_pass(v, now);
  v.key('p');
  REQUIRE(v.schedule().write() == WriteRequest::kWaiting);
  const std::string said = printed_by(session.folder.path, [&] { v.key('s'); });  // back by a step
  CHECK_THAT(said, Catch::Contains("writing the next full frame instead"));
  // No frame has ended yet, so the move is previewed; the stepped clock waits for the preview.
  REQUIRE(v.schedule().stage() == Stage::kPreviewing);
  tick_until(
      v, now, [&] { return v.schedule().stage() == Stage::kPreviewed; }, Clock::duration::zero());
  CHECK(v.schedule().write() == WriteRequest::kWaitingMovedOn);  // a preview is not written
  CHECK_FALSE(fs::exists(session.folder.path / "out"));
  tick_until_idle(v, now);  // refined once the camera rests, and written
  CHECK(v.schedule().write() == WriteRequest::kNone);
  REQUIRE(v.last_full_pass());
  CHECK(v.last_full_pass()->camera.eye.z() == Approx(40 + v.state().move_step));
  check_labelled_by(session.folder.path / "out" / "0001", *v.last_full_pass(), v.built(AccelKind::kLinear));
}

TEST_CASE("Pass labels: a reload after p writes the new scene's frame and says so", "[viewer][session][labels]") {
  SlowViewer session("p_then_reload");
  Viewer& v = session.v;
  Clock::time_point& now = session.now;
  start_slow_pass(v, now);
  v.key('p');
  REQUIRE(v.schedule().write() == WriteRequest::kWaiting);
  std::ofstream(session.folder.path / "many.scn") << many_spheres_scene() << "sphere 0 0 5 0.5\n";  // one more
  // The new scene is read and its list built in moments, while the pass p waits for still runs.
  const std::string said = printed_by(session.folder.path, [&] {
    v.key('r');
    tick_until(v, now, [&] { return v.scene().shapes.size() == std::size_t(kManySpheres + 1); });
  });
  CHECK_THAT(said, Catch::Contains("p: the frame p was pressed for did not end (the scene was reloaded)"));
  tick_until_idle(v, now);
  CHECK(v.schedule().write() == WriteRequest::kNone);
  const nlohmann::json record = nlohmann::json::parse(file_text(session.folder.path / "out" / "0001" / "render.json"));
  CHECK(record.at("shapes") == kManySpheres + 1);
  check_labelled_by(session.folder.path / "out" / "0001", *v.last_full_pass(), v.built(AccelKind::kLinear));
}
