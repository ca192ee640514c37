// p in the window writes the very files --write writes, in every image mode: compared by name
// with a real run of the binary (so this file is not in the ThreadSanitizer build, which builds
// no binary).
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "render/image_mode.h"
#include "run_raycast.h"
#include "session_support.h"
#include "viewer/key_table.h"
#include "viewer/viewer.h"

using namespace raycast;
using namespace raycast::session_support;
namespace fs = std::filesystem;

TEST_CASE("Viewer: p writes the files --write writes, by name, in every image mode", "[viewer][session]") {
  SmallViewer session("write_every_mode");
  Viewer& v = session.v;
  const fs::path& dir = session.folder.path;
  const RunResult run =
      run_raycast("'" + (dir / "small.scn").string() + "' --quiet --write '" + (dir / "written").string() + "'", dir);
  REQUIRE(run.status == 0);
  std::set<std::string> written;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir / "written"))
    written.insert(entry.path().filename().string());
  REQUIRE(written.count("cost.png") == 1);
  int set = 0;
  for (ImageMode mode : kViewModes) {
    INFO(image_mode_name(mode));
    v.key(mode_key(mode));
    tick_until_idle(v, session.now);
    v.key('p');
    tick_until_idle(v, session.now);
    char folder[8];
    std::snprintf(folder, sizeof folder, "%04d", ++set);
    std::set<std::string> by_p;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir / "out" / folder))
      by_p.insert(entry.path().filename().string());
    CHECK(by_p == written);
  }
}
