// The window's controller without a window, driven as the window drives it: keys, the mouse,
// resizes and ticks of a stepped clock. `p` writes when the frame is ready, `r` reads the file
// in the background and keeps the old scene on an error, presses of `r` gather, a timing that
// interrupted a render resumes it, and a moving camera previews until it rests.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "core/image_memory.h"
#include "core/output_folder.h"
#include "render/colour_map.h"
#include "render/orbit.h"
#include "scene/camera_line.h"
#include "session_support.h"
#include "test_scenes.h"
#include "viewer/viewer.h"

using namespace raycast;
using namespace raycast::session_support;
namespace fs = std::filesystem;
using std::chrono::milliseconds;

namespace {

bool has_line(const std::vector<std::string>& lines, const std::string& line) {
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

bool has_line_containing(const std::vector<std::string>& lines, const std::string& part) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const std::string& line) { return line.find(part) != std::string::npos; });
}

// The overlay gives a render time ("render 0.4 ms (2500 fps), ..."), not "render: rendering...".
bool shows_render_time(const std::vector<std::string>& overlay) {
  return std::any_of(overlay.begin(), overlay.end(), [](const std::string& line) {
    return line.rfind("render ", 0) == 0 && line.find(" ms (") != std::string::npos;
  });
}

bool starts_with(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

int lines_equal_to(const std::string& text, const std::string& wanted) {
  std::istringstream in(text);
  int count = 0;
  for (std::string line; std::getline(in, line);) count += line == wanted;
  return count;
}

}  // namespace

// ---- p: the images ----

TEST_CASE("Viewer: p after a finished cost pass writes the images at once", "[viewer][session]") {
  SmallViewer session("write_now");
  Viewer& v = session.v;
  const fs::path& dir = session.folder.path;
  v.key('4');
  tick_until_idle(v, session.now);
  REQUIRE(v.frame_complete());
  REQUIRE(v.last_full_pass()->cost);

  v.key('p');
  CHECK(v.schedule().write() == WriteRequest::kNone);  // it waits for no frame...
  CHECK(v.schedule().stage() == Stage::kResting);      // ... and asks for none
  CHECK(v.message() == "p: writing\xe2\x80\xa6");
  tick_until_idle(v, session.now);  // the write runs on a thread of its own
  for (const char* name : {"diffuse.png", "depth.png", "normal.png", "id.png", "diffuse.pfm", "depth.pfm", "normal.pfm",
                           "id.pfm", "cost.png", "cost.pfm", "render.json"})
    CHECK(fs::is_regular_file(dir / "out" / "0001" / name));
  CHECK(v.message() == "wrote " + (dir / "out" / "0001").string() + "/");
}

TEST_CASE("Viewer: p after a plain render measures every ray first, then writes the cost files too",
          "[viewer][session]") {
  SmallViewer session("write_after_cost_pass");
  Viewer& v = session.v;
  const fs::path& dir = session.folder.path;
  tick_until_idle(v, session.now);
  REQUIRE(v.frame_complete());
  REQUIRE_FALSE(v.last_full_pass()->cost);
  const RenderStats plain = v.last_full_pass()->stats;
  const std::string said = printed_by(dir, [&] { v.key('p'); });
  CHECK_THAT(said, Catch::Contains("p: measuring every ray first"));
  CHECK(v.schedule().write() == WriteRequest::kWaiting);
  tick_until_idle(v, session.now);
  REQUIRE(v.last_full_pass()->cost);
  CHECK(fs::is_regular_file(dir / "out" / "0001" / "cost.png"));
  const nlohmann::json json = nlohmann::json::parse(file_text(dir / "out" / "0001" / "render.json"));
  // As --write: the plain render's time, and the cost pass's apart.
  CHECK(json.at("render_ms").get<double>() == Approx(plain.render_ms));
  CHECK(json.at("cost_pass_ms").get<double>() == Approx(v.last_full_pass()->stats.render_ms));
  CHECK(json.at("shape_tests_per_ray").get<double>() == Approx(v.last_full_pass()->cost->shape_tests_mean));
}

TEST_CASE("Viewer: each p writes a new numbered folder and never over an earlier one's files", "[viewer][session]") {
  SmallViewer session("write_numbered");
  Viewer& v = session.v;
  const fs::path& dir = session.folder.path;
  tick_until_idle(v, session.now);
  v.key('p');
  tick_until_idle(v, session.now);
  const std::string first = file_text(dir / "out" / "0001" / "render.json");
  v.key('w');  // forward by the step: the second set differs
  tick_until_idle(v, session.now);
  v.key('p');
  tick_until_idle(v, session.now);
  CHECK(file_text(dir / "out" / "0001" / "render.json") == first);  // untouched
  const std::string second = file_text(dir / "out" / "0002" / "render.json");
  CHECK(second != first);
  Camera forward = v.state().home_camera;  // w moved the eye a step along -z
  forward.eye.z() -= v.state().move_step;
  CHECK_THAT(second, Catch::Contains("\"camera\":\"" + camera_line(forward) + "\""));
  CHECK_THAT(first, Catch::Contains("\"camera\":\"camera 0 0 10 0.5 q 1 0 0 0\""));

  // Numbers go on after the highest there, even past a gap or from an earlier run; other
  // folders and files do not count.
  fs::create_directories(dir / "out" / "0007");
  fs::create_directories(dir / "out" / "notes");
  fs::create_directories(dir / "out" / "12x");
  std::ofstream(dir / "out" / "0099") << "a file, not a folder";
  v.key('p');
  tick_until_idle(v, session.now);
  CHECK(fs::is_regular_file(dir / "out" / "0008" / "render.json"));
  CHECK(v.message() == "wrote " + (dir / "out" / "0008").string() + "/");
}

