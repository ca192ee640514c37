// The window follows its scene file as an editor saves it: a save reloads once the writes have
// settled, a broken save keeps the old scene and says why once, a file deleted and written
// again still counts, a mesh the scene names counts too, and --no-watch turns it off.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "session_support.h"
#include "viewer/viewer.h"

using namespace raycast;
using namespace raycast::session_support;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

const std::string kOneSphere = "screen 64 48\ncamera 0 0 10 0.5\nbrdf 0.5 0.5 0.5 0 0 0 1\nsphere 0 0 0 1\n";
const std::string kTwoSpheres = kOneSphere + "sphere 2 0 0 0.5\n";

void watching(ViewerSettings& settings) { settings.watch = true; }

// Ticks until the scene has shape_count shapes and nothing is left to do.
void tick_until_shapes(Viewer& v, Clock::time_point& now, std::size_t shape_count) {
  tick_until(
      v, now, [&] { return v.scene().shapes.size() == shape_count && v.idle(); }, 10ms);
}

}  // namespace

TEST_CASE("Viewer watch: a saved scene file shows by itself, and the overlay says it is watched", "[viewer][watch]") {
  SmallViewer session("watch_save", watching);
  Viewer& v = session.v;
  Clock::time_point now{};
  tick_until_idle(v, now);
  REQUIRE(v.scene().shapes.size() == 3);
  const std::vector<std::string> overlay = v.view().overlay;
  CHECK(std::find(overlay.begin(), overlay.end(), "watching small.scn: a save reloads it") != overlay.end());

  const fs::path path = session.folder.path / "small.scn";
  std::ofstream(path) << kOneSphere;
  const std::string said = printed_by(session.folder.path, [&] { tick_until_shapes(v, now, 1); });
  CHECK_THAT(said, Catch::Contains("small.scn was saved: reading it again"));
  CHECK_THAT(said, Catch::Contains("r: reloaded"));
  CHECK(v.frame_complete());
}

TEST_CASE("Viewer watch: a save in several writes is one reload, after they have settled", "[viewer][watch]") {
  SmallViewer session("watch_settle", watching);
  Viewer& v = session.v;
  Clock::time_point now{};
  tick_until_idle(v, now);
  const fs::path path = session.folder.path / "small.scn";
  std::string said;
  {
    const auto counted = [&] {
      return printed_by(session.folder.path, [&] {
        // Three writes 40 ms apart on the stepped clock: never 100 ms of quiet in between.
        for (const std::string& text : {kOneSphere.substr(0, 20), kOneSphere.substr(0, 50), kTwoSpheres}) {
          std::ofstream(path) << text;
          for (int step = 0; step < 4; ++step) {
            std::this_thread::sleep_for(5ms);  // the kernel's time to deliver the event
            now += 10ms;
            v.tick(now);
          }
        }
        tick_until_shapes(v, now, 2);
      });
    };
    said = counted();
  }
  std::size_t reloads = 0;
  for (std::size_t at = said.find("was saved"); at != std::string::npos; at = said.find("was saved", at + 1)) ++reloads;
  CHECK(reloads == 1);
  CHECK(v.scene().shapes.size() == 2);
}

TEST_CASE("Viewer watch: a broken save keeps the old scene, and the next good one shows", "[viewer][watch]") {
  SmallViewer session("watch_broken", watching);
  Viewer& v = session.v;
  Clock::time_point now{};
  tick_until_idle(v, now);
  const fs::path path = session.folder.path / "small.scn";
  std::ofstream(path) << "screen 64 48\ncamera 0 0 10 0.5\nsphere 0 0\n";  // two of a sphere's four numbers
  const std::string failed = "reload failed: " + path.string() +
                             ":3: sphere: expected 4 numbers (centre x y z, radius), found 2: centre z, radius missing";
  tick_until(
      v, now, [&] { return v.message() == failed && v.idle(); }, 10ms);
  CHECK(v.scene().shapes.size() == 3);
  // Nothing more happens until the next save: the error is not repeated.
  const std::string quiet = printed_by(session.folder.path, [&] {
    for (int step = 0; step < 50; ++step) {
      now += 10ms;
      v.tick(now);
    }
  });
  CHECK(quiet.find("was saved") == std::string::npos);
  std::ofstream(path) << kTwoSpheres;
  tick_until_shapes(v, now, 2);
}

TEST_CASE("Viewer watch: a file deleted and written again, as editors save, still counts", "[viewer][watch]") {
  SmallViewer session("watch_recreated", watching);
  Viewer& v = session.v;
  Clock::time_point now{};
  tick_until_idle(v, now);
  const fs::path path = session.folder.path / "small.scn";
  fs::remove(path);
  const std::string failed =
      "reload failed: " + path.string() + ": cannot open the scene file: No such file or directory";
  tick_until(
      v, now, [&] { return v.message() == failed && v.idle(); }, 10ms);
  CHECK(v.scene().shapes.size() == 3);  // gone: the old scene stays
  std::ofstream(path) << kOneSphere;
  tick_until_shapes(v, now, 1);
  // A temporary renamed over it, the other way editors save.
  std::ofstream(session.folder.path / ".small.scn.swp") << kTwoSpheres;
  fs::rename(session.folder.path / ".small.scn.swp", path);
  tick_until_shapes(v, now, 2);
}

TEST_CASE("Viewer watch: a mesh the scene names counts as the scene", "[viewer][watch]") {
  SmallViewer session("watch_mesh", watching);
  Viewer& v = session.v;
  const fs::path dir = session.folder.path;
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  fs::create_directories(dir / "meshes");
  std::ofstream(dir / "meshes" / "one.obj") << triangle;
  std::ofstream(dir / "small.scn") << kOneSphere << "mesh meshes/one.obj 0 0 0 1\n";
  Clock::time_point now{};
  tick_until_shapes(v, now, 2);
  std::ofstream(dir / "meshes" / "one.obj") << triangle << "v 0 0 1\nf 1 2 4\n";  // a second triangle
  tick_until_shapes(v, now, 3);
  const std::vector<std::string> overlay = v.view().overlay;
  CHECK(std::find(overlay.begin(), overlay.end(), "watching small.scn and its 1 mesh: a save reloads it") !=
        overlay.end());
}

TEST_CASE("Viewer watch: --no-watch leaves a saved file alone until r", "[viewer][watch]") {
  SmallViewer session("watch_off");  // small_settings: watch off
  Viewer& v = session.v;
  Clock::time_point now{};
  tick_until_idle(v, now);
  std::ofstream(session.folder.path / "small.scn") << kOneSphere;
  for (int step = 0; step < 50; ++step) {
    std::this_thread::sleep_for(1ms);
    now += 10ms;
    v.tick(now);
  }
  CHECK(v.scene().shapes.size() == 3);
  const std::vector<std::string> overlay = v.view().overlay;
  CHECK(std::none_of(overlay.begin(), overlay.end(),
                     [](const std::string& line) { return line.rfind("watching ", 0) == 0; }));
  v.key('r');
  tick_until_shapes(v, now, 1);
}
