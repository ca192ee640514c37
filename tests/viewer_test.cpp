// The window's session without a window: `p` writes when the frame is ready, `r` reads the file
// in the background and keeps the old scene on an error, presses of `r` gather, and a timing
// that interrupted a render resumes it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <mutex>
#include <set>
#include <thread>

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include "core/image_memory.h"
#include "core/output_folder.h"
#include "render/colour_map.h"
#include "render/orbit.h"
#include "scene/camera_line.h"
#include "scene/scene_file.h"
#include "session_support.h"
#include "temp_dir.h"
#include "test_scenes.h"
#include "viewer/overlay_text.h"
#include "viewer/viewer_session.h"

using namespace raycast;
namespace fs = std::filesystem;

using namespace raycast::session_support;

TEST_CASE("Viewer session: p after a finished render writes the images at once", "[viewer][session]") {
  SmallSession session("write_now");
  ViewerSession& v = session.v;
  const fs::path& dir = session.folder.path;
  request_render(v, 1);
  run_until_idle(v);
  REQUIRE(v.frame_complete);

  write_images_when_ready(v);
  REQUIRE_FALSE(v.write_pending);
  for (const char* name :
       {"diffuse.png", "depth.png", "normal.png", "diffuse.pfm", "depth.pfm", "normal.pfm", "render.json"})
    CHECK(fs::is_regular_file(dir / "out" / "0001" / name));
  CHECK(v.message == "wrote " + (dir / "out" / "0001").string() + "/");
}

TEST_CASE("Viewer session: each p writes a new numbered folder and never over an earlier one's files",
          "[viewer][session]") {
  SmallSession session("write_numbered");
  ViewerSession& v = session.v;
  const fs::path& dir = session.folder.path;
  request_render(v, 1);
  run_until_idle(v);
  write_images_when_ready(v);
  const std::string first = file_text(dir / "out" / "0001" / "render.json");
  v.state.camera.eye += Vec3(0, 0, 1);  // a key moved the camera: the second set differs
  camera_moved(v);
  run_until_rested(v);
  write_images_when_ready(v);
  CHECK(file_text(dir / "out" / "0001" / "render.json") == first);  // untouched
  const std::string second = file_text(dir / "out" / "0002" / "render.json");
  CHECK(second != first);
  CHECK_THAT(second, Catch::Contains("\"camera\":\"camera 0 0 11 0.5 q 1 0 0 0\""));
  CHECK_THAT(first, Catch::Contains("\"camera\":\"camera 0 0 10 0.5 q 1 0 0 0\""));

  // Numbers go on after the highest there, even past a gap or from an earlier run; other
  // folders and files do not count.
  fs::create_directories(dir / "out" / "0007");
  fs::create_directories(dir / "out" / "notes");
  fs::create_directories(dir / "out" / "12x");
  std::ofstream(dir / "out" / "0099") << "a file, not a folder";
  write_images_when_ready(v);
  CHECK(fs::is_regular_file(dir / "out" / "0008" / "render.json"));
  CHECK(v.message == "wrote " + (dir / "out" / "0008").string() + "/");
}

TEST_CASE("Viewer session: two windows pressing p at once, beside a --write into out, never share a folder",
          "[viewer][session]") {
  SmallSession first("write_two_windows");
  const fs::path& dir = first.folder.path;
  ViewerSession second(load_file(dir / "small.scn"), small_settings(dir / "out"));
  second.state.camera.eye += Vec3(0, 0, 1);  // the second window's sets differ from the first's
  for (ViewerSession* v : {&first.v, &second}) {
    request_render(*v, 1);
    run_until_idle(*v);
    REQUIRE(v->frame_complete);
  }
  constexpr int kPresses = 25;
  std::vector<std::string> messages[2];
  const auto press = [&](ViewerSession& v, std::vector<std::string>& said) {
    for (int i = 0; i < kPresses; ++i) {
      write_images_when_ready(v);
      said.push_back(v.message);
    }
  };
  std::thread one(press, std::ref(first.v), std::ref(messages[0]));
  std::thread two(press, std::ref(second), std::ref(messages[1]));
  for (int i = 0; i < kPresses; ++i) {  // --write out, in the folder that holds the numbered ones
    OutputFolder folder((dir / "out").string());
    folder.write("render.json", "{}");
    folder.commit();
  }
  one.join();
  two.join();

  std::set<std::string> folders;
  for (int window = 0; window < 2; ++window)
    for (const std::string& message : messages[window]) {
      REQUIRE(message.rfind("wrote ", 0) == 0);
      const fs::path folder = message.substr(6, message.size() - 7);
      folders.insert(folder.string());
      INFO(folder);
      CHECK_THAT(file_text(folder / "render.json"),
                 Catch::Contains(window == 0 ? "camera 0 0 10 0.5" : "camera 0 0 11 0.5"));
      CHECK(fs::is_regular_file(folder / "depth.pfm"));
    }
  CHECK(folders.size() == 2 * kPresses);
  std::size_t numbered = 0;
  for (const auto& entry : fs::directory_iterator(dir / "out")) numbered += entry.is_directory();
  CHECK(numbered == 2 * kPresses);
  CHECK(file_text(dir / "out" / "render.json") == "{}");
}