TEST_CASE("Viewer: two windows pressing p at once, beside a --write into out, never share a folder",
          "[viewer][session]") {
  SmallViewer first("write_two_windows");
  const fs::path& dir = first.folder.path;
  Viewer second(load_file(dir / "small.scn"), small_settings(dir / "out"));
  Clock::time_point second_now{};
  second.key('s');  // back by 0.1: the second window's sets differ from the first's
  tick_until_idle(first.v, first.now);
  tick_until_idle(second, second_now);
  REQUIRE(first.v.frame_complete());
  REQUIRE(second.frame_complete());

  // Each window on a thread of its own, which alone drives it (a Viewer is not thread-safe);
  // each p is written before the next, as by a user who waits to see the last one's message.
  constexpr int kPresses = 25;
  std::vector<std::string> messages[2];
  const auto press = [&](Viewer& v, Clock::time_point& now, std::vector<std::string>& said) {
    for (int i = 0; i < kPresses; ++i) {
      v.key('p');
      if (!ticked_until(v, now, [&] { return v.idle(); })) return;  // (fewer messages: checked below)
      said.push_back(v.message());
    }
  };
  std::thread one(press, std::ref(first.v), std::ref(first.now), std::ref(messages[0]));
  std::thread two(press, std::ref(second), std::ref(second_now), std::ref(messages[1]));
  for (int i = 0; i < kPresses; ++i) {  // --write out, in the folder that holds the numbered ones
    OutputFolder folder((dir / "out").string());
    folder.write("render.json", "{}");
    folder.commit();
  }
  one.join();
  two.join();

  std::set<std::string> folders;
  for (int window = 0; window < 2; ++window) {
    REQUIRE(messages[window].size() == std::size_t(kPresses));
    for (const std::string& message : messages[window]) {
      REQUIRE(starts_with(message, "wrote "));
      const fs::path folder = message.substr(6, message.size() - 7);
      folders.insert(folder.string());
      INFO(folder);
      CHECK_THAT(file_text(folder / "render.json"),
                 Catch::Contains(camera_line(window == 0 ? first.v.state().camera : second.state().camera)));
      CHECK(fs::is_regular_file(folder / "depth.pfm"));
    }
  }
  CHECK(folders.size() == 2 * kPresses);
  std::size_t numbered = 0;
  for (const auto& entry : fs::directory_iterator(dir / "out")) numbered += entry.is_directory();
  CHECK(numbered == 2 * kPresses);
  CHECK(file_text(dir / "out" / "render.json") == "{}");
}

TEST_CASE("Viewer: a p that fails leaves no folder behind", "[viewer][session]") {
  SmallViewer session("write_fails");
  Viewer& v = session.v;
  const fs::path& dir = session.folder.path;
  tick_until_idle(v, session.now);
  // A file-size limit makes every image fail (EFBIG, with SIGXFSZ ignored), for any user. The
  // write runs on a thread of its own: the limit stays until it has ended and been taken in.
  struct rlimit saved;
  ::getrlimit(RLIMIT_FSIZE, &saved);
  const auto saved_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = 100;
  ::setrlimit(RLIMIT_FSIZE, &small);
  v.key('p');
  const bool ended = ticked_until(v, session.now, [&] { return v.idle(); });  // no throw before the limit goes
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, saved_handler);
  REQUIRE(ended);
  CHECK(v.message() == "write failed (see terminal)");
  CHECK(fs::is_empty(dir / "out"));
}

TEST_CASE("Viewer: p during a render waits and writes when the full pass ends", "[viewer][session]") {
  SmallViewer session("write_later");
  Viewer& v = session.v;
  const fs::path& dir = session.folder.path;
  tick_until(v, session.now, [&] { return v.schedule().stage() == Stage::kRendering; });  // built, the pass started
  const std::string said = printed_by(dir, [&] { v.key('p'); });
  CHECK(said == "p: the render is not finished; writing when it is\n");
  REQUIRE(v.schedule().write() == WriteRequest::kWaiting);  // the pass is not taken in before the next tick
  REQUIRE_FALSE(fs::exists(dir / "out"));

  tick_until_idle(v, session.now);
  CHECK(v.schedule().write() == WriteRequest::kNone);
  CHECK(fs::is_regular_file(dir / "out" / "0001" / "depth.pfm"));
  CHECK(fs::is_regular_file(dir / "out" / "0001" / "render.json"));
  CHECK(v.message() == "wrote " + (dir / "out" / "0001").string() + "/");
}