TEST_CASE("Viewer session: a p that fails leaves no folder behind", "[viewer][session]") {
  SmallSession session("write_fails");
  ViewerSession& v = session.v;
  const fs::path& dir = session.folder.path;
  request_render(v, 1);
  run_until_idle(v);
  // A file-size limit makes every image fail (EFBIG, with SIGXFSZ ignored), for any user.
  struct rlimit saved;
  ::getrlimit(RLIMIT_FSIZE, &saved);
  const auto saved_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = 100;
  ::setrlimit(RLIMIT_FSIZE, &small);
  write_images_when_ready(v);
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, saved_handler);
  CHECK(v.message == "write failed (see terminal)");
  CHECK(fs::is_empty(dir / "out"));
}

TEST_CASE("Viewer session: p during a render waits and writes when the full pass ends", "[viewer][session]") {
  SmallSession session("write_later");
  ViewerSession& v = session.v;
  const fs::path& dir = session.folder.path;
  start_pass(v);
  write_images_when_ready(v);  // the pass has only started: nothing can be written yet
  REQUIRE(v.write_pending);
  REQUIRE_FALSE(fs::exists(dir / "out"));

  run_until_idle(v);
  REQUIRE_FALSE(v.write_pending);
  CHECK(fs::is_regular_file(dir / "out" / "0001" / "depth.pfm"));
  CHECK(fs::is_regular_file(dir / "out" / "0001" / "render.json"));
}

TEST_CASE("Viewer session: a reload that fails keeps the old scene, a good one replaces it", "[viewer][session]") {
  const fs::path dir = fresh_temp_dir("raycast_session", "reload");
  const fs::path path = dir / "scene.scn";
  std::ofstream(path) << kSmallScene;  // three shapes
  ViewerSession v(load_file(path), small_settings(dir / "out"));
  v.state.camera.eye += Vec3(0, 0, 1);  // a key moved the camera
  REQUIRE(v.scene->shapes.size() == 3);

  std::ofstream(path) << "screen 64 48\nsphere 0 0\n";  // a sphere with two of its four numbers
  reload(v);
  run_until_idle(v);
  CHECK(v.scene->shapes.size() == 3);
  CHECK(v.message == "reload failed (see terminal)");
  CHECK_FALSE(v.render_wanted);

  std::ofstream(path) << "screen 64 48\ncamera 0 0 12 0.5\nsphere 0 0 0 1\n";
  reload(v);
  finish_scene_job(v);
  CHECK(v.scene->shapes.size() == 1);
  CHECK(v.message == "reloaded");
  CHECK(v.state.camera.eye == Vec3(0, 0, 12));          // the new scene's camera: its line changed
  CHECK(v.accelerators.count(AccelKind::kKdBvh) == 1);  // built by the reload, over the new shapes
  CHECK(v.render_wanted);
  run_until_idle(v);
  CHECK(v.frame_complete);
  fs::remove_all(dir);
}