TEST_CASE("Viewer: a finished write or timing is not idle until a tick has taken it in", "[viewer][session]") {
  // --headless and these tests tick until idle() and then read what the jobs left: a job that
  // ended after a tick's look at the jobs must not make the viewer idle before the next tick.
  SmallViewer session("idle_waits", [](ViewerSettings& settings) {
    settings.width = 16;  // a timing of moments
    settings.height = 12;
  });
  Viewer& v = session.v;
  const fs::path out = session.folder.path / "out";
  v.key('4');  // a cost pass: p has nothing to measure first
  tick_until_idle(v, session.now);
  v.key('p');
  // Without ticks, the write ends on its thread (stop would no longer wait for anything).
  const auto deadline = std::chrono::steady_clock::now() + kJobDeadline;
  while (v.unfinished_work() != "nothing" && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(milliseconds(1));
  REQUIRE(v.unfinished_work() == "nothing");
  REQUIRE(fs::exists(out / "0001" / "render.json"));
  CHECK_FALSE(v.idle());
  CHECK(v.message() == "p: writing\xe2\x80\xa6");
  session.now += kTickStep;
  v.tick(session.now);
  CHECK(v.idle());
  CHECK(v.message() == "wrote " + (out / "0001").string() + "/");

  v.key('t');
  while (starts_with(v.status(), "timing ") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(milliseconds(1));
  REQUIRE_FALSE(starts_with(v.status(), "timing "));  // the timing's thread has ended...
  CHECK_FALSE(v.idle());                              // ... but its table is not taken in yet
  session.now += kTickStep;
  v.tick(session.now);
  CHECK(v.idle());
  CHECK_THAT(v.message(), Catch::StartsWith("timing: linear "));
}

TEST_CASE("Viewer: quitting waits for the files of a p pressed just before", "[viewer][session]") {
  SmallViewer session("write_then_quit");
  Viewer& v = session.v;
  const fs::path& dir = session.folder.path;
  v.key('4');  // a cost pass: p writes at once (after a plain one, q would cancel the cost pass p waits for)
  tick_until_idle(v, session.now);
  v.key('p');
  v.key('q');
  REQUIRE(v.quitting());
  CHECK(v.stop(0));  // however short the wait for the other jobs, the images are worth one
  for (const char* name : {"diffuse.png", "depth.pfm", "normal.pfm", "render.json"})
    CHECK(fs::is_regular_file(dir / "out" / "0001" / name));
}

// ---- r: reading the scene again ----

TEST_CASE("Viewer: a reload that fails keeps the old scene, a good one replaces it", "[viewer][session]") {
  const fs::path dir = fresh_temp_dir("raycast_viewer", "reload");
  const RemovedAtEnd removed{dir};
  const fs::path path = dir / "scene.scn";
  std::ofstream(path) << kSmallScene;  // three shapes
  Viewer v(load_file(path), small_settings(dir / "out"));
  Clock::time_point now{};
  tick_until_idle(v, now);
  v.key('w');  // a key moved the camera
  tick_until_idle(v, now);
  REQUIRE(v.scene().shapes.size() == 3);

  std::ofstream(path) << "screen 64 48\nsphere 0 0\n";  // a sphere with two of its four numbers, and no camera
  v.key('r');
  tick_until_idle(v, now);
  CHECK(v.scene().shapes.size() == 3);
  // The first error in full where the user looks, and how many more the terminal lists.
  const std::string failed = "reload failed: " + path.string() +
                             ":2: sphere: expected 4 numbers (centre x y z, radius), found 2: centre z, radius "
                             "missing (and 1 more error in the terminal)";
  CHECK(v.message() == failed);
  CHECK(has_line(v.view().overlay, failed));
  CHECK(v.schedule().stage() == Stage::kResting);  // nothing to render: the picture is the old scene's

  std::ofstream(path) << "screen 64 48\ncamera 0 0 12 0.5\nsphere 0 0 0 1\n";
  v.key('r');
  tick_until(v, now, [&] { return v.scene().shapes.size() == 1; });
  CHECK(v.message() == "reloaded");
  CHECK(v.state().camera.eye == Vec3(0, 0, 12));     // the new scene's camera: its line changed
  CHECK(v.built(AccelKind::kKdBvh) != nullptr);      // built by the reload, over the new shapes...
  CHECK(v.schedule().stage() == Stage::kRendering);  // ... so the new scene's pass starts without a build
  tick_until_idle(v, now);
  CHECK(v.frame_complete());
  REQUIRE(v.last_full_pass());
  CHECK(v.last_full_pass()->camera.eye == Vec3(0, 0, 12));
}

TEST_CASE("Viewer: presses of r while a reload runs are gathered into one more reload", "[viewer][session]") {
  const fs::path dir = fresh_temp_dir("raycast_viewer", "coalesce");
  const RemovedAtEnd removed{dir};
  const fs::path path = dir / "scene.scn";
  std::ofstream(path) << kSmallScene;
  ReadGate gate;  // the reload is certainly still running while r is pressed again
  ViewerHooks hooks;
  hooks.load = gate.loader();
  Viewer v(load_file(path), small_settings(dir / "out"), hooks);
  const OpenedAtEnd opened{gate};
  Clock::time_point now{};
  tick_until_idle(v, now);

  v.key('r');
  CHECK_THAT(v.status(), Catch::StartsWith("reloading scene.scn"));
  for (int press = 0; press < 5; ++press) v.key('r');
  CHECK(v.schedule().reload_queued());
  std::ofstream(path) << "screen 64 48\ncamera 0 0 10 0.5\nsphere 0 0 0 1\n";
  gate.allow_one();
  tick_until(v, now, [&] { return v.scene().shapes.size() == 1; });
  // The five presses: one reload more, started as the first was taken in, which reads the file
  // as it is now.
  CHECK_FALSE(v.schedule().reload_queued());
  CHECK_THAT(v.status(), Catch::StartsWith("reloading scene.scn"));
  std::ofstream(path) << "screen 64 48\ncamera 0 0 10 0.5\nsphere 0 0 0 1\nsphere 2 0 0 1\n";
  gate.allow_one();
  tick_until(v, now, [&] { return v.scene().shapes.size() == 2; });
  tick_until_idle(v, now);
  CHECK(gate.reads() == 2);  // and no third
  CHECK(v.frame_complete());
}

TEST_CASE("Viewer: a reload still running does not hold up quitting", "[viewer][session]") {
  const fs::path dir = fresh_temp_dir("raycast_viewer", "quit");
  const RemovedAtEnd removed{dir};
  std::ofstream(dir / "scene.scn") << kSmallScene;
  ReadGate gate;
  ViewerHooks hooks;
  hooks.load = gate.loader();
  Viewer v(load_file(dir / "scene.scn"), small_settings(dir / "out"), hooks);
  const OpenedAtEnd opened{gate};
  Clock::time_point now{};
  tick_until_idle(v, now);
  v.key('r');
  v.key('q');
  CHECK(v.quitting());
  // What the window does on q: it waits a moment for the job, then gives up on it (and exits).
  CHECK_FALSE(v.stop(0.05));
  CHECK(v.unfinished_work() == "the scene is read again");
  gate.open();
  CHECK(v.stop(60));  // released, it ends, and the viewer may be destroyed
}

TEST_CASE("Viewer: a reload notes its warnings in the overlay, and with --strict they fail it",
          "[viewer][session][strict]") {
  const fs::path dir = fresh_temp_dir("raycast_viewer", "reload_warnings");
  const RemovedAtEnd removed{dir};
  const fs::path path = dir / "scene.scn";
  std::ofstream(path) << kSmallScene;
  ViewerSettings settings = small_settings(dir / "out");
  Viewer v(load_file(path), settings);
  Clock::time_point now{};
  const std::string notice = "1 warning (see terminal); any key hides this";
  tick_until_idle(v, now);
  CHECK_FALSE(has_line(v.view().overlay, notice));
  std::ofstream(path) << "screen 64 48\ncamera 0 0 10 0.5\nbrdf 0.5 0.5 0.5 0 0 0 1\nfrobnicate\nsphere 0 0 0 1\n";
  v.key('r');
  tick_until_idle(v, now);
  CHECK(v.scene().shapes.size() == 1);
  CHECK(has_line(v.view().overlay, notice));
  v.key('1');  // any key: the diffuse image, shown already
  CHECK_FALSE(has_line(v.view().overlay, notice));

  settings.strict = true;
  Viewer strict(load_file(path), settings);  // (the file's warning, read by the test)
  Clock::time_point strict_now{};
  tick_until_idle(strict, strict_now);  // its first frame, which would clear the message below
  // Two warnings: the unknown command, and the shapes before any brdf.
  std::ofstream(path) << "screen 64 48\ncamera 0 0 10 0.5\nfrobnicate\nsphere 0 0 0 1\nsphere 2 0 0 1\n";
  strict.key('r');
  tick_until_idle(strict, strict_now);
  CHECK(strict.scene().shapes.size() == 1);  // the old scene kept
  CHECK(strict.message() ==
        "reload failed: 2 warnings in " + path.string() + ": the picture may not be what the file means (--strict)");
}

// ---- the camera ----

TEST_CASE("Viewer: r keeps a moved view while the file's camera line stays, takes it when it changes",
          "[viewer][session][camera]") {
  const fs::path dir = fresh_temp_dir("raycast_viewer", "reload_camera");
  const RemovedAtEnd removed{dir};
  const fs::path path = dir / "scene.scn";
  std::ofstream(path) << kSmallScene;
  Viewer v(load_file(path), small_settings(dir / "out"));
  Clock::time_point now{};
  const Camera file_camera = v.state().camera;
  REQUIRE(same_camera(v.state().home_camera, file_camera));
  tick_until_idle(v, now);

  // The camera moved, then the file changed apart from its camera line: the view stays.
  v.key('d');
  v.key('w');
  const Camera moved = v.state().camera;
  REQUIRE_FALSE(same_camera(moved, file_camera));
  tick_until_idle(v, now);
  std::ofstream(path) << kSmallScene << "sphere 0 3 0 0.5\n";
  const std::string kept = printed_by(dir, [&] {
    v.key('r');
    tick_until(v, now, [&] { return v.scene().shapes.size() == 4; });
  });
  CHECK_THAT(kept, Catch::Contains("r: the file's camera line is unchanged: keeping the moved view"));
  CHECK(same_camera(v.state().camera, moved));
  CHECK(same_camera(v.state().home_camera, file_camera));
  tick_until_idle(v, now);

  // The camera line changed: its author meant a new view, and Backspace's home is it now.
  std::ofstream(path) << "screen 64 48\ncamera 0 1 9 0.5\nsphere 0 0 0 1\n";
  const std::string taken = printed_by(dir, [&] {
    v.key('r');
    tick_until(v, now, [&] { return v.scene().shapes.size() == 1; });
  });
  CHECK_THAT(taken, Catch::Contains("r: the file's camera line changed: showing its view (the moved view is gone"));
  CHECK(v.state().camera.eye == Vec3(0, 1, 9));
  CHECK(same_camera(v.state().home_camera, v.state().camera));
  v.key('w');
  v.key('\b');
  CHECK(v.state().camera.eye == Vec3(0, 1, 9));
}

TEST_CASE("Viewer: --camera's view is the home, also after r changes the file's camera", "[viewer][session][camera]") {
  const fs::path dir = fresh_temp_dir("raycast_viewer", "camera_option");
  const RemovedAtEnd removed{dir};
  const fs::path path = dir / "scene.scn";
  std::ofstream(path) << kSmallScene;
  ViewerSettings settings = small_settings(dir / "out");
  settings.camera = parse_camera_values("0 0 20 0.25");
  Viewer v(load_file(path), settings);
  Clock::time_point now{};
  CHECK(v.state().camera.eye == Vec3(0, 0, 20));
  CHECK(v.state().camera.ry == 0.25);
  tick_until_idle(v, now);
  REQUIRE(v.last_full_pass());
  CHECK(same_camera(v.last_full_pass()->camera, *settings.camera));  // the first frame is its view
  std::ofstream(path) << "screen 64 48\ncamera 0 1 9 0.5\nsphere 0 0 0 1\n";
  v.key('r');
  tick_until(v, now, [&] { return v.scene().shapes.size() == 1; });
  CHECK(v.state().camera.eye == Vec3(0, 0, 20));
  CHECK(same_camera(v.state().home_camera, *settings.camera));
}

TEST_CASE("Viewer: l prints the view as a camera line and the render's screen line", "[viewer][session][camera]") {
  SmallViewer session("view_text");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  v.key('d');  // right by a step, twice, and down by one
  v.key('d');
  v.key('c');
  CHECK_FALSE(v.resize(80, 60));
  tick_until_idle(v, session.now);  // the new size settles and is rendered
  const std::string text = printed_by(session.folder.path, [&] { v.key('l'); });
  // The file's camera looks along -z with y up: right is +x, down is -y, each sum exact.
  const double step = v.state().move_step;
  Camera moved = v.state().home_camera;
  moved.eye = Vec3(step + step, -step, 10);
  CHECK_THAT(text, Catch::Contains("\n" + camera_line(moved) + "\nscreen 80 60\n"));
}

TEST_CASE("Viewer: a right drag orbits around the point under the cursor, which stays under it",
          "[viewer][session][camera]") {
  // The camera looks down -z from (0, 0, 10); the sphere of radius 1 at (1.5, 0, 0) is seen
  // at column (0.15 / rx + 1) / 2 * 64 = 39.2 (rx = 0.5 * 64 / 48), on the middle row.
  SmallViewer session("orbit");
  Viewer& v = session.v;
  REQUIRE_FALSE(v.point_under(39, 23));  // nothing built yet: no point, rather than a wait
  tick_until_idle(v, session.now);
  const std::optional<Vec3> on_sphere = v.point_under(39, 23);
  REQUIRE(on_sphere);
  CHECK(std::abs((*on_sphere - Vec3(1.5, 0, 0)).norm() - 1) < 1e-9);  // on its surface...
  CHECK(on_sphere->z() > 0.9);                                        // ... the side facing the eye
  CHECK_FALSE(v.point_under(32, 23));                                 // between the spheres: the background
  CHECK_FALSE(v.point_under(-1, 23));                                 // outside the window

  // On the background a drag orbits around the scene's centre.
  const Vec3 centre = scene_centre(v.scene());
  const double from_centre = (v.state().camera.eye - centre).norm();
  v.button(MouseButton::kRight, true, 32, 23);
  v.motion(42, 18);
  v.button(MouseButton::kRight, false, 42, 18);
  CHECK_FALSE(v.state().camera.eye == Vec3(0, 0, 10));
  CHECK((v.state().camera.eye - centre).norm() == Approx(from_centre).epsilon(1e-12));
  v.key('\b');  // back home
  tick_until_idle(v, session.now);

  v.button(MouseButton::kRight, true, 39, 23);
  const double distance = (v.state().camera.eye - *on_sphere).norm();
  v.motion(49, 18);  // 10 pixels right, 5 up
  CHECK(v.schedule().picture_pending());
  CHECK((v.state().camera.eye - *on_sphere).norm() == Approx(distance).epsilon(1e-12));
  CHECK_FALSE(v.state().camera.eye == Vec3(0, 0, 10));
  const std::optional<Vec3> still_under = v.point_under(39, 23);
  REQUIRE(still_under);
  CHECK((*still_under - *on_sphere).norm() < 1e-6);
  v.button(MouseButton::kRight, false, 49, 18);
  tick_until_idle(v, session.now);
}

TEST_CASE("Viewer: the wheel moves the eye towards or away from the point under the cursor",
          "[viewer][session][camera]") {
  SmallViewer session("wheel");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  const Vec3 point = *v.point_under(39, 23);
  const Vec3 eye = v.state().camera.eye;
  v.wheel(1, 39, 23);  // one notch towards: 0.8 of the distance left, along the same line
  CHECK((v.state().camera.eye - point).norm() == Approx(0.8 * (eye - point).norm()).epsilon(1e-12));
  CHECK((v.state().camera.eye - point).normalized().dot((eye - point).normalized()) == Approx(1).epsilon(1e-12));
  CHECK(v.schedule().picture_pending());
  tick_until_idle(v, session.now);

  // Away on the background: from the scene's centre, by 1 / 0.8 a notch.
  REQUIRE_FALSE(v.point_under(32, 23));
  const Vec3 centre = scene_centre(v.scene());
  const Vec3 before = v.state().camera.eye;
  v.wheel(-2, 32, 23);
  CHECK((v.state().camera.eye - centre).norm() == Approx((before - centre).norm() / 0.64).epsilon(1e-12));
  tick_until_idle(v, session.now);
}

// ---- the schedule: builds, previews, timings ----

TEST_CASE("Viewer: the first render builds its accelerator in the background, then starts", "[viewer][session]") {
  SmallViewer session("build");
  Viewer& v = session.v;
  CHECK(v.schedule().stage() == Stage::kPassWanted);  // wanted from the start
  CHECK(v.built(AccelKind::kKdBvh) == nullptr);
  session.now += kTickStep;
  v.tick(session.now);
  CHECK(v.schedule().stage() == Stage::kBuilding);  // no structure to render with yet
  CHECK(v.built(AccelKind::kKdBvh) == nullptr);     // taken in at a later tick, however quick the build
  tick_until(v, session.now, [&] { return v.schedule().stage() != Stage::kBuilding; });
  CHECK(v.built(AccelKind::kKdBvh) != nullptr);
  CHECK(v.schedule().stage() == Stage::kRendering);  // the pass starts at the tick that takes the build in
  tick_until_idle(v, session.now);
  CHECK(v.frame_complete());
  CHECK(v.schedule().stage() == Stage::kResting);
}

TEST_CASE("Viewer: a build that ended but is not taken in yet is not started again and lost", "[viewer][session]") {
  // The window's timer once came, tick after tick, between a build's end and its taking-in:
  // each tick started the build again, which dropped the last one's result, and the first frame
  // never came (a loaded machine made it likely). Here keys that want a pass come while an
  // ended build waits: none may start another, and the ticks after them show one full frame.
  const fs::path dir = fresh_temp_dir("raycast_viewer", "build_pending");
  const RemovedAtEnd removed{dir};
  std::ofstream(dir / "many.scn") << many_spheres_scene();  // a KdBVH over 2,500 spheres: a build that takes a while
  ViewerSettings settings = small_settings(dir / "out");
  settings.quiet = false;  // each full frame prints its time
  Viewer v(load_file(dir / "many.scn"), settings);
  Clock::time_point now{};
  bool built_again = false;
  const std::string printed = printed_by(dir, [&] {
    now += kTickStep;
    v.tick(now);
    REQUIRE(v.schedule().stage() == Stage::kBuilding);
    // Without a tick, the build ends on its thread and its result waits.
    const auto deadline = std::chrono::steady_clock::now() + kJobDeadline;
    while (starts_with(v.status(), "building ") && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(milliseconds(1));
    REQUIRE_FALSE(starts_with(v.status(), "building "));
    for (int i = 0; i < 10; ++i) {
      v.key('w');
      built_again = built_again || starts_with(v.status(), "building ");
      v.key('s');
      built_again = built_again || starts_with(v.status(), "building ");
    }
    tick_until_idle(v, now);
  });
  CHECK_FALSE(built_again);
  CHECK(v.frame_complete());
  CHECK(v.schedule().stage() == Stage::kResting);
  // The previews the keys asked for print nothing; the full frame once the camera rests does.
  std::istringstream lines(printed);
  int frames = 0;
  for (std::string line; std::getline(lines, line);) frames += starts_with(line, "kdbvh: 64x48 in ");
  CHECK(frames == 1);
}

TEST_CASE("Viewer: a moving camera renders full frames when they take at most 16 ms, else previews",
          "[viewer][session]") {
  SECTION("before any frame there is no frame time to go by: a preview") {
    SmallViewer session("motion_first");
    Viewer& v = session.v;
    v.key('w');
    CHECK(v.schedule().wanted_step() == kPreviewStep);
    CHECK(v.schedule().stage() == Stage::kBuilding);  // the preview waits for the accelerator
    tick_until_idle(v, session.now);                  // the preview, refined once the camera rests
    REQUIRE(v.last_full_pass());
    CHECK(v.last_full_pass()->preview_step == 1);
    CHECK(v.last_full_pass()->camera.eye.z() == Approx(10 - v.state().move_step));
  }
  SECTION("the small scene: whatever its frame took decides") {
    SmallViewer session("motion_small");
    Viewer& v = session.v;
    tick_until_idle(v, session.now);
    REQUIRE(v.last_full_pass());
    const double frame_ms = v.last_full_pass()->stats.render_ms;
    INFO("the last frame took " << frame_ms << " ms");
    v.key('w');
    if (frame_ms <= kFullFrameBudgetMs) {
      CHECK(v.schedule().wanted_step() == 1);
      CHECK(v.schedule().stage() == Stage::kRendering);
    } else {  // a loaded machine or a sanitizer build
      CHECK(v.schedule().wanted_step() == kPreviewStep);
      CHECK(v.schedule().stage() == Stage::kPreviewing);
    }
    tick_until_idle(v, session.now);
  }
  SECTION("a slow frame: previews while a button is down, refined kMoveSettle after it is let go") {
    SlowViewer session("motion_drag");
    Viewer& v = session.v;
    Clock::time_point& now = session.now;
    tick_until_idle(v, now);
    REQUIRE(v.last_full_pass());
    REQUIRE(v.last_full_pass()->stats.render_ms > kFullFrameBudgetMs);
    v.button(MouseButton::kLeft, true, 30, 100);
    v.motion(40, 100);  // a drag turns the view
    CHECK(v.schedule().wanted_step() == kPreviewStep);
    CHECK(v.schedule().stage() == Stage::kPreviewing);
    // The stepped clock stands still while the preview traces, however long that takes.
    tick_until(
        v, now, [&] { return v.schedule().stage() == Stage::kPreviewed; }, Clock::duration::zero());
    now += 2 * kMoveSettle;
    v.tick(now);
    CHECK(v.schedule().stage() == Stage::kPreviewed);  // the button is down: the camera is not at rest
    v.button(MouseButton::kLeft, false, 40, 100);
    const Clock::time_point let_go = now;
    now = let_go + kMoveSettle - milliseconds(1);
    v.tick(now);
    CHECK(v.schedule().stage() == Stage::kPreviewed);
    now = let_go + kMoveSettle;
    v.tick(now);
    CHECK(v.schedule().stage() == Stage::kRendering);
    CHECK(v.schedule().wanted_step() == 1);
    tick_until_idle(v, now);
    CHECK(v.frame_complete());
    CHECK(same_camera(v.last_full_pass()->camera, v.state().camera));

    v.key('w');  // a key: the camera rests from the moment it moved
    const Clock::time_point moved = now;
    CHECK(v.schedule().stage() == Stage::kPreviewing);
    tick_until(
        v, now, [&] { return v.schedule().stage() == Stage::kPreviewed; }, Clock::duration::zero());
    now = moved + kMoveSettle - milliseconds(1);
    v.tick(now);
    CHECK(v.schedule().stage() == Stage::kPreviewed);
    now = moved + kMoveSettle;
    v.tick(now);
    CHECK(v.schedule().stage() == Stage::kRendering);
    v.key(27);  // Esc: the slow pass need not end
    CHECK(v.schedule().stage() == Stage::kResting);
  }
}

TEST_CASE("Viewer: renders that cancel a timing say so once, however many start before it stops", "[viewer][session]") {
  const fs::path dir = fresh_temp_dir("raycast_viewer", "cancel_once");
  const RemovedAtEnd removed{dir};
  std::ofstream(dir / "many.scn") << many_spheres_scene();
  Viewer v(load_file(dir / "many.scn"), small_settings(dir / "out"));
  Clock::time_point now{};
  tick_until_idle(v, now);  // the KdBVH built, its first frame shown
  v.key('t');               // the timing is running when the key returns: the first render below cancels it
  // A drag: a render per mouse event, with the window's ticks between them. However soon the
  // cancelled timing stops, the line must come exactly once (how many renders come before it
  // stops depends on the machine, so a fast one may not repeat the line even without the fix;
  // it can never print it twice with it).
  const std::string printed = printed_by(dir, [&] {
    v.button(MouseButton::kLeft, true, 10, 10);
    for (int i = 1; i <= 18; ++i) {
      v.motion(10 + i, 10);
      now += kTickStep;
      v.tick(now);
    }
    v.button(MouseButton::kLeft, false, 28, 10);
    tick_until_idle(v, now);
  });
  CHECK(lines_equal_to(printed, "timing cancelled: a new render started") == 1);
}

TEST_CASE("Viewer: a timing that interrupted a render renders again when it ends", "[viewer][session]") {
  SmallViewer session("resume", [](ViewerSettings& settings) {
    settings.width = 16;  // a timing of moments
    settings.height = 12;
  });
  Viewer& v = session.v;
  // The first pass has started (it may even have ended: it is taken in at the next tick).
  tick_until(v, session.now, [&] { return v.schedule().stage() == Stage::kRendering; });
  v.key('t');
  REQUIRE(v.schedule().stage() == Stage::kTimingThenPass);
  tick_until(v, session.now, [&] { return v.schedule().stage() != Stage::kTimingThenPass; });
  CHECK_THAT(v.message(), Catch::StartsWith("timing: linear "));  // it ran to its end
  CHECK(v.schedule().stage() == Stage::kRendering);               // and the interrupted pass comes back
  tick_until_idle(v, session.now);
  CHECK(v.frame_complete());
}

TEST_CASE("Viewer: a finished timing shows every accelerator's average", "[viewer][session]") {
  SmallViewer session("timing", [](ViewerSettings& settings) {
    settings.width = 16;
    settings.height = 12;
  });
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  v.key('t');
  REQUIRE(v.schedule().stage() == Stage::kTiming);  // nothing was rendering: no pass follows it
  tick_until_idle(v, session.now);
  CHECK(v.schedule().stage() == Stage::kResting);
  INFO(v.message());
  for (const AccelInfo& info : accel_table())
    CHECK(v.message().find(std::string(info.name) + " ") != std::string::npos);
}

TEST_CASE("Viewer: a timing cancelled after some passes prints their table and says how many",
          "[viewer][session][timing]") {
  // The exact table of the old test (a made-up result) cannot be had through keys: how many
  // passes end before Esc is taken in depends on the machine. The message and the table must
  // agree on it, and both must count the linear list's first pass, which had ended.
  const fs::path dir = fresh_temp_dir("raycast_viewer", "timing_partial");
  const RemovedAtEnd removed{dir};
  std::ofstream(dir / "many.scn") << many_spheres_scene();
  ViewerSettings settings = small_settings(dir / "out");
  settings.width = 64;  // a slow linear-list pass; the trees' take moments
  settings.height = kSlowFrameHeight;
  settings.size_given = true;  // as --size: the timing's size too
  Viewer v(load_file(dir / "many.scn"), settings);
  Clock::time_point now{};
  tick_until_idle(v, now);

  const std::string printed = printed_by(dir, [&] {
    v.key('t');
    // Esc once the timing has gone past the linear list's first pass (passes take turns).
    tick_until(v, now, [&] {
      const std::string status = v.status();
      return !starts_with(status, "timing ") ||
             (status.find("(pass ") != std::string::npos && status.find("(pass 1 linear)") == std::string::npos);
    });
    v.key(27);
    tick_until_idle(v, now);
  });
  INFO(printed);
  int done = 0;
  REQUIRE(std::sscanf(v.message().c_str(), "timing cancelled after %d pass", &done) == 1);
  CHECK(done >= 1);
  const std::string passes = std::to_string(done) + (done == 1 ? " pass" : " passes");
  CHECK(v.message() == "timing cancelled after " + passes + " (partial table in terminal)");
  const std::string size = ", 64x" + std::to_string(kSlowFrameHeight);
  CHECK_THAT(printed,
             Catch::Contains(v.scene().path + size + ", 2 threads\npartial: cancelled after " + passes + ", in pass "));
  CHECK_THAT(printed, Catch::Contains("\nsample "));  // the estimate's figures, labelled
  CHECK_THAT(printed, Catch::Contains("\nest "));

  const std::string early = printed_by(dir, [&] {
    v.key('t');
    v.key(27);  // Esc at once: during the builds or the estimate, before any pass
    tick_until_idle(v, now);
  });
  INFO(early);
  // Whether the linear list's build had ended when the timing saw Esc depends on the machine:
  // either nothing was measured and that is said, or the builds (and samples) that ended are shown.
  if (v.message() == "timing cancelled: nothing was measured yet") {
    CHECK(lines_equal_to(early, "t: timing cancelled while building linear: nothing was measured yet") == 1);
    CHECK_THAT(early, !Catch::Contains(v.scene().path + size));  // no table of nothing
  } else {
    CHECK(v.message() == "timing cancelled after 0 passes (partial table in terminal)");
    CHECK_THAT(early, Catch::Contains(v.scene().path + size + ", 2 threads\npartial: cancelled after 0 passes, "));
    CHECK_THAT(early, Catch::Contains("\nbuild "));
  }
}

TEST_CASE("Viewer: t times at the scene's screen size, whatever the window's size", "[viewer][session][timing]") {
  SmallViewer session("timing_size");  // kSmallScene: screen 64 48
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  v.resize(800, 600);  // the student zoomed the window
  tick_until_idle(v, session.now);
  REQUIRE(v.render_size().width == 800);  // the window renders at its size...
  const std::string printed = printed_by(session.folder.path, [&] {
    v.key('t');
    tick_until_idle(v, session.now);
  });
  INFO(printed);
  CHECK_THAT(printed,
             Catch::Contains(", 64x48, 2 threads; building and estimating first"));  // ...the timing at the screen's
  CHECK_THAT(printed, Catch::Contains(v.scene().path + ", 64x48, 2 threads\npass "));
  CHECK_THAT(v.message(), Catch::StartsWith("timing: linear "));  // 64x48 of three shapes: no reason to skip it
}

TEST_CASE("Viewer: t leaves out a linear list expected over the limit and says so, T times it anyway",
          "[viewer][session][timing]") {
  // A limit of no time: any linear list is over it, so the rule is seen on a scene of moments.
  SmallViewer session("timing_skip", [](ViewerSettings& settings) { settings.linear_skip_s = 0; });
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  const std::string skipped = printed_by(session.folder.path, [&] {
    v.key('t');
    tick_until_idle(v, session.now);
  });
  INFO(skipped);
  CHECK_THAT(v.message(), Catch::StartsWith("timing: kdbvh "));
  CHECK_THAT(v.message(), Catch::Contains("; linear skipped: expected about "));
  CHECK_THAT(v.message(), Catch::EndsWith("; T times every structure"));
  CHECK_THAT(skipped, Catch::Contains("\nt: linear skipped: expected about "));
  std::istringstream lines(skipped);
  bool avg_seen = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("avg ", 0) != 0) continue;
    avg_seen = true;
    std::istringstream words(line);
    std::string label, first;
    words >> label >> first;
    CHECK(first == "skipped");  // the linear list's column
  }
  CHECK(avg_seen);

  const std::string every = printed_by(session.folder.path, [&] {
    v.key('T');
    tick_until_idle(v, session.now);
  });
  INFO(every);
  CHECK_THAT(v.message(), Catch::StartsWith("timing: linear "));
  CHECK_THAT(v.message(), !Catch::Contains("skipped"));
  CHECK_THAT(every, !Catch::Contains("skipped"));
}

TEST_CASE("Viewer: a running timing's status gives the expected duration once it is known",
          "[viewer][session][timing][estimate]") {
  const fs::path dir = fresh_temp_dir("raycast_viewer", "timing_status");
  const RemovedAtEnd removed{dir};
  std::ofstream(dir / "many.scn") << many_spheres_scene();
  ViewerSettings settings = small_settings(dir / "out");
  settings.width = kManyWidth;  // five linear-list passes over 2,500 spheres: it runs for seconds
  settings.height = kManyHeight;
  Viewer v(load_file(dir / "many.scn"), settings);
  Clock::time_point now{};
  std::string status;
  const std::string printed = printed_by(dir, [&] {
    v.key('t');
    tick_until(v, now, [&] {
      status = v.status();
      return status.find(" in all") != std::string::npos || !starts_with(status, "timing ");
    });
    v.key(27);
    tick_until_idle(v, now);
  });
  INFO(printed);
  INFO(status);
  CHECK_THAT(status, Catch::StartsWith("timing "));
  CHECK_THAT(status, Catch::Contains(" in all, Esc cancels"));
  const std::size_t announced = printed.find("t: expected about ");
  CHECK(announced != std::string::npos);
  CHECK(printed.find(" (each: build, sample and 5 passes)\n", announced) != std::string::npos);
  CHECK_THAT(v.message(), Catch::StartsWith("timing cancelled"));
}

TEST_CASE("Viewer: 4 renders a cost pass, and the overlay gives its scale and mean tests per ray",
          "[viewer][session][cost]") {
  SmallViewer session("cost", [](ViewerSettings& settings) { settings.accel = AccelKind::kLinear; });
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  REQUIRE(v.last_full_pass());
  REQUIRE_FALSE(v.last_full_pass()->cost);
  REQUIRE(v.cost_lines().empty());  // not in the cost mode

  v.key('4');
  REQUIRE(v.schedule().picture_pending());  // the shown frame was a normal pass: a cost pass must follow
  tick_until_idle(v, session.now);
  REQUIRE(v.last_full_pass()->cost);
  // The linear list tests the scene's three shapes on every ray, and no box.
  CHECK(v.last_full_pass()->cost->shape_tests_mean == 3);
  CHECK(v.last_full_pass()->cost->box_tests_mean == 0);
  const std::vector<std::string> lines = v.cost_lines();
  REQUIRE(lines.size() == 2);
  CHECK_THAT(lines[0], Catch::Contains("tests per ray, box + shape: log 1 to 100k, fixed"));
  CHECK_THAT(lines[1], Catch::Contains("mean 3.0 (0.0 box + 3.0 shape), max 3"));

  // The image: every pixel coloured, the background too, by 3 tests on the shared scale.
  const ViewerView view = v.view();
  CHECK(has_line(view.overlay, lines[0]));
  CHECK(view.bar);
  REQUIRE(view.image);
  const Rgb8 three = turbo(std::log(3.0) / std::log(1e5));
  CHECK((view.image->values[0] == three[0] && view.image->values[1] == three[1] && view.image->values[2] == three[2]));

  v.key('4');  // again: time per ray, from the same pass
  CHECK(v.state().cost_view == CostView::kTime);
  CHECK(v.schedule().stage() == Stage::kResting);  // already a cost pass: nothing to render
  CHECK_THAT(v.cost_lines()[0], Catch::Contains("time per ray (cycles): log 10 ns to 1 ms, fixed"));
  CHECK_THAT(v.cost_lines()[1], Catch::StartsWith("time per ray: mean "));
}

TEST_CASE("Viewer: after b the overlay shows no time until the new accelerator's frame ends", "[viewer][session]") {
  SmallViewer session("stale_time");
  Viewer& v = session.v;
  tick_until_idle(v, session.now);
  REQUIRE(shows_render_time(v.view().overlay));  // kdbvh's frame
  v.key('b');
  REQUIRE(v.state().accel == next_accel(AccelKind::kKdBvh));
  const std::vector<std::string> lines = v.view().overlay;
  CHECK_FALSE(shows_render_time(lines));  // not kdbvh's time beside the new name
  CHECK(has_line(lines, "render: rendering\xe2\x80\xa6"));
  tick_until_idle(v, session.now);
  CHECK(shows_render_time(v.view().overlay));  // the new accelerator's own frame
  REQUIRE(v.last_full_pass());
  CHECK(v.last_full_pass()->label.accel == v.state().accel);
}

// ---- the window's size ----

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

TEST_CASE("Viewer: a resize beyond the memory renders at the largest size that fits, and says so",
          "[viewer][session][resize]") {
  std::uint64_t available = 10'000'000;  // what the viewer is told is left
  ViewerHooks hooks;
  hooks.memory = [&available] { return std::optional<MemoryAvailable>(MemoryAvailable{available, "a test"}); };
  SmallViewer session("resize_memory", {}, hooks);
  Viewer& v = session.v;
  Clock::time_point& now = session.now;
  v.set_max_texture_side(16384);
  // Before any frame, so that no buffers are held: after the window's own buffers (8 bytes a
  // pixel), room for 10e6 - 8 * 400 * 300 bytes.
  CHECK_FALSE(v.resize(400, 300));
  CHECK(v.schedule().stage() == Stage::kSettling);
  const Clock::time_point resized = now;
  now = resized + kResizeSettle - milliseconds(1);
  v.tick(now);
  CHECK(v.schedule().stage() == Stage::kSettling);  // the size is not still for long enough yet
  const std::string printed = printed_by(session.folder.path, [&] {
    now = resized + kResizeSettle;
    v.tick(now);
    tick_until(v, now, [&] { return v.schedule().stage() == Stage::kRendering; });  // after the build
  });
  CHECK(starts_with(printed, "resize: rendering at "));
  const double pixels = double(10'000'000 - 8 * 400 * 300) / kWindowBytesPerPixel;
  const ImageSize size = v.render_size();
  CHECK(std::uint64_t(size.width) * size.height <= std::uint64_t(pixels));
  CHECK(size.width >= int(std::sqrt(pixels * 4 / 3)) - 1);  // the largest of aspect 4:3
  CHECK(std::abs(size.width * 3 - size.height * 4) <= 4);
  CHECK(v.render_size_note().find("not 400x300") != std::string::npos);
  CHECK(has_line(v.view().overlay, v.render_size_note()));
  tick_until_idle(v, now);
  REQUIRE(v.last_full_pass());
  CHECK(v.last_full_pass()->width == size.width);

  // Back to a size that fits: the window's own, and no note.
  available = 1'000'000'000;
  CHECK_FALSE(v.resize(80, 60));
  tick_until_idle(v, now);
  CHECK((v.render_size().width == 80 && v.render_size().height == 60));
  CHECK(v.render_size_note().empty());
  CHECK(v.last_full_pass()->width == 80);
}

TEST_CASE("Viewer: a window larger than GL can draw is shrunk to the largest that can be, with its aspect",
          "[viewer][session][resize]") {
  SmallViewer session("resize_texture");
  Viewer& v = session.v;
  v.set_max_texture_side(8192);
  std::optional<ImageSize> shrunk;
  const std::string printed = printed_by(session.folder.path, [&] { shrunk = v.resize(32767, 16000); });
  REQUIRE(shrunk);
  CHECK(printed == "resize: window shrunk to 8192x4000 from 32767x16000: GL draws at most 8192 pixels a side\n");
  CHECK(shrunk->width == 8192);
  CHECK(shrunk->height == int(16000.0 * 8192 / 32767));
  CHECK_FALSE(v.view().drawable);                                        // drawn nothing until the reshape arrives
  CHECK((v.window_size().width == 64 && v.window_size().height == 48));  // still the old size
  CHECK(has_line_containing(v.view().overlay, "GL draws at most 8192 pixels a side"));
  CHECK_FALSE(v.resize(shrunk->width, shrunk->height));  // the reshape arrives
  CHECK(v.view().drawable);
  CHECK(v.window_size().width == 8192);
  CHECK(has_line_containing(v.view().overlay, "GL draws at most"));  // still said, until the user resizes again
  CHECK_FALSE(v.resize(100, 80));
  CHECK_FALSE(has_line_containing(v.view().overlay, "GL draws at most"));
  tick_until_idle(v, session.now);
  CHECK((v.render_size().width == 100 && v.render_size().height == 80));
}