TEST_CASE("Viewer session: renders that cancel a timing say so once, however many start before it stops",
          "[viewer][session]") {
  const fs::path dir = fresh_temp_dir("raycast_session", "cancel_once");
  std::ofstream(dir / "many.scn") << many_spheres_scene();
  ViewerSession v(load_file(dir / "many.scn"), small_settings(dir / "out"));
  start_timing(v);
  REQUIRE(v.timing.running());  // set before start_timing returns: the first render below cancels it
  // stdout into a file for the while: the message is printed, not returned.
  std::fflush(stdout);
  const int saved = ::dup(STDOUT_FILENO);
  const fs::path captured = dir / "stdout.txt";
  const int file = ::open(captured.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(file, STDOUT_FILENO);
  // A drag: a render per mouse event. However soon the cancelled timing stops, the line must
  // come exactly once (how many renders come before it stops depends on the machine, so a
  // fast one may not repeat the line even without the fix; it can never print it twice with it).
  for (int i = 0; i < 18; ++i) start_render(v);
  std::fflush(stdout);
  ::dup2(saved, STDOUT_FILENO);
  ::close(saved);
  ::close(file);
  v.job.cancel();
  v.timing.cancel();
  std::ifstream in(captured);
  std::string line;
  int said = 0;
  while (std::getline(in, line)) said += line == "timing cancelled: a new render started";
  CHECK(said == 1);
  fs::remove_all(dir);
}

TEST_CASE("Viewer session: a timing that interrupted a render renders again when it ends", "[viewer][session]") {
  const fs::path dir = fresh_temp_dir("raycast_session", "resume");
  std::ofstream(dir / "many.scn") << many_spheres_scene();
  ViewerSettings settings = small_settings(dir / "out");
  settings.width = kManyWidth;
  settings.height = kManyHeight;
  settings.accel = AccelKind::kLinear;  // slow enough to be running when `t` comes
  ViewerSession v(load_file(dir / "many.scn"), settings);
  start_pass(v);

  start_timing(v);
  REQUIRE(v.resume_after_timing);
  REQUIRE_FALSE(v.job.running());  // the render gave way to the timing
  REQUIRE(v.timing.running());
  v.timing.request_cancel();  // Esc: five passes of every kind over 2,500 spheres would take a while
  while (v.timing.running()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const std::optional<TimingResult> result = v.timing.take_finished();
  REQUIRE(result);
  timing_finished(v, *result);
  CHECK_THAT(v.message, Catch::StartsWith("timing cancelled"));
  CHECK(v.render_wanted);  // the interrupted render comes back
  CHECK_FALSE(v.resume_after_timing);
  v.job.cancel();
  fs::remove_all(dir);
}

TEST_CASE("Viewer session: a finished timing shows every accelerator's average", "[viewer][session]") {
  const fs::path dir = fresh_temp_dir("raycast_session", "timing");
  std::ofstream(dir / "small.scn") << kSmallScene;
  ViewerSettings settings = small_settings(dir / "out");
  settings.width = 16;
  settings.height = 12;
  ViewerSession v(load_file(dir / "small.scn"), settings);
  start_timing(v);
  REQUIRE_FALSE(v.resume_after_timing);  // nothing was rendering
  run_until_idle(v);
  CHECK_FALSE(v.render_wanted);
  for (const AccelInfo& info : accel_table()) CHECK(v.message.find(std::string(info.name) + " ") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("Viewer session: a moving camera renders full frames when they take at most 16 ms, else previews",
          "[viewer][session]") {
  SmallSession session("motion");
  ViewerSession& v = session.v;
  camera_moved(v);  // nothing rendered yet: no frame time to go by, so a preview
  CHECK(v.wanted_step == kPreviewStep);
  CHECK(v.refine_pending);

  PassResult fast;
  fast.stats.render_ms = 12;
  v.last_full = fast;
  camera_moved(v);
  CHECK(v.wanted_step == 1);
  CHECK_FALSE(v.refine_pending);
  CHECK(frames_per_second(v) == Approx(1000.0 / 12));

  PassResult slow;
  slow.stats.render_ms = 40;
  v.last_full = slow;
  camera_moved(v);
  CHECK(v.wanted_step == kPreviewStep);
  CHECK(v.refine_pending);
}

TEST_CASE("Viewer session: the first render builds its accelerator in the background, then starts",
          "[viewer][session]") {
  SmallSession session("build");
  ViewerSession& v = session.v;
  request_render(v, 1);
  start_render(v);
  CHECK_FALSE(v.job.running());  // no structure to render with yet
  CHECK(v.render_wanted);        // still wanted: it starts once the structure is there
  CHECK(v.accelerators.empty());
  finish_scene_job(v);  // (requires that a job ran)
  REQUIRE(v.accelerators.count(AccelKind::kKdBvh) == 1);
  start_render(v);
  CHECK(v.job.running());
  run_until_idle(v);
  CHECK(v.frame_complete);
}

TEST_CASE("Viewer session: presses of r while a reload runs are gathered into one more reload", "[viewer][session]") {
  const fs::path dir = fresh_temp_dir("raycast_session", "coalesce");
  const fs::path path = dir / "scene.scn";
  std::ofstream(path) << kSmallScene;
  ViewerSession v(load_file(path), small_settings(dir / "out"));
  // A reader that waits until the test lets it go, so that the reload is certainly still
  // running while r is pressed again; it counts the reads.
  std::mutex mutex;
  std::condition_variable changed;
  int reads_allowed = 0, reads_done = 0;
  v.scene_loader = [&](const std::string& file, std::vector<std::string>& warnings) {
    std::unique_lock<std::mutex> lock(mutex);
    changed.wait(lock, [&] { return reads_allowed > reads_done; });
    ++reads_done;
    return load_scene(file, warnings);
  };
  const auto allow_one_read = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    ++reads_allowed;
    changed.notify_all();
  };

  reload(v);
  REQUIRE(v.scene_job.reloading());
  CHECK_THAT(status_text(v), Catch::StartsWith("reloading scene.scn"));
  for (int press = 0; press < 5; ++press) reload(v);
  CHECK(v.reload_again);
  std::ofstream(path) << "screen 64 48\ncamera 0 0 10 0.5\nsphere 0 0 0 1\n";
  allow_one_read();
  finish_scene_job(v);
  CHECK(v.scene->shapes.size() == 1);
  REQUIRE(v.scene_job.reloading());  // the five presses: one reload more, which reads the file as it is now
  CHECK_FALSE(v.reload_again);
  std::ofstream(path) << "screen 64 48\ncamera 0 0 10 0.5\nsphere 0 0 0 1\nsphere 2 0 0 1\n";
  allow_one_read();
  finish_scene_job(v);
  CHECK(v.scene->shapes.size() == 2);
  CHECK_FALSE(v.scene_job.running());  // and no third
  CHECK(reads_done == 2);
  run_until_idle(v);
  CHECK(v.frame_complete);
  fs::remove_all(dir);
}

TEST_CASE("Viewer session: a reload still running does not hold up quitting", "[viewer][session]") {
  const fs::path dir = fresh_temp_dir("raycast_session", "quit");
  std::ofstream(dir / "scene.scn") << kSmallScene;
  ViewerSession v(load_file(dir / "scene.scn"), small_settings(dir / "out"));
  std::mutex mutex;
  std::condition_variable released;
  bool release = false;
  v.scene_loader = [&](const std::string& file, std::vector<std::string>& warnings) {
    std::unique_lock<std::mutex> lock(mutex);
    released.wait(lock, [&] { return release; });
    return load_scene(file, warnings);
  };
  reload(v);
  // What the window does on q: it waits a moment for the job, then gives up on it (and exits).
  CHECK_FALSE(v.scene_job.wait_for(0.05));
  CHECK(v.scene_job.reloading());
  {
    std::lock_guard<std::mutex> lock(mutex);
    release = true;
  }
  released.notify_all();
  CHECK(v.scene_job.wait_for(60));  // released, it ends (and the test can destroy the session)
  fs::remove_all(dir);
}

TEST_CASE("Viewer session: after b the overlay shows no time until the new accelerator's frame ends",
          "[viewer][session]") {
  SmallSession session("stale_time");
  ViewerSession& v = session.v;
  request_render(v, 1);
  run_until_idle(v);
  REQUIRE(shown_render_stats(v));             // kdbvh's frame
  v.state.accel = next_accel(v.state.accel);  // what b does, before its render starts
  CHECK_FALSE(shown_render_stats(v));         // not kdbvh's time beside the new name
  const std::vector<std::string> lines = overlay_lines("small.scn", v.state, 0, 0, status_text(v));
  CHECK(std::find(lines.begin(), lines.end(), "render: rendering\xe2\x80\xa6") != lines.end());
  request_render(v, 1);
  run_until_idle(v);
  REQUIRE(shown_render_stats(v));  // the new accelerator's own frame
  CHECK(v.last_full->label.accel == v.state.accel);
}

TEST_CASE("Viewer session: a reload notes its warnings in the overlay, and with --strict they fail it",
          "[viewer][session][strict]") {
  const fs::path dir = fresh_temp_dir("raycast_session", "reload_warnings");
  const fs::path path = dir / "scene.scn";
  std::ofstream(path) << kSmallScene;
  ViewerSettings settings = small_settings(dir / "out");
  ViewerSession v(load_file(path), settings);
  CHECK(warnings_notice(v).empty());
  std::ofstream(path) << "screen 64 48\ncamera 0 0 10 0.5\nbrdf 0.5 0.5 0.5 0 0 0 1\nfrobnicate\nsphere 0 0 0 1\n";
  reload(v);
  finish_scene_job(v);
  CHECK(v.scene->shapes.size() == 1);
  CHECK(warnings_notice(v) == "1 warning (see terminal); any key hides this");

  settings.strict = true;
  ViewerSession strict(load_file(dir / "scene.scn"), settings);  // (the file's warning, read by the test)
  std::ofstream(path) << "screen 64 48\ncamera 0 0 10 0.5\nfrobnicate\nsphere 0 0 0 1\nsphere 2 0 0 1\n";
  reload(strict);
  finish_scene_job(strict);
  CHECK(strict.scene->shapes.size() == 1);  // the old scene kept
  CHECK(strict.message == "reload failed (see terminal)");
  v.job.cancel();
  strict.job.cancel();
  fs::remove_all(dir);
}

TEST_CASE("Viewer session: r keeps a moved view while the file's camera line stays, takes it when it changes",
          "[viewer][session][camera]") {
  const fs::path dir = fresh_temp_dir("raycast_session", "reload_camera");
  const fs::path path = dir / "scene.scn";
  std::ofstream(path) << kSmallScene;
  ViewerSession v(load_file(path), small_settings(dir / "out"));
  const Camera file_camera = v.state.camera;
  REQUIRE(same_camera(v.state.home_camera, file_camera));

  // The camera moved, then the file changed apart from its camera line: the view stays.
  v.state.camera.eye += Vec3(0.5, 0, -1);
  const Camera moved = v.state.camera;
  std::ofstream(path) << kSmallScene << "sphere 0 3 0 0.5\n";
  reload(v);
  finish_scene_job(v);
  REQUIRE(v.scene->shapes.size() == 4);
  CHECK(same_camera(v.state.camera, moved));
  CHECK(same_camera(v.state.home_camera, file_camera));

  // The camera line changed: its author meant a new view, and Backspace's home is it now.
  std::ofstream(path) << "screen 64 48\ncamera 0 1 9 0.5\nsphere 0 0 0 1\n";
  reload(v);
  finish_scene_job(v);
  CHECK(v.state.camera.eye == Vec3(0, 1, 9));
  CHECK(same_camera(v.state.home_camera, v.state.camera));
  fs::remove_all(dir);
}

TEST_CASE("Viewer session: --camera's view is the home, also after r changes the file's camera",
          "[viewer][session][camera]") {
  const fs::path dir = fresh_temp_dir("raycast_session", "camera_option");
  const fs::path path = dir / "scene.scn";
  std::ofstream(path) << kSmallScene;
  ViewerSettings settings = small_settings(dir / "out");
  settings.camera = parse_camera_values("0 0 20 0.25");
  ViewerSession v(load_file(path), settings);
  CHECK(v.state.camera.eye == Vec3(0, 0, 20));
  CHECK(v.state.camera.ry == 0.25);
  std::ofstream(path) << "screen 64 48\ncamera 0 1 9 0.5\nsphere 0 0 0 1\n";
  reload(v);
  finish_scene_job(v);
  CHECK(v.state.camera.eye == Vec3(0, 0, 20));
  CHECK(same_camera(v.state.home_camera, *settings.camera));
  fs::remove_all(dir);
}

TEST_CASE("Viewer session: l prints the view as a camera line and the render's screen line",
          "[viewer][session][camera]") {
  SmallSession session("view_text");
  ViewerSession& v = session.v;
  v.state.camera.eye = Vec3(0.25, -1, 10);
  const std::string text = view_text(v);
  CHECK_THAT(text, Catch::Contains("\ncamera 0.25 -1 10 0.5 q 1 0 0 0\nscreen 64 48\n"));
}

TEST_CASE("Viewer session: a right drag orbits around the point under the cursor, which stays under it",
          "[viewer][session][camera]") {
  // The camera looks down -z from (0, 0, 10); the sphere of radius 1 at (1.5, 0, 0) is seen
  // at column (0.15 / rx + 1) / 2 * 64 = 39.2 (rx = 0.5 * 64 / 48), on the middle row.
  SmallSession session("orbit");
  ViewerSession& v = session.v;
  REQUIRE_FALSE(point_under(v, 39, 23));  // nothing built yet: no point, rather than a wait
  request_render(v, 1);
  run_until_idle(v);
  const std::optional<Vec3> on_sphere = point_under(v, 39, 23);
  REQUIRE(on_sphere);
  CHECK(std::abs((*on_sphere - Vec3(1.5, 0, 0)).norm() - 1) < 1e-9);  // on its surface...
  CHECK(on_sphere->z() > 0.9);                                        // ... the side facing the eye
  CHECK_FALSE(point_under(v, 32, 23));                                // between the spheres: the background
  CHECK_FALSE(point_under(v, -1, 23));                                // outside the window

  start_orbit(v, 39, 23);
  REQUIRE(v.orbit_centre == *on_sphere);
  const double distance = (v.state.camera.eye - *on_sphere).norm();
  orbit_to(v, 49, 18);  // 10 pixels right, 5 up
  CHECK(v.render_wanted);
  CHECK((v.state.camera.eye - *on_sphere).norm() == Approx(distance).epsilon(1e-12));
  CHECK_FALSE(v.state.camera.eye == Vec3(0, 0, 10));
  const std::optional<Vec3> still_under = point_under(v, 39, 23);
  REQUIRE(still_under);
  CHECK((*still_under - *on_sphere).norm() < 1e-6);

  // On the background a drag orbits around the scene's centre.
  start_orbit(v, 32, 23);
  CHECK(v.orbit_centre == scene_centre(*v.scene));
}

TEST_CASE("Viewer session: the wheel moves the eye towards or away from the point under the cursor",
          "[viewer][session][camera]") {
  SmallSession session("wheel");
  ViewerSession& v = session.v;
  request_render(v, 1);
  run_until_idle(v);
  const Vec3 point = *point_under(v, 39, 23);
  const Vec3 eye = v.state.camera.eye;
  wheel(v, 39, 23, 1);  // one notch towards: 0.8 of the distance left, along the same line
  CHECK((v.state.camera.eye - point).norm() == Approx(0.8 * (eye - point).norm()).epsilon(1e-12));
  CHECK((v.state.camera.eye - point).normalized().dot((eye - point).normalized()) == Approx(1).epsilon(1e-12));
  CHECK(v.render_wanted);
  run_until_idle(v);

  // Away on the background: from the scene's centre, by 1 / 0.8 a notch.
  const Vec3 centre = scene_centre(*v.scene);
  const Vec3 before = v.state.camera.eye;
  wheel(v, 32, 23, -2);
  CHECK((v.state.camera.eye - centre).norm() == Approx((before - centre).norm() / 0.64).epsilon(1e-12));
}

TEST_CASE("Viewer session: a timing cancelled after some passes prints their table and says how many",
          "[viewer][session][timing]") {
  SmallSession session("timing_partial");
  ViewerSession& v = session.v;
  const fs::path& dir = session.folder.path;
  TimingResult result;  // Esc during the KdBVH's second pass
  result.cancelled = true;
  result.columns = {TimedAccel{AccelKind::kLinear, {90, 110}, 0.5}, TimedAccel{AccelKind::kKdBvh, {10}, 3},
                    TimedAccel{AccelKind::kBvh, {}, 2}};
  const std::string printed = printed_by(dir, [&] { timing_finished(v, result); });
  CHECK(v.message == "timing cancelled after 3 passes (table in terminal)");
  CHECK(printed == timing_table(result));  // the partial table (timing_table_test checks its rows)

  result.columns = {TimedAccel{AccelKind::kLinear, {}, 0.5}};  // Esc during the first pass
  const std::string nothing = printed_by(dir, [&] { timing_finished(v, result); });
  CHECK(v.message == "timing cancelled before its first pass ended");
  CHECK(nothing == "t: timing cancelled before its first pass ended\n");  // no table of nothing
}

TEST_CASE("Viewer session: a running timing's status gives the expected duration once it is known",
          "[viewer][session][timing][estimate]") {
  const fs::path dir = fresh_temp_dir("raycast_session", "timing_status");
  std::ofstream(dir / "many.scn") << many_spheres_scene();
  ViewerSettings settings = small_settings(dir / "out");
  settings.width = kManyWidth;  // five linear-list passes over 2,500 spheres: it runs for seconds
  settings.height = kManyHeight;
  ViewerSession v(load_file(dir / "many.scn"), settings);
  std::string status;
  const std::string printed = printed_by(dir, [&] {
    start_timing(v);
    while (v.timing.running() && !v.timing.estimate()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    status = status_text(v);
    v.timing.cancel();  // Esc
  });
  INFO(printed);
  INFO(status);
  CHECK_THAT(status, Catch::StartsWith("timing "));
  CHECK_THAT(status, Catch::Contains(" in all, Esc cancels"));
  const std::size_t announced = printed.find("t: expected about ");
  CHECK(announced != std::string::npos);
  CHECK(printed.find(" (each: build, sample and 5 passes)\n", announced) != std::string::npos);
  const std::optional<TimingResult> result = v.timing.take_finished();
  REQUIRE(result);
  timing_finished(v, *result);
  CHECK_THAT(v.message, Catch::StartsWith("timing cancelled"));
  fs::remove_all(dir);
}

TEST_CASE("Viewer session: 4 renders a cost pass, and the overlay gives its scale and mean tests per ray",
          "[viewer][session][cost]") {
  const fs::path dir = fresh_temp_dir("raycast_session", "cost");
  std::ofstream(dir / "small.scn") << kSmallScene;
  ViewerSettings settings = small_settings(dir / "out");
  settings.accel = AccelKind::kLinear;
  ViewerSession v(load_file(dir / "small.scn"), settings);
  request_render(v, 1);
  run_until_idle(v);
  REQUIRE_FALSE(v.job.shows_cost());
  REQUIRE(cost_lines(v).empty());  // not in the cost mode

  v.state.mode = ImageMode::kCost;  // as 4 leaves it
  mode_changed(v);
  REQUIRE(v.render_wanted);  // the shown frame was a normal pass: a cost pass must follow
  run_until_idle(v);
  REQUIRE(v.job.shows_cost());
  REQUIRE(v.last_full->cost);
  // The linear list tests the scene's three shapes on every ray, and no box.
  CHECK(v.last_full->cost->shape_tests_mean == 3);
  CHECK(v.last_full->cost->box_tests_mean == 0);
  const std::vector<std::string> lines = cost_lines(v);
  REQUIRE(lines.size() == 2);
  CHECK_THAT(lines[0], Catch::Contains("tests per ray (box + shape), one log scale for all"));
  CHECK_THAT(lines[1], Catch::Contains("mean 3.0 (0.0 box + 3.0 shape), max 3"));
  mode_changed(v);
  CHECK_FALSE(v.render_wanted);  // already a cost pass: nothing to render

  // The image: every pixel coloured, the background too, by 3 tests on the shared scale.
  const ByteImage image = v.job.snapshot(ImageMode::kCost, DepthRange{}, CostView::kTests);
  const Rgb8 three = turbo(std::log(3.0) / std::log(1e5));
  CHECK((image.values[0] == three[0] && image.values[1] == three[1] && image.values[2] == three[2]));
  v.state.cost_view = CostView::kTime;
  CHECK_THAT(cost_lines(v)[0], Catch::Contains("ns per ray (cycle counter), one log scale for all"));
  CHECK_THAT(cost_lines(v)[1], Catch::StartsWith("ns per ray: mean "));
  fs::remove_all(dir);
}

TEST_CASE("Viewer session: a build that ended but is not taken in yet is not started again and lost",
          "[viewer][session]") {
  // The window's timer once came, tick after tick, between a build's end and its taking-in:
  // each tick started the build again, which dropped the last one's result, and the first frame
  // never came (a loaded machine made it likely). Here the same order of events, step by step.
  SmallSession session("build_pending");
  ViewerSession& v = session.v;
  request_render(v, 1);
  start_render(v);  // no structure yet: the build starts (and may end at once: it is tiny)
  REQUIRE_FALSE(v.scene_job.idle());
  while (v.scene_job.running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  REQUIRE_FALSE(v.scene_job.idle());  // its result waits
  start_render(v);                    // the next tick, before taking it in
  CHECK_FALSE(v.scene_job.running());
  std::optional<PreparedScene> prepared = v.scene_job.take_finished();
  REQUIRE(prepared);  // the first build's result, not dropped
  CHECK(prepared->kind == AccelKind::kKdBvh);
  scene_job_finished(v, std::move(*prepared));
  start_render(v);
  CHECK(v.job.running());
  run_until_idle(v);
  CHECK(v.frame_complete);
}

TEST_CASE(
    "Render size: the window's own, unless memory or the texture limit forbid it, then the largest with its aspect",
    "[viewer][resize]") {
  const std::uint64_t no_limit = std::numeric_limits<std::uint64_t>::max();
  const RenderSize own = fitted_render_size(ImageSize{1000, 500}, 16384, no_limit, 100);
  CHECK((own.size.width == 1000 && own.size.height == 500));
  CHECK(own.note.empty());
  // Memory for a quarter of each side: 250 x 125 pixels of 100 bytes.
  const RenderSize quarter = fitted_render_size(ImageSize{1000, 500}, 16384, 250 * 125 * 100, 100);
  CHECK((quarter.size.width == 250 && quarter.size.height == 125));
  CHECK(quarter.note == "rendering at 250x125, not 1000x500: 3.1 MB of memory left (100 bytes a pixel)");
  // 1.2e8 of 8e8 pixels: each side times sqrt(0.15) = 0.3873.
  const RenderSize big = fitted_render_size(ImageSize{40000, 20000}, 0, 12'000'000'000, 100);
  CHECK(big.note == "rendering at 15491x7745, not 40000x20000: 12.0 GB of memory left (100 bytes a pixel)");
  // A byte less, and it must be smaller, still of the same aspect within a pixel.
  const RenderSize less = fitted_render_size(ImageSize{1000, 500}, 16384, 250 * 125 * 100 - 1, 100);
  CHECK(std::uint64_t(less.size.width) * less.size.height * 100 <= 250 * 125 * 100 - 1);
  CHECK(less.size.width >= 248);
  CHECK(std::abs(less.size.height - less.size.width / 2) <= 1);
  // The texture limit: 40000 x 10000 down to 16384 x 4096.
  const RenderSize wide = fitted_render_size(ImageSize{40000, 10000}, 16384, no_limit, 100);
  CHECK((wide.size.width == 16384 && wide.size.height == 4096));
  CHECK(wide.note == "rendering at 16384x4096, not 40000x10000: the GL texture limit is 16384");
  // No memory at all still renders a pixel.
  const RenderSize none = fitted_render_size(ImageSize{1000, 500}, 0, 0, 100);
  CHECK((none.size.width == 1 && none.size.height == 1));
}

TEST_CASE("Viewer session: a resize beyond the memory renders at the largest size that fits, and says so",
          "[viewer][session][resize]") {
  SmallSession session("resize_memory");
  ViewerSession& v = session.v;
  v.max_texture_side = 16384;
  // 10 MB left: after the window's own buffers (8 bytes a pixel), room for 10e6 - 8 * 400 * 300 bytes.
  v.memory_reader = [] { return std::optional<MemoryAvailable>(MemoryAvailable{10'000'000, "a test"}); };
  CHECK_FALSE(window_resized(v, 400, 300, Clock::now()));
  CHECK(v.resize_pending);
  const std::string printed = printed_by(session.folder.path, [&] { start_pass(v); });
  CHECK(printed.rfind("resize: rendering at ", 0) == 0);
  const double pixels = double(10'000'000 - 8 * 400 * 300) / kWindowBytesPerPixel;
  CHECK(std::uint64_t(v.render_width) * v.render_height <= std::uint64_t(pixels));
  CHECK(v.render_width >= int(std::sqrt(pixels * 4 / 3)) - 1);  // the largest of aspect 4:3
  CHECK(std::abs(v.render_width * 3 - v.render_height * 4) <= 4);
  CHECK(v.render_size_note.find("not 400x300") != std::string::npos);
  run_until_idle(v);
  REQUIRE(v.last_full);
  CHECK(v.last_full->width == v.render_width);
  // Back to a size that fits: the window's own, and no note.
  v.memory_reader = [] { return std::optional<MemoryAvailable>(MemoryAvailable{1'000'000'000, "a test"}); };
  CHECK_FALSE(window_resized(v, 80, 60, Clock::now()));
  start_pass(v);
  CHECK((v.render_width == 80 && v.render_height == 60));
  CHECK(v.render_size_note.empty());
  run_until_idle(v);
}

TEST_CASE("Viewer session: a window larger than GL can draw is shrunk to the largest that can be, with its aspect",
          "[viewer][session][resize]") {
  SmallSession session("resize_texture");
  ViewerSession& v = session.v;
  v.max_texture_side = 8192;
  std::optional<ImageSize> shrunk;
  const std::string printed =
      printed_by(session.folder.path, [&] { shrunk = window_resized(v, 32767, 16000, Clock::now()); });
  REQUIRE(shrunk);
  CHECK(printed == "resize: window shrunk to 8192x4000 from 32767x16000: GL draws at most 8192 pixels a side\n");
  CHECK(shrunk->width == 8192);
  CHECK(shrunk->height == int(16000.0 * 8192 / 32767));
  CHECK(v.window_too_big);                                 // drawn nothing until the reshape arrives
  CHECK((v.window_width == 64 && v.window_height == 48));  // still the old size
  CHECK(v.window_size_note.find("GL draws at most 8192 pixels a side") != std::string::npos);
  CHECK_FALSE(window_resized(v, shrunk->width, shrunk->height, Clock::now()));  // the reshape arrives
  CHECK_FALSE(v.window_too_big);
  CHECK(v.window_width == 8192);
  CHECK_FALSE(v.window_size_note.empty());  // still said, until the user resizes again
  CHECK_FALSE(window_resized(v, 100, 80, Clock::now()));
  CHECK(v.window_size_note.empty());
}
